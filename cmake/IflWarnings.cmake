# Warning and sanitizer flags shared by every target of the project (not by dependencies).
add_library(ifl_build_flags INTERFACE)
target_compile_options(ifl_build_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  -Wmisleading-indentation -Wduplicated-cond -Wlogical-op)
if(IFL_WERROR)
  target_compile_options(ifl_build_flags INTERFACE -Werror)
endif()
if(IFL_SANITIZE)
  target_compile_options(ifl_build_flags INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(ifl_build_flags INTERFACE -fsanitize=address,undefined)
endif()
