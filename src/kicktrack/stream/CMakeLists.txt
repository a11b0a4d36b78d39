kicktrack_module(stream
  SOURCES
    live_analyzer.cpp
    byte_source.cpp
    session_file.cpp
  DEPS kicktrack_pipeline kicktrack_io kicktrack_kick kicktrack_core nlohmann_json::nlohmann_json fmt::fmt)
