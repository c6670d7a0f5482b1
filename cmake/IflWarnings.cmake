# Warning and sanitizer flags shared by every target of the project (not by dependencies).
add_library(ifl_build_flags INTERFACE)
target_compile_options(ifl_build_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  -Wmisleading-indentation)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC only (clang, used by the fuzz build, does not know them).
  target_compile_options(ifl_build_flags INTERFACE -Wduplicated-cond -Wlogical-op)
elseif(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # libstdc++ 12's std::stable_partition calls std::get_temporary_buffer, deprecated in C++20;
  # clang reports that in the project's instantiations.
  target_compile_options(ifl_build_flags INTERFACE -Wno-deprecated-declarations)
endif()
if(IFL_WERROR)
  target_compile_options(ifl_build_flags INTERFACE -Werror)
endif()
if(IFL_SANITIZE)
  target_compile_options(ifl_build_flags INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(ifl_build_flags INTERFACE -fsanitize=address,undefined)
endif()
if(IFL_BUILD_FUZZ)
  # Coverage instrumentation for libFuzzer plus ASan and UBSan in every project file; the
  # fuzz targets add -fsanitize=fuzzer when they link (fuzz/CMakeLists.txt).
  target_compile_options(ifl_build_flags INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
endif()
