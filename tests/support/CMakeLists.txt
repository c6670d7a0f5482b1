# Compiled once and linked by every test binary that needs them.
# The fake grounder/simulator pair of the CCSP tests, also used by the CCSP benchmarks (which
# build with IFL_BUILD_TESTS=OFF in the release preset).
add_library(ifl_fake_world STATIC ${PROJECT_SOURCE_DIR}/tests/ccsp/fake_world.cc)
target_link_libraries(ifl_fake_world PUBLIC ifl::ccsp PRIVATE ifl_build_flags)
target_include_directories(ifl_fake_world PUBLIC ${PROJECT_SOURCE_DIR}/tests/ccsp)
ifl_use_pch(ifl_fake_world lib)

if(IFL_BUILD_TESTS)
  # The scripted fixture provider (agents, methods) and the small Unstack scene of the runtime
  # tests (program).
  add_library(ifl_test_support STATIC scripted_provider.cc
    ${PROJECT_SOURCE_DIR}/tests/program/test_scene.cc)
  target_link_libraries(ifl_test_support PUBLIC ifl::llm ifl::program ifl::domains
                        PRIVATE ifl_build_flags)
  target_include_directories(ifl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/tests/program)
  ifl_use_pch(ifl_test_support lib)
endif()

# Generated stand-ins for the YCB google_16k meshes (tests and the YCB benchmarks; built also
# with IFL_BUILD_TESTS=OFF).
add_library(ifl_ycb_standins STATIC ycb_standin_meshes.cc)
target_link_libraries(ifl_ycb_standins PUBLIC ifl::sim PRIVATE ifl_build_flags)
target_include_directories(ifl_ycb_standins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
ifl_use_pch(ifl_ycb_standins lib)
