# The live pipeline (docs/live.md): live-vs-batch agreement, CPU and peak memory
# of the live analyzer on a long stream, and the report latency of
# `kicktrack live` fed by `kicktrack replay` at real speed.
add_executable(bench_stream bench_stream.cpp)
target_link_libraries(bench_stream PRIVATE kicktrack::kicktrack nlohmann_json::nlohmann_json fmt::fmt kicktrack_options)
target_compile_definitions(bench_stream PRIVATE KICKTRACK_CLI="$<TARGET_FILE:kicktrack_cli>")
add_dependencies(bench_stream kicktrack_cli)
