#include "kicktrack/validate/validate_kick.hpp"

#include <algorithm>
#include <cmath>

#include "kicktrack/core/error.hpp"
#include "kicktrack/validate/pairing.hpp"
#include "kicktrack/validate/signal.hpp"
#include "kicktrack/validate/time_align.hpp"

namespace kt::validate {

namespace {

struct TimeFit {
  double offset_s = 0.0;
  double correlation = 0.0;
};

struct SpeedSeries {
  std::vector<double> t_s, speed_mps;
};

SpeedSeries imu_speed(const Trajectory& tr, double from_s, double to_s) {
  SpeedSeries s;
  for (std::size_t i = 0; i < tr.size(); ++i)
    if (tr.t_s[i] >= from_s && tr.t_s[i] <= to_s) {
      s.t_s.push_back(tr.t_s[i]);
      s.speed_mps.push_back(tr.v_world_mps[i].norm());
    }
  return s;
}

std::string kick_name(std::size_t k, const KickMetrics& kick) {
  return "kick " + std::to_string(k + 1) + " (IMU " + num(kick.start_s) + ".." + num(kick.end_s) + " s)";
}

/// The end of the fit window (validate_kick.hpp): the IMU's peak speed within
/// the kick plus fit_after_peak_s, at most end_s.
double fit_end_s(const Trajectory& tr, const KickMetrics& kick, const ValidationSettings& s) {
  if (s.fit_window == FitWindow::whole_kick) return kick.end_s;
  double t_peak = kick.end_s, v_peak = -1.0;
  for (std::size_t i = 0; i < tr.size(); ++i)
    if (tr.t_s[i] >= kick.start_s && tr.t_s[i] <= kick.end_s && tr.v_world_mps[i].norm() > v_peak) {
      v_peak = tr.v_world_mps[i].norm();
      t_peak = tr.t_s[i];
    }
  return std::min(kick.end_s, t_peak + s.fit_after_peak_s);
}

/// The video must cover the kick from its start to the end of the fit window.
void check_coverage(const VideoTrajectory& video, std::size_t k, const KickMetrics& kick, double fit_end,
                    double offset_s) {
  const double half_frame = 0.5 / video.rate_hz;
  if (kick.start_s + offset_s < video.t_s.front() - half_frame || fit_end + offset_s > video.t_s.back() + half_frame)
    throw InputError({video.side_source, {}, {}},
                     "the video (" + num(video.t_s.front()) + ".." + num(video.t_s.back()) +
                         " s on its clock, i.e. IMU " + num(video.t_s.front() - offset_s) + ".." +
                         num(video.t_s.back() - offset_s) + " s at the offset " + num(offset_s, 4) +
                         " s) does not cover " + kick_name(k, kick) + " from its start to " + num(fit_end) + " s");
}

/// The video clock offset for one kick (video minus IMU) and the speed correlation there.
TimeFit align_time(const io::AnalysisDir& imu, std::size_t k, const VideoTrajectory& video, const VideoKinematics& vk,
                   const ValidationSettings& s) {
  const KickMetrics& kick = imu.kicks[k];
  const double fit_end = fit_end_s(imu.trajectory, kick, s);
  const double to_s = s.fit_window == FitWindow::whole_kick ? kick.end_s + s.correlation_pad_s : fit_end;
  const SpeedSeries a = imu_speed(imu.trajectory, kick.start_s - s.correlation_pad_s, to_s);
  std::size_t in_kick = 0;
  for (double t : a.t_s) in_kick += t >= kick.start_s && t <= fit_end;
  if (in_kick < 3) throw InputError({imu.dir.string(), {}, {}}, kick_name(k, kick) + " has fewer than 3 IMU samples");
  TimeFit fit;
  if (s.time_alignment == TimeAlignment::speed_correlation) {
    OffsetSearch search;
    search.tau_min_s = vk.t_s.front() - kick.start_s;
    search.tau_max_s = vk.t_s.back() - fit_end;
    if (search.tau_min_s > search.tau_max_s)
      throw InputError({video.side_source, {}, {}}, "the video lasts " + num(vk.t_s.back() - vk.t_s.front()) +
                                                        " s, shorter than " + kick_name(k, kick));
    search.step_s = 0.5 / video.rate_hz;
    search.min_overlap = in_kick;
    const auto e = estimate_offset(a.t_s, a.speed_mps, vk.t_s, vk.speed_mps, search);
    if (!e)
      throw InputError({video.side_source, {}, {}}, "cannot correlate the video speed with " + kick_name(k, kick));
    // The best match at an end of the searched range means the true offset may lie
    // beyond it, where the video would not cover the fit window.
    const bool at_edge =
        e->offset_s - search.tau_min_s < search.step_s || search.tau_max_s - e->offset_s < search.step_s;
    if (at_edge && search.tau_max_s - search.tau_min_s > 2.0 * search.step_s)
      throw InputError({video.side_source, {}, {}},
                       "the video speed matches " + kick_name(k, kick) +
                           " best at the edge of the offsets where it covers "
                           "the kick from its start to " +
                           num(fit_end) + " s (offset " + num(e->offset_s, 4) +
                           " s): the video probably starts too late or ends too early for this kick");
    fit.offset_s = e->offset_s;
    fit.correlation = e->correlation;
  } else {
    if (s.time_alignment == TimeAlignment::fixed) {
      fit.offset_s = s.fixed_offset_s;
    } else {
      const auto ti = first_crossing(a.t_s, a.speed_mps, s.motion_threshold_mps, a.t_s.front());
      const auto tv = first_crossing(vk.t_s, vk.speed_mps, s.motion_threshold_mps, vk.t_s.front());
      if (!ti) throw InputError({imu.dir.string(), {}, {}}, kick_name(k, kick) + " never reaches the motion threshold");
      if (!tv)
        throw InputError({video.side_source, {}, {}}, "the video speed never reaches the motion threshold of " +
                                                          num(s.motion_threshold_mps) + " m/s");
      fit.offset_s = *tv - *ti;
    }
    check_coverage(video, k, kick, fit_end, fit.offset_s);
    const auto r = shifted_correlation(a.t_s, a.speed_mps, vk.t_s, vk.speed_mps, fit.offset_s, 3);
    fit.correlation = r ? *r : 0.0;
  }
  return fit;
}

SystemMetrics metrics_of(const std::vector<double>& t, const std::vector<Vec3>& p, const std::vector<Vec3>& v,
                         const std::vector<std::uint8_t>& in_kick, Vec3* direction) {
  Reconstruction rec;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (in_kick[i]) {
      rec.trajectory.t_s.push_back(t[i]);
      rec.trajectory.p_world_m.push_back(p[i]);
      rec.trajectory.v_world_mps.push_back(v[i]);
    }
  const KickMetrics m = kick_metrics(rec, 0, rec.trajectory.size() - 1);
  if (direction) *direction = m.kick_direction_world;
  return {m.peak_speed_mps, m.peak_speed_time_s, m.backswing_height_m, m.backswing_top_time_s, m.path_length_m};
}

double pct(double imu, double video) { return video != 0.0 ? 100.0 * (imu - video) / video : 0.0; }

}  // namespace

void ValidationSettings::validate() const {
  if (!(video_cutoff_hz > 0.0)) throw InputError({}, "the video low-pass cutoff must be positive");
  if (!std::isfinite(fixed_offset_s)) throw InputError({}, "the fixed time offset must be finite");
  if (!(max_clock_offset_s > 0.0) || !(std::abs(fixed_offset_s) <= max_clock_offset_s))
    throw InputError({}, "the fixed time offset must be within ±" + num(max_clock_offset_s, 0) + " s");
  if (!(warn_peak_speed_pct > 0.0 && max_peak_speed_pct >= warn_peak_speed_pct))
    throw InputError({}, "the pairing limits must be positive, the error limit at least the warning limit");
  if (!(warn_fast_part_pct > 0.0 && max_fast_part_pct >= warn_fast_part_pct))
    throw InputError({}, "the fast-part pairing limits must be positive, the error limit at least the warning limit");
  if (!(max_kick_axis_angle_deg > 0.0 && max_kick_axis_angle_deg <= 90.0))
    throw InputError({}, "the kick axis angle limit must be within (0, 90] degrees");
  if (!(motion_threshold_mps > 0.0)) throw InputError({}, "the motion threshold must be positive");
  if (!(correlation_pad_s >= 0.0)) throw InputError({}, "the correlation padding must not be negative");
  if (!(min_correlation >= -1.0 && min_correlation <= 1.0))
    throw InputError({}, "the minimum correlation must be in [-1, 1]");
  if (!(rest_window_s >= 0.0)) throw InputError({}, "the rest window must not be negative");
  if (!(fit_after_peak_s >= 0.0)) throw InputError({}, "the fit window after the peak speed must not be negative");
}

namespace {

/// The requested kick, or the one whose speed correlates best with the video's, and its clock offset
/// (sets r.kick_index).
TimeFit choose_kick(const io::AnalysisDir& imu, const VideoTrajectory& video, const VideoKinematics& vk,
                    const ValidationSettings& s, KickValidation& r) {
  std::optional<TimeFit> best;
  std::optional<InputError> last_error;
  for (std::size_t k = 0; k < imu.kicks.size(); ++k) {
    if (s.kick_index && k != *s.kick_index) continue;
    try {
      const TimeFit f = align_time(imu, k, video, vk, s);
      if (!best || f.correlation > best->correlation) {
        best = f;
        r.kick_index = k;
      }
    } catch (const InputError& e) {
      last_error = e;
    }
  }
  if (!best) throw *last_error;
  return *best;
}

/// The common instants: the IMU's sample times from the rest window before the kick to its end that the
/// video covers, the video interpolated there; `rest` and `fit` mark the rest window and the fit window.
void sample_common_instants(KickValidation& r, const Trajectory& tr, const KickMetrics& kick, const VideoKinematics& vk,
                            const ValidationSettings& s, double fit_end, std::vector<std::uint8_t>& rest,
                            std::vector<std::uint8_t>& fit) {
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const double t = tr.t_s[i], tv = t + r.time_offset_s;
    if (t < kick.start_s - s.rest_window_s || t > kick.end_s) continue;
    if (tv < vk.t_s.front() || tv > vk.t_s.back()) continue;
    r.t_s.push_back(t);
    r.p_imu_m.push_back(tr.p_world_m[i]);
    r.v_imu_mps.push_back(tr.v_world_mps[i]);
    r.p_video_m.push_back(interp_linear(vk.t_s, vk.p_video_m, tv));
    r.v_video_mps.push_back(interp_linear(vk.t_s, vk.v_video_mps, tv));
    r.in_kick.push_back(t >= kick.start_s);
    rest.push_back(t < kick.start_s);
    fit.push_back(t >= kick.start_s && t <= fit_end);
    r.samples_in_kick += r.in_kick.back();
  }
}

/// Heading and origin: the IMU path turned into the video frame, both moved so that the frame's origin is
/// the video's rest position.
void align_frames(KickValidation& r, const std::vector<std::uint8_t>& fit, const std::vector<std::uint8_t>& rest,
                  OriginAlignment origin_alignment, double kick_start_s) {
  r.space = align_space(r.p_imu_m, r.p_video_m, r.in_kick, fit, rest, origin_alignment);
  Vec3 origin = r.space.origin == OriginAlignment::rest_before_kick ? r.space.video_anchor_m : Vec3(Vec3::Zero());
  if (r.space.origin == OriginAlignment::least_squares) {
    const SpatialAlignment rest_anchor =
        align_space(r.p_imu_m, r.p_video_m, r.in_kick, fit, rest, OriginAlignment::rest_before_kick);
    origin = rest_anchor.video_anchor_m;
  }
  const Mat3 R = r.space.R_video_imu();
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    r.p_imu_m[i] = r.space.to_video(r.p_imu_m[i]) - origin;
    r.v_imu_mps[i] = R * r.v_imu_mps[i];
    r.p_video_m[i] -= origin;
  }
  if (r.space.mirrored_fits_better)
    r.warnings.push_back({"video_axes_mirrored",
                          "a mirrored video frame fits the IMU path better (RMS " +
                              num(r.space.mirrored_rms_residual_m) + " m against " +
                              num(r.space.horizontal_rms_residual_m) + " m): check the sign of the view mappings",
                          kick_start_s});
}

