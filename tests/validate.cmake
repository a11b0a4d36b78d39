# Tests of the validate module: Tracker import, two views, alignment, agreement, CLI.
kicktrack_test(validate_tests
  SOURCES
    unit/validate/test_tracker_reader.cpp
    unit/validate/test_two_views.cpp
    unit/validate/test_agreement.cpp
    unit/validate/test_validate_kick.cpp)
# End to end through the CLI: simulate --video, analyze, validate (single and batch), bad input.
kicktrack_test(validate_cli_tests
  SOURCES unit/validate/test_validate_cli.cpp unit/validate/test_validate_views.cpp
  DEPS nlohmann_json::nlohmann_json)
