kicktrack_module(motion
  SOURCES
    method.cpp
    sample_timing.cpp
    saturation_bridge.cpp
    constrained_lsq.cpp
    high_g_fill.cpp
    paper/paper_stages.cpp
    paper/reconstruct_paper.cpp
    smoothed/reconstruct_smoothed.cpp
    smoothed/eskf_smoother.cpp
    smoothed/error_state.cpp
    smoothed/initial_alignment.cpp
    smoothed/output_frame.cpp
    stationary/shoe_detector.cpp
    stationary/gravity_check.cpp
    attitude/rotation_vector.cpp
  DEPS kicktrack_sensor kicktrack_core)
