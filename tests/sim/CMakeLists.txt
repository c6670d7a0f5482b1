ifl_add_test(NAME sim_ur5e_test
  SRCS ur5e_test.cc
  DEPS ifl::sim)
ifl_add_test(NAME sim_twin_test SRCS twin_test.cc DEPS ifl::sim)
