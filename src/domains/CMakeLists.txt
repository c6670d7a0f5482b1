# Tasks of every benchmark domain: scene generators, belief text, goal checks, registry.
# One source per line so that new domains slot in beside these.
set(IFL_DOMAINS_SRCS
  task_registry.cc
  scene_json.cc
  blocks/colors.cc
  blocks/belief_text.cc
  blocks/scene_generators.cc
  blocks/goal_checks.cc
  blocks/blocks_tasks.cc
  drawing/arrow_check.cc
  drawing/canvas.cc
  drawing/drawing_task.cc
  drawing/drawing_twin.cc
  drawing/embodied_drawing_twin.cc
  drawing/enclosed_check.cc
  drawing/geometry.cc
  drawing/letter_check.cc
  drawing/obstacle.cc
  drawing/scene_generator.cc
  drawing/star_check.cc
  drawing/stroke_graph.cc
  drawing/turtle_state.cc
)
ifl_add_module(NAME domains
  SRCS ${IFL_DOMAINS_SRCS}
  MODULES core sim)