/// The errors over the kick: position and velocity RMSE (also along the kick direction and per axis), speed
/// RMSE, and Bland-Altman limits of agreement per position axis.
void compare_over_kick(KickValidation& r) {
  std::vector<double> dp, dv, dvk, dspeed;
  std::array<std::vector<double>, 3> dax, imu_ax, video_ax;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    if (!r.in_kick[i]) continue;
    const Vec3 d = r.p_imu_m[i] - r.p_video_m[i];
    dp.push_back(d.norm());
    dv.push_back((r.v_imu_mps[i] - r.v_video_mps[i]).norm());
    dvk.push_back((r.v_imu_mps[i] - r.v_video_mps[i]).dot(r.kick_direction_video));
    dspeed.push_back(r.v_imu_mps[i].norm() - r.v_video_mps[i].norm());
    for (int a = 0; a < 3; ++a) {
      dax[a].push_back(d[a]);
      imu_ax[a].push_back(r.p_imu_m[i][a]);
      video_ax[a].push_back(r.p_video_m[i][a]);
    }
  }
  r.position_rmse_m = rms(dp);
  for (int a = 0; a < 3; ++a) r.position_rmse_axis_m[a] = rms(dax[a]);
  r.velocity_rmse_mps = rms(dv);
  r.velocity_rmse_kick_direction_mps = rms(dvk);
  r.speed_rmse_mps = rms(dspeed);
  for (int a = 0; a < 3; ++a) r.bland_altman[a] = bland_altman(imu_ax[a], video_ax[a]);
}

}  // namespace

