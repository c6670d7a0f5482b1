ifl_add_bench(NAME bench_render SRCS render_bench.cc DEPS ifl::render ifl::domains)
