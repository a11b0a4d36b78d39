# Tests of the motion module: attitude, stationary detector, the paper method's
# stages, the saturation bridge, the ESKF + RTS smoother against analytic truth,
# and the smoothed method on the real recordings (data/real).
kicktrack_test(motion_tests
  SOURCES
    unit/motion/test_saturation_bridge.cpp
    unit/motion/test_constrained_lsq.cpp
    unit/motion/attitude/test_rotation_vector.cpp
    unit/motion/stationary/test_shoe_detector.cpp
    unit/motion/stationary/test_gravity_check.cpp
    unit/motion/smoothed/test_joined_sessions.cpp
    unit/motion/paper/test_paper_stages.cpp
    unit/motion/smoothed/test_smoothed_method.cpp
    unit/motion/smoothed/test_smoothed_kinematics.cpp
    unit/motion/smoothed/test_error_state.cpp
    unit/motion/smoothed/test_uncalibrated.cpp
    unit/motion/smoothed/test_real_recordings.cpp)
