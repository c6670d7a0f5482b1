ifl_add_test(NAME sim_test SRCS ur5e_test.cc twin_test.cc ycb_shapes_test.cc DEPS ifl::sim ifl_ycb_standins)
