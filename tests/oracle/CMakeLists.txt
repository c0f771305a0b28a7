# Time-optimality oracle (GLPK LP) and its property test.
#
# GLPK installs no CMake package configuration, so look for the header and the
# library directly. The oracle is part of the property suite: when the tests are
# built, GLPK is required.
find_path(GLPK_INCLUDE_DIR NAMES glpk.h)
find_library(GLPK_LIBRARY NAMES glpk)
mark_as_advanced(GLPK_INCLUDE_DIR GLPK_LIBRARY)
if(NOT GLPK_INCLUDE_DIR OR NOT GLPK_LIBRARY)
  message(FATAL_ERROR
    "GLPK not found (glpk.h: ${GLPK_INCLUDE_DIR}, library: ${GLPK_LIBRARY}). The time-optimality oracle in "
    "tests/oracle needs it: install the GLPK development package (Debian/Ubuntu: apt-get install libglpk-dev), "
    "point CMake at it with -DGLPK_INCLUDE_DIR=... -DGLPK_LIBRARY=..., or configure with -DSOFTMOTION_BUILD_TESTS=OFF.")
endif()

softmotion_add_test(test_time_optimality LABEL property SOURCES lp_oracle.cpp test_time_optimality.cpp)
# SYSTEM: GLPK's header is not held to softmotion's warning flags.
target_include_directories(test_time_optimality SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(test_time_optimality PRIVATE ${GLPK_LIBRARY})

softmotion_add_test(test_velocity_durations LABEL property SOURCES lp_oracle.cpp test_velocity_durations.cpp)
target_include_directories(test_velocity_durations SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(test_velocity_durations PRIVATE ${GLPK_LIBRARY})

softmotion_add_test(test_reachability_oracle LABEL property SOURCES lp_oracle.cpp test_reachability_oracle.cpp)
target_include_directories(test_reachability_oracle SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(test_reachability_oracle PRIVATE ${GLPK_LIBRARY})
