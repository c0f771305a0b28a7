# Benchmarks (Google Benchmark). Not part of the test suite; a smoke run with a
# tiny minimum time is registered in ctest (label `bench`) so that CI notices
# a benchmark that no longer runs. Figures: docs/performance.md.
find_package(benchmark CONFIG REQUIRED)

function(softmotion_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE softmotion::softmotion softmotion_random benchmark::benchmark
                        softmotion_warnings softmotion_sanitizers)
  if(SOFTMOTION_BUILD_TESTS)
    add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.001)
    set_tests_properties(${name}_smoke PROPERTIES LABELS bench TIMEOUT 300)
  endif()
endfunction()

softmotion_add_benchmark(bench_solver bench_solver.cpp)
softmotion_add_benchmark(bench_sync bench_sync.cpp)

# Random problems as JSON Lines, for `softmotion bench` (docs/performance.md).
add_executable(softmotion_make_problems make_problems.cpp)
target_link_libraries(softmotion_make_problems PRIVATE softmotion_random softmotion_warnings)
softmotion_add_benchmark(bench_online bench_online.cpp)
softmotion_add_benchmark(bench_pose bench_pose.cpp)
