ifl_add_module(NAME domains
  SRCS
    drawing/canvas.cc
    drawing/drawing_twin.cc
    drawing/geometry.cc
    drawing/obstacle.cc
    drawing/scene_generator.cc
    drawing/turtle_state.cc
  MODULES core sim)
