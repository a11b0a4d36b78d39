# The saturation bridge against the unclipped truth on the hard scenario: a
# program that prints tables and writes JSON, never a test. Scores kicks with
# the accuracy benchmark's scorer.
add_executable(bench_saturation bench_saturation.cpp)
target_link_libraries(bench_saturation PRIVATE kicktrack_bench_scoring
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt Threads::Threads kicktrack_options)
