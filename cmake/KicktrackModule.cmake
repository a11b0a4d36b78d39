# kicktrack_module(NAME SOURCES... DEPS ...) declares one library module.
function(kicktrack_module name)
  cmake_parse_arguments(KM "" "" "SOURCES;DEPS" ${ARGN})
  add_library(kicktrack_${name} STATIC ${KM_SOURCES})
  target_include_directories(kicktrack_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(kicktrack_${name} PUBLIC Eigen3::Eigen ${KM_DEPS} PRIVATE kicktrack_options)
  if(KICKTRACK_PYTHON)  # linked into the Python module, a shared object
    set_target_properties(kicktrack_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    # no symbol of the library is ever interposed: keep GCC's inlining of -fPIE code
    target_compile_options(kicktrack_${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
  endif()
endfunction()
