cmake_minimum_required(VERSION 3.25)
project(instructflow VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(IFL_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(IFL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IFL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(IFL_BUILD_BENCH "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(IflWarnings)
include(IflDependencies)
include(IflPch)
include(IflModules)

if(IFL_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

# Modules, lowest layer first. Each folder declares its target with ifl_add_module(),
# naming the modules it may depend on; docs/ARCHITECTURE.md explains the layering and the
# `architecture.layering` test checks that every #include respects it.
set(IFL_MODULE_ORDER core sim render domains program ccsp llm graph constraints agents methods eval report)
foreach(module IN LISTS IFL_MODULE_ORDER)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()
add_subdirectory(src/cli)
# Test helpers shared by several test binaries (and the fake world the CCSP benchmarks use).
if(IFL_BUILD_TESTS OR IFL_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
# The Python API on top of the stack, like the CLI (docs/python.md).
option(IFL_BUILD_PYTHON "Build the Python extension module (build/python/instructflow)" ON)
if(IFL_SANITIZE)
  set(IFL_BUILD_PYTHON OFF)
endif()
if(IFL_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()

# tests/<module>/ and bench/<module>/ mirror src/.
foreach(module IN LISTS IFL_MODULE_ORDER ITEMS cli python)
  if(IFL_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/${module}/CMakeLists.txt)
    add_subdirectory(tests/${module})
  endif()
  if(IFL_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/${module}/CMakeLists.txt)
    add_subdirectory(bench/${module})
  endif()
endforeach()
if(IFL_BUILD_TESTS)
  ifl_add_layering_test()
endif()
