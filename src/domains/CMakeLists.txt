# Tasks of every benchmark domain: scene generators, belief text, goal checks, registry, and
# the Python API files model-written programs run against.
#
# Program API files (*.py) are embedded into the library at build time (cmake/IflEmbedText.cmake).
include(IflEmbedText)
ifl_embed_text(prelude_cc program_api.py ifl::domains ProgramApiPrelude)
ifl_embed_text(blocks_api_cc blocks/api.py ifl::blocks ProgramApiSource)
ifl_embed_text(drawing_api_cc drawing/api.py ifl::drawing ProgramApiSource)
ifl_embed_text(ycb_api_cc ycb/api.py ifl::ycb ProgramApiSource)

# One source per line so that new domains slot in beside these.
set(IFL_DOMAINS_SRCS
  task_registry.cc
  task_catalog.cc
  scene_json.cc
  object_box.cc
  scene_validation.cc
  blocks/colors.cc
  blocks/belief_text.cc
  blocks/scene_generators.cc
  blocks/site_sampler.cc
  blocks/goal_checks.cc
  blocks/blocks_tasks.cc
  blocks/program_api.cc
  blocks/blocks_instance.cc
  drawing/arrow_check.cc
  drawing/canvas.cc
  drawing/drawing_instance.cc
  drawing/drawing_task.cc
  drawing/drawing_twin.cc
  drawing/embodied_drawing_twin.cc
  drawing/enclosed_check.cc
  drawing/geometry.cc
  drawing/letter_check.cc
  drawing/obstacle.cc
  drawing/program_api.cc
  drawing/scene_generator.cc
  drawing/star_check.cc
  drawing/stroke_graph.cc
  drawing/turtle_state.cc
  ycb/ycb_geometry.cc
  ycb/ycb_scenes.cc
  ycb/ycb_goal_checks.cc
  ycb/grasp_sampler.cc
  ycb/program_api.cc
  ycb/ycb_simulator.cc
  ycb/ycb_tasks.cc
  traps/traps_scenes.cc
  traps/traps_checks.cc
  traps/traps_tasks.cc
  traps/far_canvas.cc
  ${prelude_cc}
  ${blocks_api_cc}
  ${drawing_api_cc}
  ${ycb_api_cc}
)
ifl_add_module(NAME domains
  SRCS ${IFL_DOMAINS_SRCS}
  MODULES core sim)
