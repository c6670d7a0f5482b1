ifl_add_bench(NAME bench_drawing_twin SRCS drawing_twin_bench.cc DEPS ifl::domains)
