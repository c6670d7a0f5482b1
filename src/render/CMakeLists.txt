ifl_add_module(NAME render
  SRCS image.cc scene_renderer.cc world_state_json.cc canvas.cc
  MODULES core sim
  LIBS mujoco::mujoco PkgConfig::OSMESA ifl_lodepng PkgConfig::CAIRO)
