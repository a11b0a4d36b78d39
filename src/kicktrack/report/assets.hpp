#pragma once
// The report page's script and style sheet, embedded into the library at build
// time from src/kicktrack/report/web/ (CMake generates the defining source with
// embed_asset.cmake), so `kicktrack report` needs no files, node or network.
#include <string_view>

namespace kt::report::assets {

std::string_view viewer_js();   ///< web/viewer.js
std::string_view report_css();  ///< web/report.css
std::string_view session_js();  ///< web/session.js

}  // namespace kt::report::assets
