# Tests: GoogleTest through ctest, labels unit / property / regression / compile / package / long.
find_package(GTest CONFIG QUIET)
if(NOT GTest_FOUND)
  find_package(GTest REQUIRED)  # Debian's libgtest-dev also ships the FindGTest module path
endif()
include(GoogleTest)

# Shared test helpers (independent integration, matchers) on top of the generators.
add_library(softmotion_test_support STATIC support/reference.cpp)
target_include_directories(softmotion_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(softmotion_test_support
  PUBLIC softmotion_random softmotion::softmotion GTest::gtest
  PRIVATE softmotion_warnings softmotion_sanitizers)

# softmotion_add_test(<name> LABEL <label> SOURCES <files...> [INTERNAL])
function(softmotion_add_test name)
  cmake_parse_arguments(ARG "INTERNAL" "LABEL;TIMEOUT" "SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE softmotion_test_support GTest::gtest_main
                        softmotion_warnings softmotion_sanitizers)
  if(ARG_INTERNAL)
    target_link_libraries(${name} PRIVATE softmotion_internal)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit)
add_subdirectory(property)
add_subdirectory(regression)
add_subdirectory(oracle)
if(TARGET softmotion_cli)
  add_subdirectory(cli)
endif()
add_subdirectory(compile)
add_subdirectory(docs)
if(SOFTMOTION_INSTALL)
  add_subdirectory(package)
endif()
add_subdirectory(sweep)
