# The saturation bridge against the unclipped truth on the hard scenario: a
# program that prints tables and writes JSON, never a test. Scores kicks with
# the accuracy benchmark's scorer.
add_executable(bench_saturation
  bench_saturation.cpp
  ${PROJECT_SOURCE_DIR}/bench/accuracy/scoring.cpp
  ${PROJECT_SOURCE_DIR}/bench/accuracy/summary.cpp
  ${PROJECT_SOURCE_DIR}/bench/accuracy/shared_calibration.cpp)
target_include_directories(bench_saturation PRIVATE ${PROJECT_SOURCE_DIR}/bench/accuracy)
target_link_libraries(bench_saturation PRIVATE
  kicktrack_sim kicktrack_calib kicktrack_pipeline kicktrack_motion kicktrack_kick kicktrack_io kicktrack_core
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt Threads::Threads kicktrack_options)
