# Tests of the kick module: kick metrics, the kick frame, plausibility flags.
kicktrack_test(kick_tests
  SOURCES
    unit/kick/test_kick_metrics.cpp
    unit/kick/test_next_motion_rule.cpp
    unit/kick/test_kick_frame.cpp
    unit/kick/test_plausibility.cpp
    unit/kick/test_rate_check.cpp)