KickValidation validate_kick(const io::AnalysisDir& imu, const VideoTrajectory& video, const ValidationSettings& s) {
  s.validate();
  const std::string imu_src = imu.dir.string();
  if (imu.kicks.empty()) throw InputError({imu_src, {}, {}}, "the analysis found no kick to validate");
  if (imu.trajectory.size() < 3) throw InputError({imu_src, {}, {}}, "the analysis has no trajectory");
  if (s.kick_index && *s.kick_index >= imu.kicks.size())
    throw InputError({imu_src, {}, {}}, "there is no kick " + std::to_string(*s.kick_index + 1) +
                                            "; the analysis has " + std::to_string(imu.kicks.size()) +
                                            " (numbered from 1)");
  const VideoKinematics vk = video_kinematics(video, s.video_cutoff_hz);

  KickValidation r;
  const TimeFit best = choose_kick(imu, video, vk, s, r);
  const KickMetrics& kick = imu.kicks[r.kick_index];
  if (s.time_alignment == TimeAlignment::speed_correlation && best.correlation < s.min_correlation)
    throw InputError({video.side_source, {}, {}},
                     "the video speed matches " + kick_name(r.kick_index, kick) + " only with correlation " +
                         num(best.correlation) + " (at least " + num(s.min_correlation) +
                         " expected): wrong files, wrong view mapping, or the views do not show this kick");
  if (best.correlation < s.min_correlation)
    r.warnings.push_back(
        {"weak_speed_correlation",
         "the IMU and video speed profiles correlate only with r = " + num(best.correlation) + " at the chosen offset",
         kick.start_s});
  const double fit_end = fit_end_s(imu.trajectory, kick, s);
  check_coverage(video, r.kick_index, kick, fit_end, best.offset_s);
  if (kick.end_s + best.offset_s > video.t_s.back() + 0.5 / video.rate_hz)
    r.warnings.push_back({"video_ends_before_kick_end",
                          "the video ends at IMU " + num(video.t_s.back() - best.offset_s) + " s, before the end of " +
                              kick_name(r.kick_index, kick) + ": the comparison stops there",
                          kick.end_s});
  r.kick_start_s = kick.start_s;
  r.kick_end_s = kick.end_s;
  r.time_alignment = s.time_alignment;
  r.time_offset_s = best.offset_s;
  r.speed_correlation = best.correlation;
  r.video_rate_hz = video.rate_hz;
  r.front_minus_side_s = video.front_minus_side_s;
  r.front_minus_side_common_m = video.front_minus_side_common_m;
  r.common_axis_rms_difference_m = video.common_axis_rms_difference_m;
  r.video_cutoff_hz = s.video_cutoff_hz;

  std::vector<std::uint8_t> rest, fit;
  sample_common_instants(r, imu.trajectory, kick, vk, s, fit_end, rest, fit);
  if (r.samples_in_kick < 3)
    throw InputError({imu_src, {}, {}}, kick_name(r.kick_index, kick) + " has fewer than 3 samples the video covers");
  align_frames(r, fit, rest, s.origin, kick.start_s);
  r.fit_end_s = fit_end;
  r.compared_until_s = r.t_s.back();

  r.imu = metrics_of(r.t_s, r.p_imu_m, r.v_imu_mps, r.in_kick, nullptr);
  r.video = metrics_of(r.t_s, r.p_video_m, r.v_video_mps, r.in_kick, &r.kick_direction_video);
  r.peak_speed_error_pct = pct(r.imu.peak_speed_mps, r.video.peak_speed_mps);
  r.backswing_height_error_pct = pct(r.imu.backswing_height_m, r.video.backswing_height_m);
  r.path_length_error_pct = pct(r.imu.path_length_m, r.video.path_length_m);
  check_view_roles(r, s, video.side_source, kick_name(r.kick_index, kick));
  check_pairing(r, s, video.side_source, kick_name(r.kick_index, kick));
  compare_over_kick(r);
  return r;
}

