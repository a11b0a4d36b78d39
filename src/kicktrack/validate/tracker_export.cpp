#include "kicktrack/validate/tracker_export.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <utility>
#include <vector>

#include "kicktrack/core/error.hpp"
#include "kicktrack/validate/signal.hpp"

namespace kt::validate {

namespace {

/// Cubic Hermite interpolation of position from positions and velocities.
Vec3 hermite(const Trajectory& tr, double t) {
  const std::size_t i = bracket(tr.t_s, t);
  const double h = tr.t_s[i + 1] - tr.t_s[i];
  const double u = (t - tr.t_s[i]) / h, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * tr.p_world_m[i] + (u3 - 2 * u2 + u) * h * tr.v_world_mps[i] +
         (-2 * u3 + 3 * u2) * tr.p_world_m[i + 1] + (u3 - u2) * h * tr.v_world_mps[i + 1];
}

char delim_char(Delimiter d) {
  switch (d) {
    case Delimiter::comma:
      return ',';
    case Delimiter::semicolon:
      return ';';
    case Delimiter::space:
      return ' ';
    default:
      return '\t';
  }
}

/// One view's export: frames k / fps on its clock, t_view = t_truth + offset.
std::string one_view(const Trajectory& truth, const Mat3& R, const ViewMapping& map, const Vec3& origin,
                     double offset_s, const VideoExportSettings& s, std::mt19937_64& rng, std::size_t* frames) {
  const std::string d(1, delim_char(s.delimiter));
  std::string out = d + s.track_name + d + d + "\n" + "t" + d + "x" + d + "y" + d + "\n";
  std::normal_distribution<double> noise(0.0, s.noise_m);
  const double from = s.filmed_truth_s ? std::max(truth.t_s.front(), s.filmed_truth_s->first) : truth.t_s.front();
  const double to = s.filmed_truth_s ? std::min(truth.t_s.back(), s.filmed_truth_s->second) : truth.t_s.back();
  const double t_first = from + offset_s, t_last = to + offset_s;
  const auto k0 = static_cast<long long>(std::ceil(t_first * s.fps - 1e-9));
  *frames = 0;
  for (long long k = k0;; ++k) {
    const double tv = static_cast<double>(k) / s.fps;
    if (tv > t_last) break;
    const Vec3 p = R * hermite(truth, std::max(tv - offset_s, truth.t_s.front())) - origin;
    const double ix = map.image_x.sign * p[map.image_x.axis] + noise(rng);
    const double iy = map.image_y.sign * p[map.image_y.axis] + noise(rng);
    out += java_scientific(tv, s.decimal_comma) + d + java_scientific(ix / s.scale_to_m, s.decimal_comma) + d +
           java_scientific(iy / s.scale_to_m, s.decimal_comma) + "\n";
    ++*frames;
  }
  return out;
}

}  // namespace

void VideoExportSettings::validate() const {
  // a camera films at most a few thousand frames per second; clocks are set to within an hour
  if (!(fps > 0.0 && fps <= kMaxVideoFps))
    throw InputError({}, fmt::format("the video frame rate must be in (0, {:g}] fps", kMaxVideoFps));
  if (!(noise_m >= 0.0 && noise_m <= 1.0)) throw InputError({}, "the tracking noise must be in [0, 1] m");
  if (!(std::abs(clock_offset_s) <= kMaxVideoClockOffset_s) ||
      !(std::abs(front_minus_side_s) <= kMaxVideoClockOffset_s))
    throw InputError({},
                     fmt::format("the video clock offsets must be finite and within ±{:g} s", kMaxVideoClockOffset_s));
  if (!std::isfinite(camera_yaw_error_rad)) throw InputError({}, "the camera yaw error must be finite");
  if (!(scale_to_m > 0.0)) throw InputError({}, "the video scale must be positive");
  if (delimiter == Delimiter::automatic) throw InputError({}, "choose a delimiter for the synthetic export");
  if (filmed_truth_s && !(filmed_truth_s->second > filmed_truth_s->first && std::isfinite(filmed_truth_s->first) &&
                          std::isfinite(filmed_truth_s->second)))
    throw InputError({}, "the filmed span must end after it starts");
  if (decimal_comma && delimiter == Delimiter::comma)
    throw InputError({}, "a decimal comma needs a delimiter other than a comma");
  TwoViewSettings views;
  views.side = side;
  views.front = front;
  views.validate();
}

std::string java_scientific(double v, bool decimal_comma) {
  char buf[64];
  if (v == 0.0 || !std::isfinite(v)) {
    std::snprintf(buf, sizeof buf, "0.000000E0");
  } else {
    int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
    double m = v / std::pow(10.0, e);
    if (std::abs(std::round(m * 1e6)) >= 1e7) {  // rounding carried into a new digit
      m /= 10.0;
      ++e;
    }
    std::snprintf(buf, sizeof buf, "%.6fE%d", m, e);
  }
  std::string s = buf;
  if (decimal_comma)
    for (char& c : s)
      if (c == '.') c = ',';
  return s;
}

VideoExport export_views(const Trajectory& truth, const VideoExportSettings& s) {
  s.validate();
  if (truth.size() < 2 || truth.v_world_mps.size() != truth.size())
    throw InputError({}, "the truth trajectory needs positions and velocities at two samples at least");
  std::size_t ipk = 0;
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (truth.v_world_mps[i].norm() > truth.v_world_mps[ipk].norm()) ipk = i;
  const Vec3 v = truth.v_world_mps[ipk];
  VideoExport e;
  e.heading_rad = -std::atan2(v.y(), v.x()) + s.camera_yaw_error_rad;
  e.time_offset_s = s.clock_offset_s;
  e.front_minus_side_s = s.front_minus_side_s;
  const Mat3 R = rot_z(e.heading_rad);
  std::mt19937_64 rng(s.seed);
  e.side_text = one_view(truth, R, s.side, s.side_origin_m, s.clock_offset_s, s, rng, &e.side_frames);
  e.front_text =
      one_view(truth, R, s.front, s.front_origin_m, s.clock_offset_s + s.front_minus_side_s, s, rng, &e.front_frames);
  return e;
}

void write_video_exports(const Trajectory& truth, const VideoExportSettings& s, const std::filesystem::path& dir) {
  const VideoExport e = export_views(truth, s);
  nlohmann::ordered_json j;
  j["time_offset_s"] = e.time_offset_s;
  j["front_minus_side_s"] = e.front_minus_side_s;
  j["heading_rad"] = e.heading_rad;
  j["fps"] = s.fps;
  j["noise_m"] = s.noise_m;
  j["scale_to_m"] = s.scale_to_m;
  j["side_mapping"] = to_string(s.side);
  j["front_mapping"] = to_string(s.front);
  j["side_origin_m"] = {s.side_origin_m.x(), s.side_origin_m.y(), s.side_origin_m.z()};
  j["front_origin_m"] = {s.front_origin_m.x(), s.front_origin_m.y(), s.front_origin_m.z()};
  if (s.filmed_truth_s) j["filmed_truth_s"] = {s.filmed_truth_s->first, s.filmed_truth_s->second};
  j["side_frames"] = e.side_frames;
  j["front_frames"] = e.front_frames;
  // All three written to temporary names first, then renamed: a failure leaves none of them.
  const std::vector<std::pair<std::string, std::string>> files{
      {"side.txt", e.side_text}, {"front.txt", e.front_text}, {"video-truth.json", j.dump(2) + "\n"}};
  std::vector<std::filesystem::path> written;
  const auto remove_written = [&] {
    std::error_code ec;
    for (const auto& p : written) std::filesystem::remove(p, ec);
  };
  for (const auto& [name, text] : files) {
    const std::filesystem::path tmp = dir / (name + ".tmp");
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    written.push_back(tmp);
    if (!out) {
      remove_written();
      throw InputError({tmp.string(), {}, {}}, "cannot write the file");
    }
  }
  for (const auto& [name, text] : files) std::filesystem::rename(dir / (name + ".tmp"), dir / name);
}

}  // namespace kt::validate
