# One source per line: each subcommand is one command_<name>.cc registered in commands.cc.
add_executable(instructflow
  main.cc
  commands.cc
  scene_source.cc
  twin_option.cc
  numeric_options.cc
  command_scene.cc
  command_check.cc
  command_llm.cc
  episode_report.cc
  episode_runner.cc
  command_run.cc
  command_demo.cc
  command_solve.cc
  bench_grid.cc
  command_bench.cc
  subprocess.cc
  slurm_client.cc
  bench_slurm_run.cc
  command_bench_slurm.cc
  command_report.cc
  command_tasks.cc
  command_render.cc
)
target_include_directories(instructflow PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(instructflow PRIVATE ifl_build_flags CLI11::CLI11 spdlog::spdlog)
ifl_use_pch(instructflow cli)
# Unity batches like the modules (each command file instantiates the same CLI11/json/fmt code).
set_target_properties(instructflow PROPERTIES UNITY_BUILD ${IFL_UNITY} UNITY_BUILD_BATCH_SIZE ${IFL_UNITY_BATCH})
# The CLI sits on top: it may use every module that exists.
foreach(module IN LISTS IFL_MODULE_ORDER)
  if(TARGET ifl_${module})
    target_link_libraries(instructflow PRIVATE ifl::${module})
  endif()
endforeach()

# `build/instructflow` for users (the README's commands); the binary itself stays next to
# instructflow-worker, which the runtime looks for beside the running executable.
add_custom_command(TARGET instructflow POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:instructflow> ${PROJECT_BINARY_DIR}/instructflow
  VERBATIM)
