# The fake OpenAI server links the split (non-header-only) Debian cpp-httplib; its pkg-config
# Cflags (PkgConfig::HTTPLIB) must be used or class layouts differ from the library's.
add_library(llm_test_support STATIC fake_openai_server.cc)
target_link_libraries(llm_test_support PUBLIC ifl::llm PkgConfig::HTTPLIB GTest::gtest
                      PRIVATE ifl_build_flags)
target_include_directories(llm_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

ifl_add_test(NAME llm_test
  SRCS openai_provider_test.cc transcript_test.cc response_cache_test.cc
       exchange_provider_test.cc provider_factory_test.cc
  DEPS ifl::llm llm_test_support)
