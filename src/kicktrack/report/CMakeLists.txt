# Module report: SVG figures and the self-contained HTML report (docs/report.md).
# The page's script and style sheet (web/) are embedded into the library as
# generated sources, so the report needs nothing at run time.
set(KT_REPORT_WEB ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(KT_REPORT_GEN ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(kt_report_assets viewer_js:viewer.js report_css:report.css session_js:session.js)
set(kt_report_generated)
foreach(asset ${kt_report_assets})
  string(REPLACE ":" ";" parts ${asset})
  list(GET parts 0 fn)
  list(GET parts 1 file)
  if(NOT EXISTS ${KT_REPORT_WEB}/${file})
    message(FATAL_ERROR "report: the page asset ${KT_REPORT_WEB}/${file} is missing")
  endif()
  add_custom_command(
    OUTPUT ${KT_REPORT_GEN}/asset_${fn}.cpp
    COMMAND ${CMAKE_COMMAND} -DINPUT=${KT_REPORT_WEB}/${file} -DOUTPUT=${KT_REPORT_GEN}/asset_${fn}.cpp
            -DNAME=${fn} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_asset.cmake
    DEPENDS ${KT_REPORT_WEB}/${file} ${CMAKE_CURRENT_SOURCE_DIR}/embed_asset.cmake
    COMMENT "Embedding report asset ${file}"
    VERBATIM)
  list(APPEND kt_report_generated ${KT_REPORT_GEN}/asset_${fn}.cpp)
endforeach()

kicktrack_module(report
  SOURCES
    svg_document.cpp
    ticks.cpp
    plot2d.cpp
    plot3d.cpp
    validation_data.cpp
    kick_figures.cpp
    kick_signal_figures.cpp
    kick_trajectory_figures.cpp
    validation_figures.cpp
    comparison_figures.cpp
    overlay_frame.cpp
    view_data.cpp
    html_page.cpp
    session_page.cpp
    plain_words.cpp
    sessions_page.cpp
    report.cpp
    ${kt_report_generated}
  DEPS kicktrack_core kicktrack_io nlohmann_json::nlohmann_json fmt::fmt)
