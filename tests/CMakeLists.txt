find_package(GTest REQUIRED)
include(GoogleTest)
# Each tests/<folder>/ with a CMakeLists.txt is one test executable (playmaker_test).
foreach(dir core sim vision world play tactics exec nav motion io app scenarios safety alloc)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
