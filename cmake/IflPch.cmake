# Precompiled headers. Measured on the first-wave build (docs/build.md): a translation unit
# spent 40-60 % of its 8-20 s compile parsing the same third-party and standard headers
# (nlohmann-json, fmt, Eigen, gtest/gmock, CLI11, libstdc++). Each flavour below is compiled
# once, in its own small target, and every project target reuses it (REUSE_FROM), so a clean
# build parses these headers four times instead of ~270 times. -Winvalid-pch makes a
# mismatch between a target's flags and the header's visible.
option(IFL_PCH "Use precompiled headers" ON)

set(IFL_PCH_STD
  <algorithm> <array> <atomic> <chrono> <cmath> <cstdint> <cstdio> <cstdlib> <cstring>
  <expected> <filesystem> <fstream> <functional> <map> <memory> <mutex> <numbers> <optional>
  <set> <span> <sstream> <string> <string_view> <thread> <unordered_map> <utility> <variant>
  <vector>)
set(IFL_PCH_LIB ${IFL_PCH_STD} <fmt/core.h> <fmt/format.h> <nlohmann/json.hpp> <Eigen/Geometry>)

# ifl_pch_flavour(<name> LIBS <targets> HEADERS <headers>): the targets ifl_pch_<name> and
# ifl_pch_<name>_pic that compile the precompiled header once with the project's flags, for
# executables and for (position-independent) libraries: GCC refuses a header compiled with
# other -fPIC/-fPIE flags.
function(ifl_pch_flavour name)
  cmake_parse_arguments(ARG "" "" "LIBS;HEADERS" ${ARGN})
  foreach(variant IN ITEMS "" _pic)
    set(target ifl_pch_${name}${variant})
    add_library(${target} OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_stub.cc)
    target_link_libraries(${target} PRIVATE ifl_build_flags ${ARG_LIBS})
    target_precompile_headers(${target} PRIVATE ${ARG_HEADERS})
    if(variant STREQUAL "_pic")
      set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    endif()
  endforeach()
endfunction()

if(IFL_PCH)
  add_compile_options(-Winvalid-pch)
  ifl_pch_flavour(lib LIBS fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen
    HEADERS ${IFL_PCH_LIB})
  ifl_pch_flavour(cli LIBS fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen CLI11::CLI11
    HEADERS ${IFL_PCH_LIB} <CLI/CLI.hpp>)
  if(IFL_BUILD_TESTS)
    ifl_pch_flavour(test LIBS fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen GTest::gtest
      GTest::gmock HEADERS ${IFL_PCH_LIB} <gtest/gtest.h> <gmock/gmock.h>)
  endif()
endif()

# ifl_use_pch(<target> <flavour>): compile `target` with the precompiled header of `flavour`.
# Libraries are position-independent (the Python extension links the modules), executables
# are not.
function(ifl_use_pch target flavour)
  get_target_property(type ${target} TYPE)
  if(NOT type STREQUAL "EXECUTABLE")
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    set(flavour ${flavour}_pic)
  endif()
  if(IFL_PCH)
    target_precompile_headers(${target} REUSE_FROM ifl_pch_${flavour})
  endif()
endfunction()
