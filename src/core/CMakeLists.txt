ifl_add_module(NAME core
  SRCS action.cc concurrency_limit.cc error.cc json.cc json_candidates.cc pose.cc rng.cc sha256.cc
    bounded_read.cc terminal_text.cc violation.cc
  LIBS fmt::fmt Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads OpenSSL::Crypto)
