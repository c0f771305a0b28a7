# The documentation's programs (docs/snippets/*.cpp) are compiled and run, and the
# guides that show them are checked to contain them verbatim (label `docs`).
file(GLOB snippets CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/snippets/*.cpp)
foreach(src ${snippets})
  get_filename_component(name ${src} NAME_WE)
  add_executable(snippet_${name} ${src})
  target_link_libraries(snippet_${name} PRIVATE softmotion::softmotion softmotion_warnings softmotion_sanitizers)
  add_test(NAME docs_snippet_${name} COMMAND snippet_${name})
  set_tests_properties(docs_snippet_${name} PROPERTIES LABELS docs TIMEOUT 120)
endforeach()

softmotion_add_test(test_docs LABEL docs SOURCES test_docs.cpp)
target_compile_definitions(test_docs PRIVATE SOFTMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The warning-free Doxygen build is the test docs_doxygen, in docs/CMakeLists.txt
# (the docs target is defined after the tests).
