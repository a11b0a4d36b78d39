# Robustness of the CLI: the corpus of bad recordings (tests/data/bad/), atomic
# outputs, pipes, signals and exit codes.
kicktrack_test(test_bad_corpus SOURCES cli/test_bad_corpus.cpp)
kicktrack_test(test_cli_trust SOURCES cli/test_cli_trust.cpp cli/test_cli_limits.cpp DEPS nlohmann_json::nlohmann_json)
kicktrack_test(test_fuzz_regressions SOURCES unit/io/test_fuzz_regressions.cpp DEPS nlohmann_json::nlohmann_json)
