kicktrack_module(kick
  SOURCES
    metrics.cpp
    kick_frame.cpp
    plausibility.cpp
    rate_check.cpp
    session_info.cpp
  DEPS kicktrack_core fmt::fmt)
