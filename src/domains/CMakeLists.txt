ifl_add_module(NAME domains
  SRCS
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
  MODULES core sim)
