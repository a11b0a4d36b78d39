#include "kicktrack/io/json_text.hpp"

#include "kicktrack/core/error.hpp"

namespace kt::io {

std::string json_error_text(const std::exception& e) {
  std::string s = e.what();
  if (s.rfind("[json.exception.", 0) == 0)
    if (const std::size_t close = s.find("] "); close != std::string::npos) s.erase(0, close + 2);
  return s;
}

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError({source, {}, {}}, "not valid JSON: " + json_error_text(e));
  }
}

}  // namespace kt::io
