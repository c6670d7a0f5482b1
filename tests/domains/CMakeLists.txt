ifl_add_test(NAME domains_blocks_scene_test
  SRCS blocks_scene_test.cc
  DEPS ifl::domains)
ifl_add_test(NAME domains_blocks_goal_test
  SRCS blocks_goal_test.cc
  DEPS ifl::domains)
add_subdirectory(drawing)
ifl_add_test(NAME domains_task_instance_test
  SRCS task_instance_test.cc
  DEPS ifl::domains)
