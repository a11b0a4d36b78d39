add_executable(kicktrack_cli
  main.cpp
  cmd_analyze.cpp
  analyze_inputs.cpp
  reader_options.cpp
  cmd_simulate.cpp
  cmd_calibrate.cpp
  simulate_calibration_scenario.cpp
  cmd_validate.cpp
  cmd_report.cpp
  cmd_live.cpp
  cmd_replay.cpp
  cli_errors.cpp
  signals.cpp
  terminal.cpp
  huge_pages.cpp)
set_target_properties(kicktrack_cli PROPERTIES OUTPUT_NAME kicktrack)
target_link_libraries(kicktrack_cli PRIVATE kicktrack::kicktrack CLI11::CLI11 fmt::fmt Threads::Threads kicktrack_options)
