# The fake OpenAI server links the split (non-header-only) Debian cpp-httplib; its pkg-config
# Cflags (PkgConfig::HTTPLIB) must be used or class layouts differ from the library's.
add_library(llm_test_support STATIC fake_openai_server.cc)
target_link_libraries(llm_test_support PUBLIC ifl::llm PkgConfig::HTTPLIB GTest::gtest
                      PRIVATE ifl_build_flags)
target_include_directories(llm_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

ifl_add_test(NAME llm_test
  SRCS openai_provider_test.cc transcript_test.cc response_cache_test.cc sha256_test.cc
       exchange_provider_test.cc provider_factory_test.cc
  DEPS ifl::llm llm_test_support)

# The real third-party server: npm installs @dwmkerr/mock-llm into build/npm in a CTest
# fixture that runs before the tests needing it (skipped inside the test without npm).
add_test(NAME llm.install_mock_llm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_mock_llm.sh ${PROJECT_BINARY_DIR}/npm)
set_tests_properties(llm.install_mock_llm PROPERTIES FIXTURES_SETUP llm_mock_llm LABELS unit
                     TIMEOUT 600)
add_executable(llm_mock_llm_test mock_llm_test.cc)
target_link_libraries(llm_mock_llm_test PRIVATE ifl_build_flags llm_test_support GTest::gtest
                      GTest::gmock GTest::gtest_main)
gtest_discover_tests(llm_mock_llm_test
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  PROPERTIES LABELS unit FIXTURES_REQUIRED llm_mock_llm
             ENVIRONMENT "IFL_BUILD_DIR=${PROJECT_BINARY_DIR}"
  DISCOVERY_TIMEOUT 60)
