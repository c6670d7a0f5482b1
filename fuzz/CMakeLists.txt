# libFuzzer targets (docs/fuzzing.md), built only by the `fuzz` preset (IFL_BUILD_FUZZ, clang).
# Every project file is compiled with -fsanitize=fuzzer-no-link,address,undefined
# (cmake/IflWarnings.cmake); a target adds libFuzzer's main when it links. The binaries land in
# build-fuzz/fuzz/<target>; scripts/fuzz.sh runs them on fuzz/corpus/<target>.

# ifl_add_fuzz(<target> DEPS <modules>): fuzz/<target>.cc, one LLVMFuzzerTestOneInput each.
function(ifl_add_fuzz name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ifl_build_flags ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  ifl_use_pch(${name} lib)
endfunction()

ifl_add_fuzz(graph_reply DEPS ifl::graph)
ifl_add_fuzz(constraint DEPS ifl::constraints)
ifl_add_fuzz(action_list DEPS ifl::agents)
ifl_add_fuzz(scene_json DEPS ifl::domains)
ifl_add_fuzz(task_file DEPS ifl::methods)
ifl_add_fuzz(transcript DEPS ifl::llm)
ifl_add_fuzz(exchange_response DEPS ifl::llm)
ifl_add_fuzz(worker_protocol DEPS ifl::program)
