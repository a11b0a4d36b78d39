kicktrack_module(pipeline
  SOURCES
    analyze.cpp
  DEPS kicktrack_calib kicktrack_motion kicktrack_kick kicktrack_core)
