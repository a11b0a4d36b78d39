# The accuracy benchmark's scoring against known answers (the benchmark itself
# is a program under bench/accuracy, never a test).
kicktrack_test(bench_tests
  SOURCES
    unit/bench/accuracy/test_scoring.cpp
    unit/bench/accuracy/test_through_files.cpp
    unit/bench/accuracy/test_kick_numbers.cpp
  DEPS kicktrack_bench_scoring)
