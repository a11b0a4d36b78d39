# Tests of the calib module.
kicktrack_test(calib_tests
  SOURCES
    unit/calib/test_accel_fit.cpp
    unit/calib/test_calibrate.cpp
    unit/calib/test_bad_input.cpp
    unit/calib/test_kick_sensor.cpp
  DEPS nlohmann_json::nlohmann_json)
