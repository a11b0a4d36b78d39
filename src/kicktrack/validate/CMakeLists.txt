kicktrack_module(validate
  SOURCES
    tracker_reader.cpp
    tracker_export.cpp
    signal.cpp
    time_align.cpp
    two_views.cpp
    spatial_align.cpp
    agreement.cpp
    pairing.cpp
    validate_kick.cpp
    validation_output.cpp
  DEPS kicktrack_core kicktrack_io kicktrack_kick nlohmann_json::nlohmann_json fmt::fmt)
