kicktrack_test(test_cli SOURCES cli/test_cli_analyze.cpp DEPS nlohmann_json::nlohmann_json)
kicktrack_test(test_cli_folder SOURCES cli/test_cli_folder.cpp DEPS nlohmann_json::nlohmann_json)
kicktrack_test(test_cli_session SOURCES cli/test_cli_session.cpp DEPS nlohmann_json::nlohmann_json)
