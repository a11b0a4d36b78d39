add_executable(bench_real bench_real.cpp ../common/smoothed_overrides.cpp)
target_link_libraries(bench_real PRIVATE kicktrack::kicktrack nlohmann_json::nlohmann_json kicktrack_options)
target_compile_definitions(bench_real PRIVATE KICKTRACK_SHARED_DATA="${PROJECT_SOURCE_DIR}/data/real")
