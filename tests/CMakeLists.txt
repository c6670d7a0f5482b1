# Test suites mirror src/: tests/<module>/<file>_test.cc.
add_subdirectory(core)
