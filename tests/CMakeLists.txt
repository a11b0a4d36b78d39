# One GoogleTest executable per module; each module's tests are declared in
# tests/<module>.cmake (owned by that module's work) with kicktrack_test().
include(GoogleTest)
set(KICKTRACK_SHARED_DATA "${PROJECT_SOURCE_DIR}/data/real" CACHE PATH "The real recordings (data/real)")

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

foreach(part core sensor io paper smoothed saturation kick sim calib validate report cli trust stream python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()
