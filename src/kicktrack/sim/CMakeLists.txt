kicktrack_module(sim
  SOURCES
    spline.cpp
    time_warp.cpp
    leg_model.cpp
    kick_motion.cpp
    motion_plan.cpp
    run_motion.cpp
    run_plan.cpp
    sensor_model.cpp
    high_g_sensor.cpp
    simulate.cpp
    scenarios.cpp
    write_simulation.cpp
  DEPS kicktrack_core kicktrack_kick kicktrack_io nlohmann_json::nlohmann_json fmt::fmt)
