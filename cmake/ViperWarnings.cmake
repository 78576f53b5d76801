# Warning and sanitizer flags applied to every viper target through viper_set_warnings().
add_library(viper_build_flags INTERFACE)
target_compile_options(viper_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
if(VIPER_WERROR)
  target_compile_options(viper_build_flags INTERFACE -Werror)
endif()
if(VIPER_SANITIZE)
  target_compile_options(viper_build_flags INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(viper_build_flags INTERFACE -fsanitize=address,undefined)
endif()

function(viper_set_warnings target)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:viper_build_flags>)
endfunction()
