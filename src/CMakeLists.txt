# The library: header-mostly; the one-axis closed forms are compiled here (STYLE.md §3.2).
configure_file(${PROJECT_SOURCE_DIR}/include/softmotion/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/softmotion/version.hpp @ONLY)

add_library(softmotion
  core/result.cpp
  solver/brake.cpp
  solver/candidate.cpp
  solver/family_cruise.cpp
  solver/family_udu.cpp
  solver/line_axis.cpp
  solver/lone_axis.cpp
  solver/monotone.cpp
  solver/prepared.cpp
  solver/rest_to_rest.cpp
  solver/settle.cpp
  solver/slow_cruise.cpp
  solver/step1.cpp
  solver/step2.cpp
  solver/validate.cpp
  solver/velocity_interface.cpp
  solver/velocity_step2.cpp
  solver/velocity_pulse.cpp
)
add_library(softmotion::softmotion ALIAS softmotion)

include(GenerateExportHeader)
generate_export_header(softmotion
  BASE_NAME SOFTMOTION
  EXPORT_MACRO_NAME SOFTMOTION_API
  EXPORT_FILE_NAME ${PROJECT_BINARY_DIR}/include/softmotion/export.hpp)

target_compile_features(softmotion PUBLIC cxx_std_17)
target_include_directories(softmotion
  PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(softmotion PUBLIC Eigen3::Eigen)
softmotion_apply_internal_options(softmotion)
# The solver never reads errno: without this, every std::sqrt is a sqrtsd
# followed by a test and a branch to libm's sqrt for negative arguments.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(softmotion PRIVATE -fno-math-errno)
endif()
set_target_properties(softmotion PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
if(NOT BUILD_SHARED_LIBS)
  target_compile_definitions(softmotion PUBLIC SOFTMOTION_STATIC_DEFINE)
endif()

# Internal solver headers, for white-box tests only (never installed).
add_library(softmotion_internal INTERFACE)
target_include_directories(softmotion_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

if(SOFTMOTION_BUILD_CLI)
  add_subdirectory(cli)
endif()
