# The accuracy benchmark's scoring against known answers (the benchmark itself
# is a program under bench/accuracy, never a test).
kicktrack_test(bench_tests
  SOURCES
    unit/bench/accuracy/test_scoring.cpp
    unit/bench/accuracy/test_through_files.cpp
    ${PROJECT_SOURCE_DIR}/bench/accuracy/scoring.cpp
    ${PROJECT_SOURCE_DIR}/bench/accuracy/summary.cpp
    ${PROJECT_SOURCE_DIR}/bench/accuracy/through_files.cpp
  DEPS nlohmann_json::nlohmann_json fmt::fmt)
target_include_directories(bench_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench/accuracy)
