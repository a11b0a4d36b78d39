# Benchmarks are programs that print tables and write JSON, never tests.
foreach(part accuracy speed real calibration saturation stream)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
