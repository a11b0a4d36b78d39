#include "analyze_inputs.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/input_file.hpp"

namespace kt::app {

namespace fs = std::filesystem;

namespace {

bool looks_like_recording(const fs::directory_entry& e) {
  std::error_code ec;  // a dangling link or a link loop is not a recording
  if (!e.is_regular_file(ec)) return false;
  const std::string name = e.path().filename().string();
  if (name.empty() || name[0] == '.') return false;
  std::string ext = e.path().extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".csv" || ext == ".txt" || ext == ".tsv" || ext == ".dat" || ext == ".hex" || ext == ".log";
}

}  // namespace

bool expand_folders(std::vector<std::string>& inputs) {
  std::vector<std::string> out;
  bool any_folder = false;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (in == io::kStdinName || !fs::is_directory(in, ec)) {
      out.push_back(in);
      continue;
    }
    any_folder = true;
    std::vector<std::string> files;
    fs::directory_iterator it(in, ec);
    for (const fs::directory_iterator end; !ec && it != end; it.increment(ec))
      if (looks_like_recording(*it)) files.push_back(it->path().string());
    if (ec) throw InputError({in, {}, {}}, "cannot list the folder (" + ec.message() + ")");
    if (files.empty())
      throw InputError({in, {}, {}},
                       "is a folder without recordings; *.csv, *.txt, *.tsv, *.dat, *.hex or *.log "
                       "files expected in it");
    std::sort(files.begin(), files.end());
    out.insert(out.end(), files.begin(), files.end());
  }
  inputs = std::move(out);
  return any_folder;
}

}  // namespace kt::app
