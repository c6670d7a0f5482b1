ifl_add_module(NAME llm
  SRCS accounting.cc chat.cc command_provider.cc exchange_provider.cc limited_provider.cc
       message.cc openai_provider.cc provider_factory.cc record_provider.cc replay_provider.cc
       response_cache.cc resume_provider.cc transcript.cc
  MODULES core
  LIBS CURL::libcurl OpenSSL::Crypto SQLite::SQLite3 Threads::Threads)
