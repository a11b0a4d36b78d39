// kicktrack.validate(): `kicktrack validate --imu DIR --side SIDE --front FRONT`
// (validate/validate_kick.hpp) on an analysis folder or a kicktrack.Result.
// A Result is written to a temporary folder and read back, so the IMU side is
// exactly what the command line reads.
#include <fmt/format.h>
#include <stdlib.h>

#include <array>
#include <filesystem>

#include "convert.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/io/read_results.hpp"
#include "kicktrack/validate/validate_kick.hpp"
#include "kicktrack/validate/validation_output.hpp"
#include "objects.hpp"
#include "options.hpp"

namespace kt::python {

namespace {

namespace fs = std::filesystem;
using namespace kt::validate;

template <typename E, std::size_t N>
E choice(const char* name, const std::optional<std::string>& value, E fallback,
         const std::array<std::pair<const char*, E>, N>& table) {
  if (!value) return fallback;
  std::string accepted;
  for (const auto& [text, e] : table) {
    if (*value == text) return e;
    accepted += fmt::format("{}{}", accepted.empty() ? "" : ", ", text);
  }
  throw InputError({}, fmt::format("unknown {} '{}'; expected one of {}", name, *value, accepted));
}

/// The settings of app/cmd_validate.cpp from the keywords.
struct ValidateCall {
  ValidationSettings settings;
  TwoViewSettings views;
  TrackerReadSettings side_read, front_read;

