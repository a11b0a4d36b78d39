#pragma once
// The one project exception for bad input, and the helpers that build it.
//
// Bad input (a malformed file, an option outside its range, a recording too
// short for the method) throws kt::InputError carrying *where* (file, line or
// sample index) and *what was expected*. Only the CLI's main() turns it into a
// message and an exit status. Broken internal invariants are asserts.
// An output that cannot be written throws kt::OutputError.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace kt {

class InputError : public std::runtime_error {
 public:
  struct Where {
    std::string file;                   ///< path as given by the user, may be empty
    std::optional<std::size_t> line;    ///< 1-based line number in the file
    std::optional<std::size_t> sample;  ///< 0-based sample index
  };

  InputError(Where where, const std::string& what_expected);

  const Where& where() const noexcept { return where_; }
  /// The bare explanation, without the location prefix.
  const std::string& detail() const noexcept { return detail_; }

 private:
  Where where_;
  std::string detail_;
};

/// An output that cannot be written: a folder that cannot be created or
/// replaced, a write, flush or close that fails (disk full, /dev/full, a closed
/// pipe). `path` names the file or folder.
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& path, const std::string& what_failed);
};

/// "file:line: detail" / "file: sample 12: detail" / "detail".
std::string format_location(const InputError::Where& where);

}  // namespace kt
