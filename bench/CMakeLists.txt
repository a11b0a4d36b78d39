# Benchmarks are programs that print tables and write JSON, never tests.
# The accuracy benchmark's scoring and file round trip, compiled once for the
# benchmarks that score kicks (accuracy, saturation) and for their tests (tests/bench.cmake).
add_library(kicktrack_bench_scoring STATIC
  accuracy/scoring.cpp accuracy/summary.cpp accuracy/shared_calibration.cpp accuracy/through_files.cpp)
target_include_directories(kicktrack_bench_scoring PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/accuracy)
target_link_libraries(kicktrack_bench_scoring PUBLIC kicktrack::kicktrack nlohmann_json::nlohmann_json fmt::fmt
                                              PRIVATE kicktrack_options)
# Settings overrides of the smoothed method from the command line (accuracy and real benchmarks).
add_library(kicktrack_bench_common STATIC common/smoothed_overrides.cpp)
target_link_libraries(kicktrack_bench_common PUBLIC kicktrack::kicktrack PRIVATE kicktrack_options)

if(KICKTRACK_BUILD_BENCH)
  foreach(part accuracy speed real calibration saturation stream)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
      add_subdirectory(${part})
    endif()
  endforeach()
endif()
