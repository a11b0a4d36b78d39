# Simulator tests: building blocks against analytic truth, the
# sensor model's statistics, physical ranges, and the ideal-IMU round trip.
kicktrack_test(sim_tests
  SOURCES
    unit/sim/test_spline_warp.cpp
    unit/sim/test_sensor_model.cpp
    unit/sim/test_ideal_integration.cpp
    unit/sim/test_kick_ranges.cpp
    unit/sim/test_sim_files.cpp
    unit/sim/test_run_scenarios.cpp
    unit/sim/test_sample_timing.cpp
    unit/sim/test_whip_kicks.cpp
    unit/sim/test_high_g.cpp
    unit/sim/test_causal_sampling.cpp)
