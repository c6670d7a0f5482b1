# The sandboxed Python runtime: the host library (ifl_program) and the worker executable it
# starts (instructflow-worker, built next to the instructflow binary).
include(IflEmbedText)

ifl_add_module(NAME program
  SRCS code_extraction.cc ground_batch.cc process_memory.cc program_error.cc python_program.cc
    worker_process.cc worker_reply.cc worker_zygote.cc
  MODULES core domains
  LIBS fmt::fmt)

# The fuzz build (IFL_BUILD_FUZZ) needs the host library only: no worker executable.
if(IFL_BUILD_FUZZ)
  return()
endif()
ifl_embed_text(helper_cc worker/runtime_helper.py ifl::program RuntimeHelperSource)
# The worker compiles the one core file it needs (the Rng) itself, so that it can be built
# without sanitizers: it limits its own address space, which ASan's shadow memory cannot
# live with.
add_executable(instructflow-worker worker/worker_main.cc worker/lockdown.cc ${helper_cc}
  ${PROJECT_SOURCE_DIR}/src/core/rng.cc)
target_include_directories(instructflow-worker PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(instructflow-worker PRIVATE fmt::fmt nlohmann_json::nlohmann_json pybind11::embed
  PkgConfig::SECCOMP)
if(IFL_SANITIZE)
  target_compile_options(instructflow-worker PRIVATE -Wall -Wextra)
else()
  target_link_libraries(instructflow-worker PRIVATE ifl_build_flags)
endif()
set_target_properties(instructflow-worker PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/src/cli)
target_compile_definitions(ifl_program PRIVATE
  IFL_WORKER_BUILD_PATH="$<TARGET_FILE:instructflow-worker>")
add_dependencies(ifl_program instructflow-worker)
