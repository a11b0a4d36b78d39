#pragma once
// Strict JSON parsing for the files kicktrack reads back (kicks.json,
// validation.json, calibration files): the whole text must be one JSON value
// (trailing text is an error), and every parser failure, including a number
// out of range such as 1e400, is a kt::InputError naming the file.
#include <nlohmann/json.hpp>
#include <string>

namespace kt::io {

/// Parses `text` (read from `source`, named in the error) as one JSON value.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

/// The message of a nlohmann::json exception without its "[json.exception.x.N] " tag.
std::string json_error_text(const std::exception& e);

}  // namespace kt::io
