# Tests of the io module's recording readers and writers (docs/input-formats.md).
kicktrack_test(test_io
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
    unit/io/test_atomic_dir.cpp)
