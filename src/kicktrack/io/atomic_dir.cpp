#include "kicktrack/io/atomic_dir.hpp"

#include <random>
#include <system_error>

#include "kicktrack/core/error.hpp"

namespace kt::io {

namespace fs = std::filesystem;

AtomicOutputDir::AtomicOutputDir(fs::path target) : target_(std::move(target)) {
  if (target_.empty()) throw InputError({}, "no output folder given");
  const fs::path abs = fs::absolute(target_).lexically_normal();
  const fs::path parent = abs.has_filename() ? abs.parent_path() : abs.parent_path().parent_path();
  std::error_code ec;
  if (fs::exists(abs, ec) && !fs::is_directory(abs, ec))
    throw InputError({abs.string(), {}, {}}, "the output path exists and is not a folder");
  fs::create_directories(parent, ec);
  if (ec) throw InputError({parent.string(), {}, {}}, "cannot create the output's parent folder: " + ec.message());
  std::random_device rd;
  const std::string name = "." + abs.filename().string() + ".partial-" + std::to_string(rd());
  staging_ = parent / name;
  fs::create_directory(staging_, ec);
  if (ec) throw InputError({staging_.string(), {}, {}}, "cannot create a staging folder: " + ec.message());
  target_ = abs;
}

AtomicOutputDir::~AtomicOutputDir() {
  std::error_code ec;
  fs::remove_all(staging_, ec);  // after commit() it is empty; after a failure it holds the partial files
}

fs::path AtomicOutputDir::file(const std::string& name) const { return staging_ / name; }

void AtomicOutputDir::commit() {
  std::error_code ec;
  fs::create_directories(target_, ec);
  if (ec) throw InputError({target_.string(), {}, {}}, "cannot create the output folder: " + ec.message());
  for (const auto& entry : fs::directory_iterator(staging_)) {
    const fs::path to = target_ / entry.path().filename();
    if (entry.is_directory(ec) && fs::is_directory(to, ec)) fs::remove_all(to, ec);  // rename() does not replace a full folder
    fs::rename(entry.path(), to, ec);  // atomic per file, same filesystem
    if (ec) throw InputError({target_.string(), {}, {}}, "cannot move results into place: " + ec.message());
  }
  committed_ = true;
}

}  // namespace kt::io
