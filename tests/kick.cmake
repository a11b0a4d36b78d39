kicktrack_test(test_kick SOURCES unit/kick/test_kick_metrics.cpp unit/kick/test_next_motion_rule.cpp)
kicktrack_test(test_plausibility SOURCES unit/kick/test_plausibility.cpp)
