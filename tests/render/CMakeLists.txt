ifl_add_test(NAME render_test SRCS render_test.cc DEPS ifl::render)
