# libFuzzer harnesses (SOFTMOTION_FUZZ=ON, clang only). scripts/fuzz configures a
# build with them, runs each for a given time under ASan + UBSan and reports the
# findings; docs/reliability.md ("Fuzzing") says what each harness checks.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SOFTMOTION_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(scripts/fuzz does)")
endif()

# The independent profile checker of the unit and property tests returns
# ::testing::AssertionResult, so the harnesses link GoogleTest (not its main).
find_package(GTest CONFIG QUIET)
if(NOT GTest_FOUND)
  find_package(GTest REQUIRED)
endif()
add_library(softmotion_fuzz_support STATIC ${PROJECT_SOURCE_DIR}/tests/support/reference.cpp)
target_include_directories(softmotion_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(softmotion_fuzz_support
  PUBLIC softmotion_random softmotion::softmotion GTest::gtest
  PRIVATE softmotion_warnings softmotion_sanitizers)
# The checker re-integrates in long double on purpose; clang's -Wdouble-promotion
# (unlike GCC's, which only covers float) flags every such conversion.
# (A source property, so that it comes after the warnings target's options.)
set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/support/reference.cpp PROPERTIES
                            COMPILE_OPTIONS -Wno-double-promotion)

# softmotion_add_fuzzer(<name> [SOURCES <extra files...>])
function(softmotion_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE softmotion_fuzz_support softmotion_warnings softmotion_sanitizers)
endfunction()

softmotion_add_fuzzer(fuzz_step1)
softmotion_add_fuzzer(fuzz_step2)
softmotion_add_fuzzer(fuzz_sync)
softmotion_add_fuzzer(fuzz_path)
softmotion_add_fuzzer(fuzz_pose)

# The CLI's parsing, calculation and answer layers (not its main()).
find_package(nlohmann_json 3 CONFIG QUIET)
if(nlohmann_json_FOUND)
  softmotion_add_fuzzer(fuzz_cli_json SOURCES
    ${PROJECT_SOURCE_DIR}/src/cli/problem_json.cpp
    ${PROJECT_SOURCE_DIR}/src/cli/commands.cpp
    ${PROJECT_SOURCE_DIR}/src/cli/answer_json.cpp
    ${PROJECT_SOURCE_DIR}/src/cli/pose_json.cpp)
  target_include_directories(fuzz_cli_json PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
  target_link_libraries(fuzz_cli_json PRIVATE nlohmann_json::nlohmann_json)
else()
  message(WARNING "softmotion: nlohmann-json not found, fuzz_cli_json is not built")
endif()
