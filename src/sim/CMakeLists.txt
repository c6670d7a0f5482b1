ifl_add_module(NAME sim
  SRCS twin.cc
  MODULES core
  LIBS mujoco::mujoco)
