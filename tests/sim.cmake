# Simulator tests: building blocks against analytic truth, the
# sensor model's statistics, physical ranges, and the ideal-IMU round trip.
kicktrack_test(sim_tests
  SOURCES
    unit/sim/test_spline_warp.cpp
    unit/sim/test_sensor_model.cpp
    scenario/sim/test_ideal_integration.cpp
    scenario/sim/test_kick_ranges.cpp
    scenario/sim/test_sim_files.cpp
    scenario/sim/test_run_scenarios.cpp
    scenario/sim/test_sample_timing.cpp
    scenario/sim/test_whip_kicks.cpp
    scenario/sim/test_high_g.cpp
    unit/sim/test_causal_sampling.cpp)

# The accuracy benchmark's scoring against known answers (the benchmark itself
# is a program under bench/accuracy, never a test).
kicktrack_test(bench_scoring_tests
  SOURCES
    unit/sim/test_bench_scoring.cpp
    unit/sim/test_bench_through_files.cpp
    unit/sim/test_bench_kick_numbers.cpp
    ${PROJECT_SOURCE_DIR}/bench/accuracy/scoring.cpp
    ${PROJECT_SOURCE_DIR}/bench/accuracy/summary.cpp
    ${PROJECT_SOURCE_DIR}/bench/accuracy/through_files.cpp
  DEPS nlohmann_json::nlohmann_json fmt::fmt)
target_include_directories(bench_scoring_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench/accuracy)
