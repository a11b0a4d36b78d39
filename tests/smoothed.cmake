# Tests of the default method: attitude, stationary detector,
# ESKF + RTS smoother against analytic truth, kick frame; regression on the
# shared real recordings.
kicktrack_test(smoothed_tests SOURCES
  unit/smoothed/test_attitude.cpp
  unit/smoothed/test_shoe_detector.cpp
  unit/smoothed/test_gravity_check.cpp
  unit/smoothed/test_joined_sessions.cpp
  unit/smoothed/test_smoothed_method.cpp
  unit/smoothed/test_error_state.cpp
  unit/smoothed/test_kick_frame.cpp
  unit/smoothed/test_uncalibrated.cpp)
kicktrack_test(smoothed_regression_tests SOURCES
  regression/smoothed/test_real_recordings.cpp)
target_include_directories(smoothed_regression_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench/real)
