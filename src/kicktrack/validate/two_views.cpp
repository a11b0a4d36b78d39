#include "kicktrack/validate/two_views.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "kicktrack/core/error.hpp"
#include "kicktrack/validate/signal.hpp"
#include "kicktrack/validate/time_align.hpp"

namespace kt::validate {

namespace {

const char* kAxisNames = "xyz";

AxisMap parse_axis(const std::string& s, const std::string& whole) {
  const auto bad = [&] {
    return InputError({}, "cannot read the view mapping '" + whole +
                              "': expected two signed axes like '+x,+z' (image x, image y -> world x, y or z)");
  };
  if (s.size() != 2 || (s[0] != '+' && s[0] != '-')) throw bad();
  const char a = static_cast<char>(std::tolower(static_cast<unsigned char>(s[1])));
  if (a < 'x' || a > 'z') throw bad();
  return {a - 'x', s[0] == '-' ? -1.0 : 1.0};
}

double seen(const TrackerTrack& v, const AxisMap& m, std::size_t k, bool image_x) {
  return m.sign * (image_x ? v.x_m[k] : v.y_m[k]);
}

/// Position of one view at time t (only the two axes it sees are meaningful).
struct ViewSampler {
  const TrackerTrack& view;
  ViewMapping map;
  Vec3 at(double t) const {
    Vec3 p = Vec3::Zero();
    p[map.image_x.axis] = map.image_x.sign * interp_linear(view.t_s, view.x_m, t);
    p[map.image_y.axis] = map.image_y.sign * interp_linear(view.t_s, view.y_m, t);
    return p;
  }
};

void check_view(const TrackerTrack& v, const TwoViewSettings& s, const char* role) {
  if (v.size() < s.min_frames)
    throw InputError({v.source, {}, {}}, std::string("the ") + role + " view has only " + std::to_string(v.size()) +
                                             " marked frames; at least " + std::to_string(s.min_frames) +
                                             " are needed");
  const double dt = median_step_s(v.t_s);
  for (std::size_t k = 0; k + 1 < v.size(); ++k)
    if (v.t_s[k + 1] - v.t_s[k] > s.max_gap_s + 0.5 * dt)
      throw InputError({v.source, v.line[k + 1], {}}, std::string("the ") + role + " view has a gap of " +
                                                          std::to_string(v.t_s[k + 1] - v.t_s[k]) +
                                                          " s without marked frames before this line (at most " +
                                                          std::to_string(s.max_gap_s) + " s is bridged)");
}

/// The front clock minus the side clock that best correlates the common axis as the two views see it
/// (zs, zf, each on its own clock; low-passed first when the frame rates allow), into out.
void sync_on_common_axis(const TrackerTrack& side, const TrackerTrack& front, const std::vector<double>& zs,
                         const std::vector<double>& zf, double dt_side, double dt_front, const TwoViewSettings& s,
                         VideoTrajectory& out) {
  const double dur = std::min(side.t_s.back() - side.t_s.front(), front.t_s.back() - front.t_s.front());
  OffsetSearch search;
  search.tau_min_s = front.t_s.front() - side.t_s.back();
  search.tau_max_s = front.t_s.back() - side.t_s.front();
  search.step_s = 0.5 * std::min(dt_side, dt_front);
  search.min_overlap = std::max(s.min_frames, static_cast<std::size_t>(0.5 * dur / dt_side));
  const bool smooth = s.sync_cutoff_hz > 0.0 && std::min(1.0 / dt_side, 1.0 / dt_front) > 2.5 * s.sync_cutoff_hz;
  const auto e = smooth ? estimate_offset(side.t_s, lowpass_zero_phase(zs, 1.0 / dt_side, s.sync_cutoff_hz), front.t_s,
                                          lowpass_zero_phase(zf, 1.0 / dt_front, s.sync_cutoff_hz), search)
                        : estimate_offset(side.t_s, zs, front.t_s, zf, search);
  if (!e)
    throw InputError({front.source, {}, {}},
                     "cannot align the front view with the side view: they share too few "
                     "frames, or the common axis does not move");
  out.front_minus_side_s = e->offset_s;
  out.common_axis_correlation = e->correlation;
}

/// A uniform grid on the side clock over the frames both views cover (front clock = side clock + tau).
std::vector<double> common_grid(const TrackerTrack& side, const TrackerTrack& front, double tau, double dt_side,
                                const TwoViewSettings& s) {
  std::vector<double> t_s;
  const double lo = std::max(side.t_s.front(), front.t_s.front() - tau);
  const double hi = std::min(side.t_s.back(), front.t_s.back() - tau);
  const double k0 = std::ceil((lo - side.t_s.front()) / dt_side - 1e-9);
  for (double k = k0;; k += 1.0) {
    const double t = side.t_s.front() + k * dt_side;
    if (t > hi + 1e-9 * dt_side) break;
    t_s.push_back(std::min(t, hi));
  }
  if (t_s.size() < s.min_frames)
    throw InputError({front.source, {}, {}}, "the front and side views share only " + std::to_string(t_s.size()) +
                                                 " frames after time alignment (front minus side " +
                                                 std::to_string(tau) + " s); at least " + std::to_string(s.min_frames) +
                                                 " are needed");
  return t_s;
}

/// The position on out.t_s from both views: each axis from the view that sees it, the common axis `fc` as the
/// mean of the two after removing their mean difference, which must stay within s.max_common_axis_rms_m.
void fuse_views(const TrackerTrack& side, const TrackerTrack& front, int fc, const std::set<int>& side_axes,
                const TwoViewSettings& s, VideoTrajectory& out) {
  const double tau = out.front_minus_side_s;
  const ViewSampler ss{side, s.side}, fs{front, s.front};
  std::vector<Vec3> ps(out.t_s.size()), pf(out.t_s.size());
  double mean_diff = 0.0;
  for (std::size_t k = 0; k < out.t_s.size(); ++k) {
    ps[k] = ss.at(out.t_s[k]);
    pf[k] = fs.at(std::clamp(out.t_s[k] + tau, front.t_s.front(), front.t_s.back()));
    mean_diff += pf[k][fc] - ps[k][fc];
  }
  mean_diff /= static_cast<double>(out.t_s.size());
  double ss_diff = 0.0;
  for (std::size_t k = 0; k < out.t_s.size(); ++k) {
    const double d = pf[k][fc] - mean_diff - ps[k][fc];
    ss_diff += d * d;
  }
  out.front_minus_side_common_m = mean_diff;
  out.common_axis_rms_difference_m = std::sqrt(ss_diff / static_cast<double>(out.t_s.size()));
  if (out.common_axis_rms_difference_m > s.max_common_axis_rms_m)
    throw InputError({front.source, {}, {}},
                     std::string("the front and side views disagree on the common axis (") + kAxisNames[fc] + ") by " +
                         std::to_string(out.common_axis_rms_difference_m) + " m RMS after alignment (limit " +
                         std::to_string(s.max_common_axis_rms_m) +
                         " m): check the view mappings, the calibration and that both files track the same kick");
  out.p_video_m.resize(out.t_s.size());
  for (std::size_t k = 0; k < out.t_s.size(); ++k) {
    Vec3 p = ps[k];
    for (int a = 0; a < 3; ++a)
      if (a != fc && side_axes.count(a) == 0) p[a] = pf[k][a];
    p[fc] = 0.5 * (ps[k][fc] + pf[k][fc] - mean_diff);
    out.p_video_m[k] = p;
  }
}

}  // namespace

ViewMapping parse_view_mapping(const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) parse_axis("", text);  // throws
  return {parse_axis(text.substr(0, comma), text), parse_axis(text.substr(comma + 1), text)};
}

