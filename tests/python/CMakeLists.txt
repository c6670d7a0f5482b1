# The Python API's pytest suite (tests/python/test_*.py), run by Debian's interpreter on the
# package in build/python, from the source root (tests read tests/data by relative path).
# Under the sanitizers the extension is not built (src/python/CMakeLists.txt): the test is
# registered as skipped, with the reason, so the suite's summary shows it did not run.
if(IFL_SANITIZE)
  add_test(NAME python.pytest COMMAND sh -c "echo 'python.pytest skipped under ASan/UBSan: the \
extension is not built with the sanitizers (an ASan module loads only into an interpreter \
started with LD_PRELOAD of libasan, whose own allocations at exit then need leak checking \
off), and the C++ beneath the bindings runs under ASan in the C++ tests; run it in the dev \
build'; exit 77")
  set_tests_properties(python.pytest PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
  return()
endif()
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
