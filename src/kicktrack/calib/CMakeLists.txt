# Module calib: still-pose detection, accelerometer/gyroscope calibration.
kicktrack_module(calib
  SOURCES
    still_poses.cpp
    apply_calibration.cpp
    accel_fit.cpp
    gyro_fit.cpp
    coverage.cpp
    calibration.cpp
    calibration_json.cpp
    simulate_calibration.cpp
  DEPS kicktrack_core kicktrack_io kicktrack_sim kicktrack_sensor nlohmann_json::nlohmann_json fmt::fmt)
