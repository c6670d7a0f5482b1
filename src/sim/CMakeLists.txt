ifl_add_module(NAME sim
  MODULES core
  LIBS mujoco::mujoco)
