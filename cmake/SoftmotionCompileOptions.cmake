# Internal interface targets: warnings and sanitizers for softmotion's own targets only.
# Nothing here leaks into consumers (no global flags, no add_definitions).
add_library(softmotion_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(softmotion_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
    -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
  if(SOFTMOTION_WERROR)
    target_compile_options(softmotion_warnings INTERFACE -Werror)
  endif()
elseif(MSVC)
  target_compile_options(softmotion_warnings INTERFACE /W4 $<$<BOOL:${SOFTMOTION_WERROR}>:/WX>)
endif()

add_library(softmotion_sanitizers INTERFACE)
if(SOFTMOTION_SANITIZE OR SOFTMOTION_FUZZ)
  target_compile_options(softmotion_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(softmotion_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
if(SOFTMOTION_FUZZ)
  # libFuzzer's coverage feedback for the library and the test support too, not
  # only for the harness files (tests/fuzz links -fsanitize=fuzzer itself).
  target_compile_options(softmotion_sanitizers INTERFACE -fsanitize=fuzzer-no-link)
endif()

# The installed library cannot link the two interface targets above (they are not
# exported), so it takes their options directly.
function(softmotion_apply_internal_options target)
  target_compile_options(${target} PRIVATE $<TARGET_PROPERTY:softmotion_warnings,INTERFACE_COMPILE_OPTIONS>
                                           $<TARGET_PROPERTY:softmotion_sanitizers,INTERFACE_COMPILE_OPTIONS>)
  target_link_options(${target} PRIVATE $<TARGET_PROPERTY:softmotion_sanitizers,INTERFACE_LINK_OPTIONS>)
  if(SOFTMOTION_SANITIZE OR SOFTMOTION_FUZZ)
    # A sanitized static library cannot be linked without the sanitizer runtimes, so
    # every consumer needs them: the examples, the package tests' consumers, an
    # install of this build. (PRIVATE link options of a static library reach no one.)
    target_link_options(${target} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()
