ifl_add_module(NAME sim
  SRCS ur5e.cc twin.cc scene.cc ycb_objects.cc ply_mesh.cc convex_hull.cc convex_decomposition.cc
       ycb_shapes.cc
  MODULES core
  LIBS mujoco::mujoco qhull_r)
