# The fake OpenAI server links the split (non-header-only) Debian cpp-httplib; its pkg-config
# Cflags (PkgConfig::HTTPLIB) must be used or class layouts differ from the library's.
add_library(llm_test_support STATIC fake_openai_server.cc)
target_link_libraries(llm_test_support PUBLIC ifl::llm PkgConfig::HTTPLIB GTest::gtest
                      PRIVATE ifl_build_flags)
target_include_directories(llm_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
ifl_use_pch(llm_test_support test)

ifl_add_test(NAME llm_test
  SRCS openai_provider_test.cc transcript_test.cc response_cache_test.cc
       exchange_provider_test.cc provider_factory_test.cc resume_provider_test.cc
  DEPS ifl::llm llm_test_support)

# The real third-party server: npm installs @dwmkerr/mock-llm into build/npm in a CTest
# fixture that runs before the tests needing it (skipped inside the test without npm). A binary
# of its own, so that only these tests wait for the fixture.
add_test(NAME llm.install_mock_llm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_mock_llm.sh ${PROJECT_BINARY_DIR}/npm)
set_tests_properties(llm.install_mock_llm PROPERTIES FIXTURES_SETUP llm_mock_llm LABELS unit
                     TIMEOUT 600)
ifl_add_test(NAME llm_mock_llm_test SRCS mock_llm_test.cc DEPS llm_test_support
  PROPERTIES FIXTURES_REQUIRED llm_mock_llm)
