ifl_add_module(NAME sim
  SRCS ur5e.cc twin.cc
  MODULES core
  LIBS mujoco::mujoco)
