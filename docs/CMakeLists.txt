# API reference: Doxygen (Debian `doxygen`) over the public headers.
#   cmake --build build/release --target docs   ->  build/release/docs/html/index.html
# The build fails on any Doxygen warning (an undocumented public name included),
# so the reference stays complete; tests/docs checks it in the default test run
# when doxygen is installed.
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "softmotion: doxygen not found, no 'docs' target (apt-get install doxygen)")
  return()
endif()
set(SOFTMOTION_DOXYGEN_INPUT "${PROJECT_SOURCE_DIR}/include/softmotion ${PROJECT_SOURCE_DIR}/docs/api_mainpage.md")
set(SOFTMOTION_DOXYGEN_OUTPUT "${CMAKE_CURRENT_BINARY_DIR}")
configure_file(Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)
add_custom_target(docs
  COMMAND Doxygen::doxygen "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
  COMMENT "Doxygen: API reference in ${CMAKE_CURRENT_BINARY_DIR}/html"
  VERBATIM)

# The API reference builds without a Doxygen warning (label docs, default run).
if(SOFTMOTION_BUILD_TESTS)
  add_test(NAME docs_doxygen COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target docs)
  set_tests_properties(docs_doxygen PROPERTIES LABELS docs TIMEOUT 300)
endif()
