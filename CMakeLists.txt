cmake_minimum_required(VERSION 3.16...3.31)
project(softmotion VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Jerk-limited (soft motion) trajectory generation for robot manipulators")

# Top-level (master) build or consumed through add_subdirectory()?
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(SOFTMOTION_MASTER_PROJECT ON)
else()
  set(SOFTMOTION_MASTER_PROJECT OFF)
endif()

option(SOFTMOTION_BUILD_TESTS "Build the unit, property and regression tests" ${SOFTMOTION_MASTER_PROJECT})
option(SOFTMOTION_BUILD_EXAMPLES "Build the examples" ${SOFTMOTION_MASTER_PROJECT})
option(SOFTMOTION_BUILD_CLI "Build the softmotion command-line tool (needs nlohmann-json)" ${SOFTMOTION_MASTER_PROJECT})
option(SOFTMOTION_INSTALL "Generate the install target" ${SOFTMOTION_MASTER_PROJECT})
option(SOFTMOTION_BUILD_BENCHMARKS "Build the Google Benchmark benchmarks" OFF)
option(SOFTMOTION_WERROR "Treat compiler warnings as errors" OFF)
option(SOFTMOTION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SOFTMOTION_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; implies the sanitizers; see scripts/fuzz)" OFF)

if(SOFTMOTION_MASTER_PROJECT AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()

include(cmake/SoftmotionCompileOptions.cmake)

add_subdirectory(src)

if(SOFTMOTION_BUILD_TESTS OR SOFTMOTION_BUILD_BENCHMARKS OR SOFTMOTION_FUZZ)
  add_subdirectory(tests/support)
endif()
if(SOFTMOTION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SOFTMOTION_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SOFTMOTION_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SOFTMOTION_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

option(SOFTMOTION_BUILD_DOCS "Add the 'docs' target (Doxygen API reference)" ${SOFTMOTION_MASTER_PROJECT})
if(SOFTMOTION_BUILD_DOCS)
  add_subdirectory(docs)
endif()

if(SOFTMOTION_INSTALL)
  include(cmake/SoftmotionInstall.cmake)
endif()
