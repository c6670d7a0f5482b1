# The three InstructFlow agents (planner, code generator, constraint generator), the baselines'
# model roles (PRoC3S program writer, LLM³ action-list writer, CaP policy writer), the prompt
# templates they render (prompts/, embedded at build time), exact reasoning-node computations
# and the failure diagnostics handed to the constraint generator.
include(IflEmbedText)
set(IFL_PROMPT_FILES
  shared/system.md
  shared/skill_preface.md
  blocks/skills.md
  drawing/skill_preface.md
  drawing/skills.md
  ycb/skills.md
  roles/planner_construct.md
  roles/planner_revise.md
  roles/code_generator.md
  roles/code_repair.md
  roles/constraint_generator.md
  roles/reask.md
  roles/proc3s_program.md
  roles/proc3s_feedback.md
  roles/llm3_plan.md
  roles/llm3_feedback.md
  roles/cap_policy.md
  roles/code_generator_direct.md
  roles/code_repair_constraint.md
  roles/planner_revise_feedback.md
  roles/goal_judge.md
  roles/goal_judge_vlm.md
)
set(IFL_PROMPT_SRCS "")
set(IFL_PROMPT_TABLE "")
foreach(file IN LISTS IFL_PROMPT_FILES)
  string(MAKE_C_IDENTIFIER ${file} fn)
  ifl_embed_text(cc ../../prompts/${file} ifl::agents::embedded Prompt_${fn})
  list(APPEND IFL_PROMPT_SRCS ${cc})
  string(REGEX REPLACE "\\.md$" "" key ${file})
  string(APPEND IFL_PROMPT_DECLS "std::string_view Prompt_${fn}();\n")
  string(APPEND IFL_PROMPT_TABLE "    {\"${key}\", &Prompt_${fn}},\n")
endforeach()
configure_file(prompt_table.cc.in ${CMAKE_CURRENT_BINARY_DIR}/prompt_table.cc @ONLY)

ifl_add_module(NAME agents
  SRCS
    prompt_library.cc
    model_exchange.cc
    spatial_reasoning.cc
    planner.cc
    code_generator.cc
    program_diff.cc
    failure_diagnostics.cc
    constraint_generator.cc
    direct_code_generator.cc
    action_list.cc
    action_list_writer.cc
    program_writer.cc
    policy_writer.cc
    goal_judge.cc
    thinking.cc
    ${IFL_PROMPT_SRCS}
    ${CMAKE_CURRENT_BINARY_DIR}/prompt_table.cc
  MODULES core graph constraints llm program ccsp domains sim)
