# Precompiled headers. Measured on the first-wave build (docs/build.md): a translation unit
# spent 40-60 % of its 8-20 s compile parsing the same third-party and standard headers
# (nlohmann-json, fmt, Eigen, gtest/gmock, CLI11, libstdc++). Each flavour below is compiled
# once, in its own small target, and every project target reuses it (REUSE_FROM), so a clean
# build parses these headers three times instead of ~270 times. -Winvalid-pch makes a
# mismatch between a target's flags and the header's visible.
option(IFL_PCH "Use precompiled headers" ON)

# The test programs' own code (assertions, fixtures, scene set-up) is compiled without
# optimisation and with line tables only: measured on three test files (docs/build.md), -O0 -g1
# compiles in 0.5-0.6 of the time of -O2 -g, and the code under test, the module libraries, keeps
# the build type's flags. Every target of the `test` precompiled-header flavour gets these flags,
# so the header and its users always match.
set(IFL_TEST_FLAGS "-O0;-g1" CACHE STRING "Extra compile flags of the test programs' own code")

set(IFL_PCH_STD
  <algorithm> <array> <atomic> <chrono> <cmath> <cstdint> <cstdio> <cstdlib> <cstring>
  <expected> <filesystem> <fstream> <functional> <map> <memory> <mutex> <numbers> <optional>
  <set> <span> <sstream> <string> <string_view> <thread> <unordered_map> <utility> <variant>
  <vector>)
set(IFL_PCH_LIB ${IFL_PCH_STD} <fmt/core.h> <fmt/format.h> <nlohmann/json.hpp> <Eigen/Geometry>)

# ifl_pch_flavour(<name> LIBS <targets> HEADERS <headers>): the target ifl_pch_<name> that compiles
# the precompiled header once with the project's flags. Everything is compiled with -fPIC (the
# Python extension links the modules; GCC refuses a header compiled with other -fPIC/-fPIE flags),
# so one header per flavour serves libraries and executables alike.
function(ifl_pch_flavour name)
  cmake_parse_arguments(ARG "" "" "LIBS;HEADERS" ${ARGN})
  set(target ifl_pch_${name})
  add_library(${target} OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_stub.cc)
  target_link_libraries(${target} PRIVATE ifl_build_flags ${ARG_LIBS})
  target_precompile_headers(${target} PRIVATE ${ARG_HEADERS})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(name STREQUAL "test")
    target_compile_options(${target} PRIVATE ${IFL_TEST_FLAGS})
  endif()
endfunction()

if(IFL_PCH)
  add_compile_options(-Winvalid-pch)
  ifl_pch_flavour(lib LIBS fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen
    HEADERS ${IFL_PCH_LIB})
  if(NOT IFL_BUILD_FUZZ)  # the fuzz build has no CLI
    ifl_pch_flavour(cli LIBS fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen CLI11::CLI11
      HEADERS ${IFL_PCH_LIB} <CLI/CLI.hpp>)
  endif()
  if(IFL_BUILD_TESTS)
    ifl_pch_flavour(test LIBS fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen GTest::gtest
      GTest::gmock HEADERS ${IFL_PCH_LIB} <gtest/gtest.h> <gmock/gmock.h>)
  endif()
endif()

# ifl_use_pch(<target> <flavour>): compile `target` with the precompiled header of `flavour`.
# Libraries are position-independent (the Python extension links the modules); executables are
# compiled with -fPIC too (and still linked as PIE), so that they share the libraries' header.
function(ifl_use_pch target flavour)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    target_compile_options(${target} PRIVATE -fPIC)
  else()
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  if(flavour STREQUAL "test")
    target_compile_options(${target} PRIVATE ${IFL_TEST_FLAGS})
  endif()
  if(IFL_PCH)
    target_precompile_headers(${target} REUSE_FROM ifl_pch_${flavour})
  endif()
endfunction()
