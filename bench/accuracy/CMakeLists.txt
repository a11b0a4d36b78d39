# The accuracy benchmark (docs/accuracy-metrics.md): a program that prints tables and writes
# JSON, never a test.
add_executable(bench_accuracy bench_accuracy.cpp)
target_link_libraries(bench_accuracy PRIVATE kicktrack_bench_scoring kicktrack_bench_common
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt Threads::Threads kicktrack_options)