  explicit ValidateCall(Keywords& kw) {
    ValidationSettings& s = settings;
    s.time_alignment = choice(
        "time_align", kw.text("time_align"), s.time_alignment,
        std::array{std::pair{"speed-correlation", TimeAlignment::speed_correlation},
                   std::pair{"motion-start", TimeAlignment::motion_start}, std::pair{"fixed", TimeAlignment::fixed}});
    s.fixed_offset_s = kw.number("time_offset_s").value_or(s.fixed_offset_s);
    s.motion_threshold_mps = kw.number("motion_threshold_mps").value_or(s.motion_threshold_mps);
    s.min_correlation = kw.number("min_correlation").value_or(s.min_correlation);
    s.origin = choice("origin", kw.text("origin"), s.origin,
                      std::array{std::pair{"rest", OriginAlignment::rest_before_kick},
                                 std::pair{"least-squares", OriginAlignment::least_squares}});
    s.fit_window = choice("fit_window", kw.text("fit_window"), s.fit_window,
                          std::array{std::pair{"start-to-peak", FitWindow::start_to_peak},
                                     std::pair{"whole-kick", FitWindow::whole_kick}});
    s.fit_after_peak_s = kw.number("fit_after_peak_s").value_or(s.fit_after_peak_s);
    s.rest_window_s = kw.number("rest_window_s").value_or(s.rest_window_s);
    s.video_cutoff_hz = kw.number("cutoff_hz").value_or(s.video_cutoff_hz);
    if (auto k = kw.integer("kick")) {
      if (*k < 0) throw InputError({}, fmt::format("kick = {}: a kick index (0, 1, ...) expected", *k));
      s.kick_index = static_cast<std::size_t>(*k);
    }
    s.validate();

    views.side = parse_view_mapping(kw.text("side_axes").value_or("+x,+z"));
    views.front = parse_view_mapping(kw.text("front_axes").value_or("+y,+z"));
    views.sync =
        choice("view_sync", kw.text("view_sync"), views.sync,
               std::array{std::pair{"common-axis", ViewSync::common_axis}, std::pair{"fixed", ViewSync::fixed}});
    views.front_minus_side_s = kw.number("front_minus_side_s").value_or(views.front_minus_side_s);
    views.max_common_axis_rms_m = kw.number("max_height_rms_m").value_or(views.max_common_axis_rms_m);
    views.max_gap_s = kw.number("max_gap_s").value_or(views.max_gap_s);
    views.validate();

    side_read.delimiter = front_read.delimiter = parse_delimiter(kw.text("delimiter").value_or("auto"));
    side_read.decimal = front_read.decimal =
        choice("decimal", kw.text("decimal"), DecimalSeparator::automatic,
               std::array{std::pair{"auto", DecimalSeparator::automatic}, std::pair{"point", DecimalSeparator::point},
                          std::pair{"comma", DecimalSeparator::comma}});
    side_read.track = kw.text("side_track").value_or("");
    front_read.track = kw.text("front_track").value_or("");
    side_read.scale_to_m = kw.number("side_scale").value_or(1.0);
    front_read.scale_to_m = kw.number("front_scale").value_or(1.0);
  }
};

const std::vector<std::string> kValidateOptions{
    "kick",      "time_align", "time_offset_s",    "motion_threshold_mps", "min_correlation",
    "origin",    "fit_window", "fit_after_peak_s", "rest_window_s",        "cutoff_hz",
    "side_axes", "front_axes", "view_sync",        "front_minus_side_s",   "max_height_rms_m",
    "max_gap_s", "side_track", "front_track",      "side_scale",           "front_scale",
    "delimiter", "decimal"};

/// A temporary folder, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "kicktrack-validate-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary folder in " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string fspath(const py::object& p) { return py::module_::import("os").attr("fspath")(p).cast<std::string>(); }

py::dict validate_call(const py::object& imu, const py::object& side, const py::object& front, py::kwargs kwargs) {
  Keywords kw(kwargs);
  const ValidateCall call(kw);
  kw.finish("validate", kValidateOptions);
  const std::string side_file = fspath(side), front_file = fspath(front);
  std::string text, aligned;
  {
    std::optional<TempDir> tmp;
    std::string imu_dir;
    io::AnalysisResult written;
    if (py::isinstance<PyResult>(imu)) {
      tmp.emplace();
      imu_dir = (tmp->path() / "analysis").string();
      written = analysis_result(imu.cast<const PyResult&>());  // the files of `kicktrack analyze`
    } else {
      imu_dir = fspath(imu);
    }
    py::gil_scoped_release unlocked;
    if (tmp) io::write_analysis(written, imu_dir);
    const TrackerTrack side_track = read_tracker_export(side_file, call.side_read);
    const TrackerTrack front_track = read_tracker_export(front_file, call.front_read);
    io::AnalysisDir dir = io::read_analysis_dir(imu_dir);
    const VideoTrajectory video = merge_views(side_track, front_track, call.views);
    const KickValidation k = validate_kick(dir, video, call.settings);
    text = validation_json(k, {tmp ? std::string("(in memory)") : imu_dir, side_file, front_file, ""});
    aligned = aligned_csv(k);
  }
  py::dict out = from_json(text);
  out["aligned"] = py::module_::import("pandas").attr("read_csv")(py::module_::import("io").attr("StringIO")(aligned));
  return out;
}

}  // namespace

void bind_validate(py::module_& m) {
  m.def("validate", &validate_call, py::arg("imu"), py::arg("side"), py::arg("front"),
        R"(Compares an IMU analysis with two Tracker video views, as `kicktrack validate` (docs/validation.md).

imu: a kicktrack.Result or the folder `kicktrack analyze` wrote; side, front:
the Tracker exports of the side and front views. Keywords are the command
line's options without the dashes: kick, time_align ('speed-correlation',
'motion-start', 'fixed'), time_offset_s, motion_threshold_mps, min_correlation,
origin ('rest', 'least-squares'), fit_window ('start-to-peak', 'whole-kick'),
fit_after_peak_s, rest_window_s, cutoff_hz, side_axes, front_axes, view_sync
('common-axis', 'fixed'), front_minus_side_s, max_height_rms_m, max_gap_s,
side_track, front_track, side_scale, front_scale, delimiter, decimal.

Returns validation.json as a dict, with its aligned.csv as a DataFrame under 'aligned'.)");
}

}  // namespace kt::python
