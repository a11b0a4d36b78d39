kicktrack_test(stream_tests
  SOURCES
    unit/stream/test_byte_source.cpp
    unit/stream/test_line_parser.cpp
    unit/stream/test_live_analyzer.cpp
    unit/stream/test_live_cli.cpp
  DEPS nlohmann_json::nlohmann_json)
