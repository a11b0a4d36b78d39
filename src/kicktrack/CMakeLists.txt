# The kicktrack library: one static library per module (the folder tree is the
# architecture), gathered into the `kicktrack::kicktrack` interface target.
# Each module lists its own files in its own CMakeLists.txt (no globbing).
foreach(module core sensor io motion kick pipeline stream sim calib validate report)
  add_subdirectory(${module})
endforeach()

add_library(kicktrack INTERFACE)
add_library(kicktrack::kicktrack ALIAS kicktrack)
target_link_libraries(kicktrack INTERFACE
  kicktrack_report kicktrack_validate kicktrack_calib kicktrack_sim kicktrack_stream kicktrack_pipeline
  kicktrack_kick kicktrack_motion kicktrack_io kicktrack_sensor kicktrack_core)
