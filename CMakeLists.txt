cmake_minimum_required(VERSION 3.25)
project(playmaker VERSION 0.1 LANGUAGES CXX)

# Playmaker: one library target per module, in the order of DESIGN.md §2. A module may link only
# modules before it: core -> vision -> world -> play -> tactics -> exec -> nav -> motion -> io.
# The simulator (sim/) links core alone; the app, tests and benchmarks connect everything.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PLAYMAKER_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(PLAYMAKER_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(PLAYMAKER_TESTS "Build the tests" ON)
option(PLAYMAKER_BENCH "Build playmaker_bench" ON)
option(PLAYMAKER_STRICT "-Wconversion -Wsign-conversion -Wshadow -Werror on our sources" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# -Wno-missing-field-initializers: a C++20 designated initialiser that leaves out members with
# defaults ({.name = "x"}) is how our aggregates are meant to be built (STYLE.md habit 4); GCC
# warns about it all the same.
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)
if(PLAYMAKER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PLAYMAKER_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(box2d REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(Protobuf REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

set(PLAYMAKER_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
configure_file(cmake/source_tree.h.in ${PLAYMAKER_GENERATED_DIR}/playmaker/source_tree.h @ONLY)
include(cmake/playmaker.cmake)

# The executables land at the top of the build directory (README, tools/run).
set(PLAYMAKER_BIN_DIR ${CMAKE_BINARY_DIR})

# Every module is built: a missing one is a configure error, not a silently smaller program.
# tools/check_layers.py (CTest `layers`) checks that each links and includes only earlier ones.
foreach(module core vision world play tactics exec nav motion io)
  add_subdirectory(src/${module})
endforeach()
add_subdirectory(sim)
add_subdirectory(src/app)

if(PLAYMAKER_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PLAYMAKER_BENCH)
  add_subdirectory(tools/bench)
endif()
if(PLAYMAKER_FUZZ)
  add_subdirectory(tools/fuzz)
endif()