std::string to_string(const ViewMapping& m) {
  const auto one = [](const AxisMap& a) { return std::string(a.sign < 0 ? "-" : "+") + kAxisNames[a.axis]; };
  return one(m.image_x) + "," + one(m.image_y);
}

void TwoViewSettings::validate() const {
  for (const ViewMapping* m : {&side, &front}) {
    for (const AxisMap* a : {&m->image_x, &m->image_y})
      if (a->axis < 0 || a->axis > 2 || std::abs(std::abs(a->sign) - 1.0) > 0.0)
        throw InputError({}, "a view mapping names an axis outside x, y, z or a sign other than +/-");
    if (m->image_x.axis == m->image_y.axis)
      throw InputError({}, "a view maps both image axes to the same world axis (" + to_string(*m) + ")");
  }
  std::set<int> s{side.image_x.axis, side.image_y.axis}, f{front.image_x.axis, front.image_y.axis}, all = s;
  all.insert(f.begin(), f.end());
  if (all.size() != 3)
    throw InputError({}, "the side (" + to_string(side) + ") and front (" + to_string(front) +
                             ") views must together see x, y and z, sharing exactly one axis");
  if (!(max_common_axis_rms_m > 0.0)) throw InputError({}, "the view consistency tolerance must be positive");
  if (!(max_gap_s >= 0.0)) throw InputError({}, "the longest bridged gap must not be negative");
  if (min_frames < 3) throw InputError({}, "at least 3 frames are needed");
  if (!(sync_cutoff_hz >= 0.0)) throw InputError({}, "the view-sync low-pass cutoff must not be negative");
  if (!std::isfinite(front_minus_side_s)) throw InputError({}, "the fixed view offset must be finite");
}

