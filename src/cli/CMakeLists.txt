# CLI: softmotion solve / bench (softmotion --help).
# Optional: it needs nlohmann-json, which the library itself never does.
find_package(nlohmann_json 3 CONFIG QUIET)
if(NOT nlohmann_json_FOUND)
  message(WARNING
    "softmotion: nlohmann-json (>= 3) not found, so the 'softmotion' command-line tool is not built. "
    "Install it (Debian/Ubuntu: nlohmann-json3-dev) or configure with -DSOFTMOTION_BUILD_CLI=OFF to silence this.")
  return()
endif()

add_executable(softmotion_cli
  main.cpp           # arguments, dispatch, usage text
  commands.cpp       # calculate(), solve, bench
  problem_json.cpp   # JSON line -> CliProblem
  answer_json.cpp    # CliAnswer -> JSON line
  pose_json.cpp)     # pose problems: JSON -> PoseInput, plan_pose / plan_pose_path, answer
set_target_properties(softmotion_cli PROPERTIES OUTPUT_NAME softmotion)
target_link_libraries(softmotion_cli PRIVATE
  softmotion::softmotion nlohmann_json::nlohmann_json softmotion_warnings softmotion_sanitizers)

# An installed tool linked to an installed shared library finds it next door.
if(BUILD_SHARED_LIBS AND NOT APPLE AND NOT WIN32)
  include(GNUInstallDirs)
  set_target_properties(softmotion_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
