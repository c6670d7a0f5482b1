# The cost of keeping the transcript `run` keeps by default (docs/llm-transcripts.md): a
# shipped transcript's episode replayed with and without a record: wrapper (starts
# instructflow-worker processes).
ifl_add_bench(NAME bench_transcript_overhead
  SRCS transcript_overhead_bench.cc
  DEPS ifl::methods ifl::llm ifl::domains ifl::program)
target_compile_definitions(bench_transcript_overhead PRIVATE IFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_transcript_overhead instructflow-worker)
