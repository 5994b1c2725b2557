# Every tests/**/test_*.cpp is one GoogleTest executable; its tests are registered with CTest.
# Label convention: a file named *_long.cpp is labelled `long` (convergence tables, whole-paper
# runs), every other file `quick` (what the README's test command and CI run).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS TEST_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE avs_engine avs_indices avs_study GTest::gtest_main)
  if(TARGET avs_reports)
    target_link_libraries(${name} PRIVATE avs_reports)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE AVS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             AVS_STUDY_EXE="$<TARGET_FILE:study>")
  add_dependencies(${name} study)
  if(name MATCHES "_long$")
    set(label long)
  else()
    set(label quick)
  endif()
  # One BLAS thread per test: ctest runs tests in parallel on the cores already.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT OPENBLAS_NUM_THREADS=1 DISCOVERY_TIMEOUT 60)
endforeach()
