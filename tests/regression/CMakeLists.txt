# The regression file: one row per bug found, read by one TEST_P.
add_executable(test_regression test_regression.cpp)
target_link_libraries(test_regression PRIVATE softmotion_test_support GTest::gtest softmotion_warnings
                      softmotion_sanitizers)
target_compile_definitions(test_regression PRIVATE
  SOFTMOTION_REGRESSION_FILE="${CMAKE_CURRENT_SOURCE_DIR}/solver_cases.csv")
gtest_discover_tests(test_regression PROPERTIES LABELS regression DISCOVERY_TIMEOUT 60)

# Fuzzer findings the CSV cannot hold: beyond-range one-axis cases (a valid profile or
# a clear code), multi-axis, path and CLI cases. Checked with tests/fuzz/fuzz_check.hpp.
softmotion_add_test(test_fuzz_regression LABEL regression SOURCES test_fuzz_regression.cpp)

# Fixed fuzz findings, replayed through their harness (tests/fuzz/<harness>.cpp with
# tests/fuzz/replay_main.cpp instead of libFuzzer): the inputs in
# tests/fuzz/regression/<harness>/ must pass the harness's full checks.
foreach(harness fuzz_step1 fuzz_step2 fuzz_sync fuzz_path fuzz_pose)
  set(dir ${PROJECT_SOURCE_DIR}/tests/fuzz/regression/${harness})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  add_executable(replay_${harness} ${PROJECT_SOURCE_DIR}/tests/fuzz/${harness}.cpp
                 ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
  target_include_directories(replay_${harness} PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
  target_link_libraries(replay_${harness} PRIVATE softmotion_test_support softmotion_warnings
                        softmotion_sanitizers)
  add_test(NAME fuzz_regression_${harness} COMMAND replay_${harness} ${dir})
  set_tests_properties(fuzz_regression_${harness} PROPERTIES LABELS regression TIMEOUT 600)
endforeach()
