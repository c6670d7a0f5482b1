add_executable(instructflow main.cc commands.cc)
target_include_directories(instructflow PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(instructflow PRIVATE ifl_build_flags ifl::core ifl::sim CLI11::CLI11 spdlog::spdlog)