VideoTrajectory merge_views(const TrackerTrack& side, const TrackerTrack& front, const TwoViewSettings& s) {
  s.validate();
  check_view(side, s, "side");
  check_view(front, s, "front");
  VideoTrajectory out;
  out.side_frames = side.size();
  out.front_frames = front.size();
  out.side_source = side.source;
  out.front_source = front.source;
  const std::set<int> side_axes{s.side.image_x.axis, s.side.image_y.axis};
  const bool front_x_common = side_axes.count(s.front.image_x.axis) > 0;
  const AxisMap fc = front_x_common ? s.front.image_x : s.front.image_y;
  const bool side_x_common = s.side.image_x.axis == fc.axis;
  const AxisMap sc = side_x_common ? s.side.image_x : s.side.image_y;
  out.common_axis = fc.axis;

  // The common axis as seen by each view, on its own clock.
  std::vector<double> zs(side.size()), zf(front.size());
  for (std::size_t k = 0; k < side.size(); ++k) zs[k] = seen(side, sc, k, side_x_common);
  for (std::size_t k = 0; k < front.size(); ++k) zf[k] = seen(front, fc, k, front_x_common);

  const double dt_side = frame_step_s(side.t_s), dt_front = frame_step_s(front.t_s);
  if (!(dt_side > 0.0) || !(dt_front > 0.0)) throw InputError({side.source, {}, {}}, "cannot find the frame rate");
  out.rate_hz = 1.0 / dt_side;
  if (s.sync == ViewSync::common_axis) sync_on_common_axis(side, front, zs, zf, dt_side, dt_front, s, out);
  else out.front_minus_side_s = s.front_minus_side_s;
  out.t_s = common_grid(side, front, out.front_minus_side_s, dt_side, s);
  fuse_views(side, front, fc.axis, side_axes, s, out);
  return out;
}

VideoKinematics video_kinematics(const VideoTrajectory& video, double cutoff_hz) {
  if (!(cutoff_hz > 0.0) || !(video.rate_hz > 2.5 * cutoff_hz))
    throw InputError({}, "the video low-pass cutoff " + std::to_string(cutoff_hz) +
                             " Hz needs a frame rate above 2.5 times it; the video runs at " +
                             std::to_string(video.rate_hz) + " frames/s");
  VideoKinematics k;
  k.t_s = video.t_s;
  k.p_video_m = lowpass_zero_phase(video.p_video_m, video.rate_hz, cutoff_hz);
  k.v_video_mps = differentiate(k.t_s, k.p_video_m);
  k.speed_mps.resize(k.t_s.size());
  for (std::size_t i = 0; i < k.t_s.size(); ++i) k.speed_mps[i] = k.v_video_mps[i].norm();
  return k;
}

}  // namespace kt::validate
