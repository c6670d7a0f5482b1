ifl_add_module(NAME sim
  SRCS ur5e.cc twin.cc scene.cc ycb_objects.cc ply_mesh.cc
  MODULES core
  LIBS mujoco::mujoco)
