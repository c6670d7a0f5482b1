# The Python API (docs/python.md): the extension module instructflow._core (pybind11) and its
# package, assembled in build/python/instructflow/ (importable with PYTHONPATH=build/python):
# __init__.py (the documented API and typed results), the compiled module, type stubs,
# py.typed, and a copy of instructflow-worker (model-written code runs only there).
# Like src/cli it sits on top of the stack and may use every module. Not built with the
# sanitizers (an ASan extension cannot be loaded into an uninstrumented interpreter).
set(IFL_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/instructflow)

pybind11_add_module(ifl_python MODULE NO_EXTRAS
  module.cc
  errors.cc
  json_convert.cc
  runtime_options.cc
  py_provider.cc
  bind_scene.cc
  bind_check.cc
  bind_solve.cc
  bind_episode.cc
  bind_store.cc
)
set_target_properties(ifl_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${IFL_PYTHON_PACKAGE_DIR}
  UNITY_BUILD ${IFL_UNITY}
  UNITY_BUILD_BATCH_SIZE ${IFL_UNITY_BATCH})
target_include_directories(ifl_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ifl_python PRIVATE ifl_build_flags)
foreach(module IN LISTS IFL_MODULE_ORDER)
  if(TARGET ifl_${module})
    target_link_libraries(ifl_python PRIVATE ifl::${module})
  endif()
endforeach()

# The pure-Python files, copied when they change; the worker, copied when it is rebuilt.
set(package_files __init__.py _core.pyi py.typed)
set(copied "")
foreach(f IN LISTS package_files)
  add_custom_command(OUTPUT ${IFL_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/instructflow/${f}
            ${IFL_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/instructflow/${f}
    VERBATIM)
  list(APPEND copied ${IFL_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_command(OUTPUT ${IFL_PYTHON_PACKAGE_DIR}/instructflow-worker
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:instructflow-worker>
          ${IFL_PYTHON_PACKAGE_DIR}/instructflow-worker
  DEPENDS instructflow-worker $<TARGET_FILE:instructflow-worker>
  VERBATIM)
add_custom_target(ifl_python_package ALL
  DEPENDS ${copied} ${IFL_PYTHON_PACKAGE_DIR}/instructflow-worker ifl_python)
