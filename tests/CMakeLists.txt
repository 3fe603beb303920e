# GoogleTest suites, one folder per area; benchmarks and fuzz targets live beside them.
include(GoogleTest)

# Tests find third-party assets here and GTEST_SKIP when it is absent.
set(GLIM_TEST_SHARED_DIR "${GLIM_SHARED_DIR}")
function(glim_add_test name)
  glim_add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GLIM_SHARED_DIR="${GLIM_TEST_SHARED_DIR}"
    GLIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    GLIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT children)
foreach(dir ${children})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
