# Planning methods behind one Method interface: InstructFlow now; PRoC3S, LLM³, CaP and the
# ablations slot in as further strategies. Shared: plan checking (load, CCSP, execute, goal
# check), the episode record and the readable trace.
ifl_add_module(NAME methods
  SRCS
    plan_check.cc
    episode_record.cc
    episode_recorder.cc
    task_inputs.cc
    text_trace.cc
    instructflow_method.cc
    method_registry.cc
  MODULES core graph constraints llm program ccsp domains sim agents)
target_compile_definitions(ifl_methods PRIVATE IFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
