# The Python API's pytest suite (tests/python/test_*.py), run by Debian's interpreter on the
# package in build/python, from the source root (tests read tests/data by relative path).
if(NOT IFL_BUILD_PYTHON)
  return()
endif()
add_test(NAME python.pytest
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES
  LABELS unit
  COST 20
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;IFL_BUILD_DIR=${PROJECT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
