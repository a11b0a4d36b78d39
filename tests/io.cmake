# Tests of the io module's recording readers and writers (docs/input-formats.md),
# and the fuzzers' findings (fuzz/regressions/) replayed through every reader.
kicktrack_test(io_tests
  SOURCES
    unit/io/test_hex_codec.cpp
    unit/io/test_rest_gravity.cpp
    unit/io/test_read_real_files.cpp
    unit/io/test_bad_input.cpp
    unit/io/test_detect_and_settings.cpp
    unit/io/test_csv_dialects.cpp
    unit/io/test_round_trip.cpp
    unit/io/test_format_fixed.cpp
    unit/io/test_parse_number.cpp
    unit/io/test_estimate_rows.cpp
    unit/io/test_median_step.cpp
    unit/io/test_atomic_dir.cpp
    unit/io/test_fuzz_regressions.cpp
  DEPS nlohmann_json::nlohmann_json)
