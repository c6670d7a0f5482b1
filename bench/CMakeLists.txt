# Google Benchmark programs; run them from the release preset (see README "Benchmarks").
