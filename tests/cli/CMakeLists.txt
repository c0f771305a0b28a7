# CLI tests: run the built `softmotion` tool on JSON lines and check the answers
# against the library (linked here too) and the independent profile checks.
find_package(nlohmann_json 3 CONFIG REQUIRED)  # present: softmotion_cli exists

softmotion_add_test(softmotion_cli_test LABEL unit SOURCES
  run_tool.cpp       # spawn the tool, problem lines
  solve_test.cpp     # answers, --profiles, --sample, minimum_duration
  errors_test.cpp    # every error kind, continuation, exit codes, arguments
  bench_test.cpp     # bench output, the shipped example file
  sync_test.cpp      # several axes: every synchronisation mode
  path_test.cpp      # paths through intermediate_positions
  pose_test.cpp)     # pose problems: current_pose, target_pose, twists, angular limits
target_link_libraries(softmotion_cli_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(softmotion_cli_test PRIVATE
  SOFTMOTION_CLI_EXE="$<TARGET_FILE:softmotion_cli>"
  SOFTMOTION_EXAMPLE_PROBLEMS="${PROJECT_SOURCE_DIR}/examples/problems/single_axis.jsonl")
# The tests run the tool, so building them builds it.
add_dependencies(softmotion_cli_test softmotion_cli)
