# Planning methods behind one Method interface: InstructFlow, its two ablations and the
# baselines PRoC3S, LLM³ and Code-as-Policies (docs/methods.md). Shared: plan checking (load,
# CCSP, execute, goal check), the episode record and the readable trace.
ifl_add_module(NAME methods
  SRCS
    plan_check.cc
    constraint_evidence.cc
    solve_options.cc
    episode_record.cc
    episode_recorder.cc
    task_inputs.cc
    goal_instance.cc
    task_file.cc
    text_trace.cc
    instructflow_method.cc
    baseline_episode.cc
    proc3s_method.cc
    llm3_method.cc
    cap_method.cc
    no_planner_method.cc
    no_constraints_method.cc
    method_registry.cc
  MODULES core graph constraints llm program ccsp domains sim agents
  LIBS tomlplusplus::tomlplusplus)
target_compile_definitions(ifl_methods PRIVATE IFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
