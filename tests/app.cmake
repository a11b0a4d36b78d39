# Tests of the command-line program (app/) end to end: each command on the
# bundled example and simulated recordings, the output contract, the corpus of
# bad recordings (tests/data/bad/), all-or-nothing outputs, pipes, signals and
# exit codes.
kicktrack_test(app_tests
  SOURCES
    unit/app/test_analyze.cpp
    unit/app/test_analyze_folder.cpp
    unit/app/test_analyze_session.cpp
    unit/app/test_analyze_calibration.cpp
    unit/app/test_calibrate.cpp
    unit/app/test_validate.cpp
    unit/app/test_report.cpp
    unit/app/test_trust.cpp
    unit/app/test_bad_corpus.cpp
    unit/app/test_cli_limits.cpp
    unit/app/test_validate_views.cpp
  DEPS nlohmann_json::nlohmann_json)
