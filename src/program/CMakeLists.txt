ifl_add_module(NAME program
  MODULES core)
