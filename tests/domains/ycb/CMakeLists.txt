ifl_add_test(NAME domains_ycb_objects_test SRCS ycb_objects_test.cc DEPS ifl::domains)
ifl_add_test(NAME domains_ycb_scene_test SRCS ycb_scene_test.cc DEPS ifl::domains)
ifl_add_test(NAME domains_ycb_twin_test SRCS ycb_twin_test.cc DEPS ifl::domains)
ifl_add_test(NAME domains_ycb_goal_test SRCS ycb_goal_test.cc DEPS ifl::domains)
