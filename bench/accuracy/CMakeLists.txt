# The accuracy benchmark (docs/accuracy-metrics.md): a program that prints tables and writes
# JSON, never a test. Links only the modules it uses.
add_executable(bench_accuracy
  bench_accuracy.cpp
  scoring.cpp
  summary.cpp
  shared_calibration.cpp
  through_files.cpp
  ../common/smoothed_overrides.cpp)
target_link_libraries(bench_accuracy PRIVATE
  kicktrack_sim kicktrack_calib kicktrack_pipeline kicktrack_motion kicktrack_kick kicktrack_io kicktrack_core
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt Threads::Threads kicktrack_options)
