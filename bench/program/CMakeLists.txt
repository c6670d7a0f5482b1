ifl_add_bench(NAME bench_program_runtime SRCS bench_program_runtime.cc DEPS ifl::program ifl::domains)
add_dependencies(bench_program_runtime instructflow-worker)
