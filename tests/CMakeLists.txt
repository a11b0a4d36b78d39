# The tests mirror the sources: tests/unit/<module>/ tests src/kicktrack/<module>/
# (unit/app the command-line program end to end, unit/bench the benchmarks'
# scoring), one GoogleTest executable <module>_tests per module, declared in
# tests/<module>.cmake with kicktrack_test(). Helpers shared by the tests
# (temporary folders, running the CLI, analytic motions, the real recordings)
# live in tests/support/ and are included as "support/NAME.hpp".
include(GoogleTest)
set(KICKTRACK_SHARED_DATA "${PROJECT_SOURCE_DIR}/data/real" CACHE PATH "The real recordings (data/real)")

# What every test translation unit shares: the test flags and one precompiled header.
# The tests' own code is compiled at -O1 (the library keeps its flags: what the tests
# call is the code users run); GoogleTest, Eigen, nlohmann::json, fmt and the
# standard headers are parsed once into the precompiled header of kicktrack_test_support,
# which every test executable reuses.
add_library(kicktrack_test_options INTERFACE)
target_include_directories(kicktrack_test_options INTERFACE ${PROJECT_SOURCE_DIR}/tests)
# GCC 12 at -O1 reports false -Warray-bounds and -Wstringop-overflow on std::string and path
# copies (GCC bug 105651).
target_compile_options(kicktrack_test_options INTERFACE $<$<NOT:$<CONFIG:Debug>>:-O1>
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds -Wno-stringop-overflow>)
target_compile_definitions(kicktrack_test_options INTERFACE
  KICKTRACK_SHARED_DATA="${KICKTRACK_SHARED_DATA}"
  KICKTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KICKTRACK_CLI="$<TARGET_FILE:kicktrack_cli>")
target_link_libraries(kicktrack_test_options INTERFACE kicktrack::kicktrack GTest::gtest nlohmann_json::nlohmann_json
                                                       fmt::fmt kicktrack_options)

# The compiled helpers (tests/support/*.cpp), built once for every executable that needs them.
add_library(kicktrack_test_support STATIC support/analytic_kick.cpp support/xml_check.cpp)
target_link_libraries(kicktrack_test_support PUBLIC kicktrack_test_options)
target_precompile_headers(kicktrack_test_support PRIVATE
  <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp> <fmt/format.h>
  <algorithm> <array> <cmath> <cstdint> <cstdio> <filesystem> <fstream> <functional> <map> <memory>
  <numbers> <optional> <random> <set> <sstream> <stdexcept> <string> <vector>)

function(kicktrack_test name)
  cmake_parse_arguments(KT "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${KT_SOURCES})
  target_link_libraries(${name} PRIVATE kicktrack_test_support GTest::gtest_main ${KT_DEPS})
  target_precompile_headers(${name} REUSE_FROM kicktrack_test_support)
  add_dependencies(${name} kicktrack_cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(module core sensor io calib motion kick sim validate report pipeline stream app bench python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
  endif()
endforeach()
