# Program API files (*.py) are embedded into the library at build time (cmake/IflEmbedText.cmake).
include(IflEmbedText)
ifl_embed_text(prelude_cc program_api.py ifl::domains ProgramApiPrelude)
ifl_embed_text(blocks_api_cc blocks/api.py ifl::blocks ProgramApiSource)

ifl_add_module(NAME domains
  SRCS blocks/program_api.cc ${prelude_cc} ${blocks_api_cc}
  MODULES core sim)
