# Warning and sanitizer flags applied to every viper target through viper_set_warnings().
add_library(viper_build_flags INTERFACE)
target_compile_options(viper_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
                       # GCC 12 also warns on designated initializers that leave members to
                       # their defaults ({.type = "sphere", .count = 16}), the idiom the option
                       # and command structs are made for; clang does not.
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-missing-field-initializers>)
if(VIPER_WERROR)
  target_compile_options(viper_build_flags INTERFACE -Werror)
endif()
if(VIPER_SANITIZE)
  target_compile_options(viper_build_flags INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(viper_build_flags INTERFACE -fsanitize=address,undefined)
endif()

# Under the sanitizers every executable (tests, tools and `viper` itself, which the CLI tests
# run) gets the same run-time options and third-party leak suppressions:
# cmake/sanitizer_defaults.cpp.
function(viper_set_warnings target)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:viper_build_flags>)
  get_target_property(type ${target} TYPE)
  if(VIPER_SANITIZE AND type STREQUAL "EXECUTABLE")
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/sanitizer_defaults.cpp)
  endif()
endfunction()
