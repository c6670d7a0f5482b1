# Tasks of every benchmark domain: scene generators, belief text, goal checks, registry.
# One source per line so that the drawing and program-API files slot in beside these.
set(IFL_DOMAINS_SRCS
  task_registry.cc
  scene_json.cc
  blocks/colors.cc
  blocks/belief_text.cc
  blocks/scene_generators.cc
  blocks/goal_checks.cc
  blocks/blocks_tasks.cc
  ycb/ycb_geometry.cc
  ycb/ycb_scenes.cc
  ycb/ycb_goal_checks.cc
  ycb/grasp_sampler.cc
  ycb/ycb_tasks.cc
)
ifl_add_module(NAME domains
  SRCS ${IFL_DOMAINS_SRCS}
  MODULES core sim)
