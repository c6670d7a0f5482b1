ifl_add_module(NAME sim
  SRCS ur5e.cc
  MODULES core
  LIBS mujoco::mujoco)
