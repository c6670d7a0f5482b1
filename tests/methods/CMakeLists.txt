# The InstructFlow loop, the conformance suite of all methods, and own goals, task files and
# the goal judge (docs/own-tasks.md).
ifl_add_test(NAME methods_test
  SRCS loop_test.cc conformance_test.cc goal_test.cc evidence_test.cc plan_check_test.cc
       vision_test.cc
  DEPS ifl::methods ifl_test_support llm_test_support
  NEEDS instructflow-worker)

add_test(NAME cli.run_record_demo_roundtrip
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/methods/cli_roundtrip.sh $<TARGET_FILE:instructflow>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run_record_demo_roundtrip PROPERTIES LABELS unit)

# Every shipped model transcript replays to the outcome it had when recorded.
add_test(NAME methods.shipped_transcripts_replay
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/methods/shipped_transcripts.sh $<TARGET_FILE:instructflow>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# COST: the longest tests start first, so that on a clean clone (no CTest timing history yet)
# `ctest -j2` does not leave them for the end (docs/build.md).
set_tests_properties(methods.shipped_transcripts_replay PROPERTIES LABELS integration COST 60)

# Every shipped transcript is listed in data/transcripts/README.md (and has an expected
# outcome), and every repository path the documents name exists.
add_test(NAME docs.listings_and_references
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/methods/docs_listings.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.listings_and_references PROPERTIES LABELS unit)

