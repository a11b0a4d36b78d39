# The `kicktrack` Python extension module (pybind11) over the static library,
# built into build/python/ next to its type stub kicktrack.pyi (docs/python.md).
# NO_EXTRAS: no link-time optimisation of the module (its code is argument
# conversion; the library is not LTO-built), which would only lengthen the build.
pybind11_add_module(kicktrack_python MODULE NO_EXTRAS
  module.cpp
  convert.cpp
  options.cpp
  recording.cpp
  result.cpp
  analyze.cpp
  simulate.cpp
  calibrate.cpp
  validate.cpp)
set_target_properties(kicktrack_python PROPERTIES
  OUTPUT_NAME kicktrack
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(kicktrack_python PRIVATE KICKTRACK_VERSION="${PROJECT_VERSION}")
target_link_libraries(kicktrack_python PRIVATE kicktrack::kicktrack fmt::fmt nlohmann_json::nlohmann_json kicktrack_options)
# pybind11, Eigen and fmt parsed once for the module's files (not pybind11/stl.h: its casters only where included).
target_precompile_headers(kicktrack_python PRIVATE
  <pybind11/pybind11.h> <pybind11/numpy.h> <fmt/format.h> <Eigen/Core> <Eigen/Geometry>
  <filesystem> <memory> <string> <vector>)
# the stub goes next to the module, where type checkers and IDEs look for it
add_custom_command(TARGET kicktrack_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/kicktrack.pyi ${CMAKE_CURRENT_BINARY_DIR}/kicktrack.pyi
  VERBATIM)