SetSummary summarize(const std::vector<KickValidation>& kicks) {
  SetSummary s;
  s.kicks = kicks.size();
  if (kicks.empty()) return s;
  const double n = static_cast<double>(kicks.size());
  for (const KickValidation& k : kicks) {
    s.path_length_imu_m += k.imu.path_length_m / n;
    s.path_length_video_m += k.video.path_length_m / n;
    s.position_rmse_m += k.position_rmse_m / n;
    s.velocity_rmse_mps += k.velocity_rmse_mps / n;
    s.velocity_rmse_kick_direction_mps += k.velocity_rmse_kick_direction_mps / n;
    s.peak_speed_imu_mps += k.imu.peak_speed_mps / n;
    s.peak_speed_video_mps += k.video.peak_speed_mps / n;
    s.peak_speed_abs_error_pct += std::abs(k.peak_speed_error_pct) / n;
    s.backswing_height_imu_m += k.imu.backswing_height_m / n;
    s.backswing_height_video_m += k.video.backswing_height_m / n;
    s.backswing_height_abs_error_pct += std::abs(k.backswing_height_error_pct) / n;
  }
  if (kicks.size() >= 2) {
    std::array<RepeatedMeasuresLoa, 3> loa;
    for (int a = 0; a < 3; ++a) {
      std::vector<std::vector<double>> groups;
      for (const KickValidation& k : kicks) {
        std::vector<double> d;
        for (std::size_t i = 0; i < k.t_s.size(); ++i)
          if (k.in_kick[i]) d.push_back(k.p_imu_m[i][a] - k.p_video_m[i][a]);
        groups.push_back(std::move(d));
      }
      loa[a] = repeated_measures_loa(groups);
    }
    s.position_loa = loa;
  }
  if (kicks.size() >= 3) {
    std::vector<double> pi, pv, bi, bv;
    for (const KickValidation& k : kicks) {
      pi.push_back(k.imu.peak_speed_mps);
      pv.push_back(k.video.peak_speed_mps);
      bi.push_back(k.imu.backswing_height_m);
      bv.push_back(k.video.backswing_height_m);
    }
    s.peak_speed_ba = bland_altman(pi, pv);
    s.backswing_height_ba = bland_altman(bi, bv);
  }
  return s;
}

}  // namespace kt::validate
