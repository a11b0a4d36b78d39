# The tests mirror the sources: tests/unit/<module>/ tests src/kicktrack/<module>/
# (unit/app the command-line program end to end, unit/bench the benchmarks'
# scoring), one GoogleTest executable <module>_tests per module, declared in
# tests/<module>.cmake with kicktrack_test(). Helpers shared by the tests
# (temporary folders, running the CLI, analytic motions, the real recordings)
# live in tests/support/ and are included as "support/NAME.hpp".
include(GoogleTest)
set(KICKTRACK_SHARED_DATA "${PROJECT_SOURCE_DIR}/data/real" CACHE PATH "The real recordings (data/real)")

# The compiled helpers (tests/support/*.cpp), built once for every executable that needs them.
add_library(kicktrack_test_support STATIC support/analytic_kick.cpp support/xml_check.cpp)
target_link_libraries(kicktrack_test_support PUBLIC kicktrack::kicktrack nlohmann_json::nlohmann_json fmt::fmt
                                             PRIVATE kicktrack_options)
target_include_directories(kicktrack_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)

function(kicktrack_test name)
  cmake_parse_arguments(KT "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${KT_SOURCES})
  target_link_libraries(${name} PRIVATE kicktrack::kicktrack GTest::gtest GTest::gtest_main ${KT_DEPS} kicktrack_options)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    KICKTRACK_SHARED_DATA="${KICKTRACK_SHARED_DATA}"
    KICKTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KICKTRACK_CLI="$<TARGET_FILE:kicktrack_cli>")
  add_dependencies(${name} kicktrack_cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(module core sensor io calib motion kick sim validate report pipeline stream app bench python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
  endif()
endforeach()
