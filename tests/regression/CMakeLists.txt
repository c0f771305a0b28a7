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
