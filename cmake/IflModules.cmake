# ifl_add_module(NAME <module> [SRCS ...] [MODULES <lower modules>] [LIBS <third-party targets>])
#
# Declares the static library ifl_<module> (alias ifl::<module>) built from src/<module>.
# MODULES lists the project modules this one may use; they are linked publicly and recorded,
# so that the layering test can reject an #include of any other module.
set_property(GLOBAL PROPERTY IFL_MODULES "")
option(IFL_UNITY "Compile each module library as unity batches" ON)
set(IFL_UNITY_BATCH 6 CACHE STRING "Source files per unity batch of a module library")

function(ifl_add_module)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;MODULES;LIBS" ${ARGN})
  set(target ifl_${ARG_NAME})
  if(ARG_SRCS)
    add_library(${target} STATIC ${ARG_SRCS})
    set(scope PUBLIC)
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(ifl::${ARG_NAME} ALIAS ${target})
  # Position-independent, so that the Python extension (src/python) can link the modules.
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} ${scope} ${PROJECT_SOURCE_DIR}/src)
  if(ARG_SRCS)
    target_link_libraries(${target} PRIVATE ifl_build_flags)
    ifl_use_pch(${target} lib)
    # Unity build: most of a translation unit's time is instantiating and optimising the same
    # json/fmt/Eigen templates, so the module's files are compiled IFL_UNITY_BATCH at a time.
    # Names in a file's anonymous namespace must therefore be unique within its module.
    if(IFL_UNITY)
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON
                                                 UNITY_BUILD_BATCH_SIZE ${IFL_UNITY_BATCH})
    endif()
  endif()
  foreach(dep IN LISTS ARG_MODULES)
    target_link_libraries(${target} ${scope} ifl::${dep})
  endforeach()
  if(ARG_LIBS)
    target_link_libraries(${target} ${scope} ${ARG_LIBS})
  endif()
  set_property(GLOBAL APPEND PROPERTY IFL_MODULES ${ARG_NAME})
  set_property(GLOBAL PROPERTY IFL_MODULE_DEPS_${ARG_NAME} "${ARG_MODULES}")
endfunction()

# ifl_add_test(NAME <name> SRCS ... DEPS ... [LABELS ...] [INCLUDES dirs] [DEFINES defs]
#              [NEEDS targets] [PROPERTIES ...])
# One GoogleTest executable per module (tests/<module>/); every TEST becomes one CTest test,
# run from the source tree root so that tests can read tests/data and data/ by relative path.
# NEEDS: targets the tests run (instructflow, instructflow-worker), built first. The test list
# is read when ctest runs (PRE_TEST), so linking a test binary does not also run it.
function(ifl_add_test)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;DEPS;LABELS;INCLUDES;DEFINES;NEEDS;PROPERTIES"
                        ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SRCS})
  target_link_libraries(${ARG_NAME} PRIVATE ifl_build_flags ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${ARG_INCLUDES})
  if(ARG_DEFINES)
    target_compile_definitions(${ARG_NAME} PRIVATE ${ARG_DEFINES})
  endif()
  foreach(needed IN LISTS ARG_NEEDS)
    add_dependencies(${ARG_NAME} ${needed})
  endforeach()
  ifl_use_pch(${ARG_NAME} test)
  # Unity batches, as for the module libraries: names in a test file's anonymous namespace must
  # be unique within its test binary (prefix a helper with the file's name when they are not).
  if(IFL_UNITY)
    set_target_properties(${ARG_NAME} PROPERTIES UNITY_BUILD ON
                                                 UNITY_BUILD_BATCH_SIZE ${IFL_UNITY_BATCH})
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${ARG_NAME}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "IFL_BUILD_DIR=${PROJECT_BINARY_DIR}"
               ${ARG_PROPERTIES}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 60)
endfunction()

# ifl_add_bench(NAME <name> SRCS ... DEPS ...): a Google Benchmark program under bench/.
function(ifl_add_bench)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;DEPS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SRCS})
  target_link_libraries(${ARG_NAME} PRIVATE ifl_build_flags ${ARG_DEPS} benchmark::benchmark)
  ifl_use_pch(${ARG_NAME} lib)
endfunction()

# Writes the module dependency table and registers the test that checks every #include.
function(ifl_add_layering_test)
  get_property(modules GLOBAL PROPERTY IFL_MODULES)
  set(table "")
  foreach(m IN LISTS modules)
    get_property(deps GLOBAL PROPERTY IFL_MODULE_DEPS_${m})
    string(REPLACE ";" "," deps "${deps}")
    string(APPEND table "${m}:${deps}\n")
  endforeach()
  file(WRITE ${PROJECT_BINARY_DIR}/module_deps.txt "${table}")
  add_test(NAME architecture.layering
    COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/src -DDEPS=${PROJECT_BINARY_DIR}/module_deps.txt
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake)
  set_tests_properties(architecture.layering PROPERTIES LABELS unit)
endfunction()
