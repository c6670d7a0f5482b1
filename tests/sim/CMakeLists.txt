ifl_add_test(NAME sim_twin_test SRCS twin_test.cc DEPS ifl::sim)
