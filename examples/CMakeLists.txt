# Examples: one concept each, in increasing order (STYLE.md §3.7). Each runs in
# ctest (label `examples`) writing into the build tree.
function(softmotion_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE softmotion::softmotion softmotion_warnings)
  if(SOFTMOTION_BUILD_TESTS)
    add_test(NAME example_${name} COMMAND ${name} ${CMAKE_CURRENT_BINARY_DIR}/out/${name})
    set_tests_properties(example_${name} PROPERTIES LABELS examples TIMEOUT 120)
  endif()
endfunction()

softmotion_add_example(01_single_axis)
softmotion_add_example(02_multi_axis_sync)
softmotion_add_example(03_phase_sync)
softmotion_add_example(04_joystick)
softmotion_add_example(05_three_point_path)
softmotion_add_example(06_pose_move)

# The simulated PA10 arm (MuJoCo, Debian libmujoco-dev): backend, controller, their tests,
# and the demos driving the arm with softmotion (pa10_three_point_path, pa10_joystick,
# pa10_retarget; examples/pa10/README.md).
find_package(mujoco QUIET)
if(mujoco_FOUND)
  add_subdirectory(pa10)
else()
  message(STATUS "softmotion: MuJoCo not found, the simulated PA10 examples are not built")
endif()
