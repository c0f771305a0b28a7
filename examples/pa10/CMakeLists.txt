# softmotion examples — simulated Mitsubishi PA10-6C (MuJoCo 2.2), its control
# plumbing, and the demos that drive it with softmotion. Meant to be added with
# add_subdirectory(pa10) from examples/CMakeLists.txt when MuJoCo is found. The
# backend, controller and their tests need only Eigen 3.4 and MuJoCo (they work
# from any parent project providing those); the demos also need the softmotion
# library target and nlohmann-json. Nothing here is installed.

if(NOT TARGET mujoco::mujoco)
  find_package(mujoco REQUIRED)
endif()
# Debian's libmujoco-dev (2.2.2) exports /usr/include/libqhull_r/ as an include
# directory of mujoco::mujoco, which only exists with libqhull-dev installed;
# MuJoCo's public headers do not need it, and CMake refuses to generate with a
# missing one. Keep the directories that exist.
get_target_property(_sm_mujoco_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
if(_sm_mujoco_inc)
  set(_sm_mujoco_inc_ok "")
  foreach(_sm_dir IN LISTS _sm_mujoco_inc)
    if(EXISTS "${_sm_dir}")
      list(APPEND _sm_mujoco_inc_ok "${_sm_dir}")
    endif()
  endforeach()
  set_property(TARGET mujoco::mujoco PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${_sm_mujoco_inc_ok}")
endif()

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()

# --- the backend library: model + RobotBackend + kinematics + controller -------
add_library(softmotion_examples_backend STATIC
  mujoco_pa10.cpp
  pa10_kinematics.cpp
  cartesian_controller.cpp)
# Includes read "common/robot_backend.hpp" and "pa10/...": the root is examples/.
target_include_directories(softmotion_examples_backend PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_compile_features(softmotion_examples_backend PUBLIC cxx_std_17)
target_link_libraries(softmotion_examples_backend PUBLIC Eigen3::Eigen mujoco::mujoco)
# Fallback model location for default_model_path() (after the env variable and
# the copy beside the executable).
target_compile_definitions(softmotion_examples_backend PRIVATE
  SOFTMOTION_PA10_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/model")
foreach(_sm_opt softmotion_warnings softmotion_sanitizers)
  if(TARGET ${_sm_opt})
    target_link_libraries(softmotion_examples_backend PRIVATE ${_sm_opt})
  endif()
endforeach()

# Copy the model beside the executables built here, so that a build tree moved
# away from the sources still finds it.
configure_file(model/pa10.xml ${CMAKE_CURRENT_BINARY_DIR}/model/pa10.xml COPYONLY)

# --- the demos: softmotion driving the arm (need the softmotion library) -------
# Built when this directory is part of the softmotion build (the library target
# exists) and nlohmann-json is found (summary.json).
set(_sm_pa10_demos OFF)
if(TARGET softmotion::softmotion)
  find_package(nlohmann_json 3 CONFIG QUIET)
  if(nlohmann_json_FOUND)
    set(_sm_pa10_demos ON)
  else()
    message(STATUS "softmotion: nlohmann-json not found, the PA10 demos are not built")
  endif()
endif()

if(_sm_pa10_demos)
  # Shared run/record/summary module and the scenarios (tests reuse them).
  add_library(softmotion_pa10_demos STATIC
    demo_runner.cpp
    demo_output.cpp
    three_point_path.cpp
    joystick_teleop.cpp
    retarget.cpp
    pose_move.cpp)
  target_link_libraries(softmotion_pa10_demos PUBLIC softmotion_examples_backend softmotion::softmotion
                        PRIVATE nlohmann_json::nlohmann_json)
  # Fallback location of plot_demo.py (after the env variable and the copy
  # beside the executable).
  target_compile_definitions(softmotion_pa10_demos PRIVATE
    SOFTMOTION_PA10_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  foreach(_sm_opt softmotion_warnings softmotion_sanitizers)
    if(TARGET ${_sm_opt})
      target_link_libraries(softmotion_pa10_demos PRIVATE ${_sm_opt})
    endif()
  endforeach()
  configure_file(plot_demo.py ${CMAKE_CURRENT_BINARY_DIR}/plot_demo.py COPYONLY)

  foreach(_sm_demo pa10_three_point_path pa10_joystick pa10_retarget pa10_pose_move)
    add_executable(${_sm_demo} ${_sm_demo}.cpp)
    target_link_libraries(${_sm_demo} PRIVATE softmotion_pa10_demos)
    foreach(_sm_opt softmotion_warnings softmotion_sanitizers)
      if(TARGET ${_sm_opt})
        target_link_libraries(${_sm_demo} PRIVATE ${_sm_opt})
      endif()
    endforeach()
    # Each demo runs in ctest (label "examples", like the other examples), output
    # in the build tree, without plots.
    if(NOT DEFINED SOFTMOTION_BUILD_TESTS OR SOFTMOTION_BUILD_TESTS)
      add_test(NAME example_${_sm_demo}
               COMMAND ${_sm_demo} --out ${CMAKE_CURRENT_BINARY_DIR}/out/${_sm_demo} --no-plots)
      set_tests_properties(example_${_sm_demo} PROPERTIES LABELS examples TIMEOUT 120)
    endif()
  endforeach()
endif()

# --- tests (label "unit"), unless the parent project turned tests off ---------
if(NOT DEFINED SOFTMOTION_BUILD_TESTS OR SOFTMOTION_BUILD_TESTS)
  if(NOT TARGET GTest::gtest_main)
    find_package(GTest CONFIG QUIET)
    if(NOT GTest_FOUND)
      find_package(GTest REQUIRED)
    endif()
  endif()
  include(GoogleTest)

  add_executable(softmotion_pa10_tests
    tests/test_model.cpp
    tests/test_kinematics.cpp
    tests/test_controller.cpp
    tests/test_closed_loop.cpp)
  target_link_libraries(softmotion_pa10_tests PRIVATE softmotion_examples_backend GTest::gtest_main)
  foreach(_sm_opt softmotion_warnings softmotion_sanitizers)
    if(TARGET ${_sm_opt})
      target_link_libraries(softmotion_pa10_tests PRIVATE ${_sm_opt})
    endif()
  endforeach()
  gtest_discover_tests(softmotion_pa10_tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS unit TIMEOUT 120
    DISCOVERY_TIMEOUT 60)

  if(_sm_pa10_demos)
    # Short simulated runs of the demos' scenarios: targets, limits, continuity.
    add_executable(softmotion_pa10_demo_tests tests/test_demos.cpp)
    target_link_libraries(softmotion_pa10_demo_tests PRIVATE
      softmotion_pa10_demos nlohmann_json::nlohmann_json GTest::gtest_main)
    foreach(_sm_opt softmotion_warnings softmotion_sanitizers)
      if(TARGET ${_sm_opt})
        target_link_libraries(softmotion_pa10_demo_tests PRIVATE ${_sm_opt})
      endif()
    endforeach()
    gtest_discover_tests(softmotion_pa10_demo_tests
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      PROPERTIES LABELS unit TIMEOUT 120
      DISCOVERY_TIMEOUT 60)
  endif()
endif()
