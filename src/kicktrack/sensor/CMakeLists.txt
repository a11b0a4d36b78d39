# Module sensor: facts of the sensor itself that every method and the calibration
# share (saturation of the raw axes).
kicktrack_module(sensor
  SOURCES
    saturation.cpp
  DEPS kicktrack_core)
