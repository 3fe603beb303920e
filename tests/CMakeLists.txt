# GoogleTest suites, one folder per area (files named <subject>_test.cpp); benchmarks in bench/,
# fuzz targets in fuzz_*/, scene builders shared by several folders in support/. tests/README.md
# says what each ctest label means; `ctest -L unit` runs the fast ones.
include(GoogleTest)

# Tests find third-party assets here and GTEST_SKIP when it is absent.
set(GLIM_TEST_SHARED_DIR "${GLIM_SHARED_DIR}")
set(GLIM_TEST_LABELS unit gl bake golden fuzz bench)

function(glim_check_test_labels where)
  if(NOT ARGN)
    message(FATAL_ERROR "${where}: no ctest label (one of ${GLIM_TEST_LABELS})")
  endif()
  foreach(label ${ARGN})
    if(NOT label IN_LIST GLIM_TEST_LABELS)
      message(FATAL_ERROR "${where}: unknown ctest label '${label}' (one of ${GLIM_TEST_LABELS})")
    endif()
  endforeach()
endfunction()

# glim_add_test(NAME SOURCES... [LABELS label...] [FILTER gtest-filter])
# One GoogleTest executable; each of its test cases becomes a ctest test with LABELS (default unit).
# FILTER restricts the cases registered here, so that glim_test_group can label the others.
function(glim_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "FILTER" "LABELS")
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  glim_check_test_labels(${name} ${T_LABELS})
  glim_add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GLIM_SHARED_DIR="${GLIM_TEST_SHARED_DIR}"
    GLIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    GLIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(T_FILTER)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${T_FILTER}" PROPERTIES LABELS "${T_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# glim_test_group(NAME FILTER gtest-filter LABELS label...)
# Registers the cases of NAME that match FILTER with their own labels (the glim_add_test call's
# FILTER excludes them).
function(glim_test_group name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "FILTER" "LABELS")
  glim_check_test_labels("${name} (${T_FILTER})" ${T_LABELS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${T_FILTER}" PROPERTIES LABELS "${T_LABELS}")
endfunction()

# glim_label_test(TEST label...): a plain add_test() entry's labels, checked like the others.
function(glim_label_test test)
  glim_check_test_labels(${test} ${ARGN})
  set_tests_properties(${test} PROPERTIES LABELS "${ARGN}")
endfunction()

file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT children)
foreach(dir ${children})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
