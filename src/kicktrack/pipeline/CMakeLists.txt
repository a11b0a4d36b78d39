kicktrack_module(pipeline
  SOURCES
    analyze.cpp
    segments.cpp
  DEPS kicktrack_io kicktrack_calib kicktrack_motion kicktrack_kick kicktrack_core fmt::fmt)
