# playmaker_bench: every performance target of the issues, as Google Benchmark cases.
# Each <area>_bench.cpp adds its cases; run `build/playmaker_bench --benchmark_repetitions=9
# --benchmark_report_aggregates_only=true` and quote medians.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(playmaker_bench ${bench_sources})
playmaker_strict(playmaker_bench)
target_link_libraries(playmaker_bench PRIVATE playmaker_app playmaker_nav_testing benchmark::benchmark_main)
set_target_properties(playmaker_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PLAYMAKER_BIN_DIR})
