// The driver of the filter and smoother of eskf_smoother.hpp: blocks of
// samples between nodes (propagation.hpp), the still-phase updates at their
// ends (still_updates.hpp) and the smoother over each window of nodes
// (rts_smoother.hpp).
#include "kicktrack/motion/smoothed/eskf_smoother.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "kicktrack/motion/smoothed/error_state.hpp"
#include "kicktrack/motion/smoothed/filter_state.hpp"
#include "kicktrack/motion/smoothed/propagation.hpp"
#include "kicktrack/motion/smoothed/rts_smoother.hpp"
#include "kicktrack/motion/smoothed/still_updates.hpp"
#include "kicktrack/motion/stationary/shoe_detector.hpp"

namespace kt {
namespace {

using eskf::kBa;
using eskf::kP;
using eskf::kV;
using eskf::MatN;
using eskf::Node;
using eskf::VecN;

/// The samples whose attitude the output frame needs without attitude_per_sample: the
/// first one after t_0 + sensor_delay_s and the one after it (advance_trajectory
/// interpolates the first sample's attitude between them), at most all.
std::size_t attitude_prefix(const ImuRecording& rec) {
  if (rec.size() == 0) return 0;
  const double tau_s = rec.t_s[0] + std::max(0.0, rec.sensor_delay_s);
  const auto after =
      static_cast<std::size_t>(std::upper_bound(rec.t_s.begin(), rec.t_s.end(), tau_s) - rec.t_s.begin());
  return std::min(rec.size(), after + 2);
}

/// One run of the forward pass with its smoother windows.
template <int NA, int NG>
class EskfRun {
  static constexpr int N = eskf::state_size(NA, NG);
  static constexpr bool accel_matrix = NA == eskf::kBiasAndMatrix, gyro_matrix = NG == eskf::kBiasAndMatrix;

 public:
  EskfRun(const ImuRecording& rec, const std::vector<std::uint8_t>& stationary,
          const std::vector<std::uint8_t>& saturated, const FullScale& full_scale, const InitialAlignment& alignment,
          double rate_hz, const SmoothedSettings& settings, const std::vector<BridgedNoise>& bridged)
      : rec_(rec),
        stationary_(stationary),
        alignment_(alignment),
        settings_(settings),
        n_(rec.size()),
        attitude_samples_(settings.attitude_per_sample ? n_ : attitude_prefix(rec)),
        block_samples_(
            std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(settings.covariance_step_s * rate_hz)))),
        still_block_samples_(std::max<std::size_t>(
            block_samples_, static_cast<std::size_t>(std::lround(settings.still_covariance_step_s * rate_hz)))),
        gravity_(alignment),
        propagation_(rec, settings, gravity_, eskf::SampleNoiseModel(settings.noise, full_scale, saturated, bridged)),
        smoother_(rec, out_) {}

  SmoothedTrack run() {
    auto& tr = out_.trajectory;
    tr.t_s = rec_.t_s;
    tr.p_world_m.assign(n_, Vec3::Zero());
    tr.v_world_mps.assign(n_, Vec3::Zero());
    tr.q_world_sensor.assign(attitude_samples_, alignment_.q_world_sensor);
    out_.speed_sigma_mps.assign(n_, 0.0);
    out_.p_sigma_m.assign(n_, Vec3::Zero());
    out_.stationary.assign(n_, 0);
    if (n_ == 0) return std::move(out_);
    out_.stationary[0] = stationary_[0] == kStill;
    start();
    for (std::size_t k = 1; k < n_; ++k) {
      if (k == block_start_ + 1) begin_block();
      propagation_.step(k, f_.x, adaptation_.scale);
      record(k);
      block_gyro_sum_ += rec_.gyro_radps[k];
      const bool still_phase = stationary_[k] != kMoving;
      if (still_phase && still_since_t_ < 0.0) still_since_t_ = rec_.t_s[k];
      if (!still_phase) still_since_t_ = -1.0;
      if (!(k - block_start_ >= block_len(block_start_) || ends_block(k))) continue;
      close_window_if_due(k, close_block(k));
    }
    out_.final_accel_bias_mps2 = f_.x.ba;
    out_.final_gyro_bias_radps = f_.x.bg;
    out_.final_accel_matrix = f_.x.Ma;
    out_.final_gyro_matrix = f_.x.Mg;
    out_.velocity_noise_scale = adaptation_.scale;
    return std::move(out_);
  }

 private:
  /// Blocks in a still phase are longer; block_start + 1 is the block's first sample.
  std::size_t block_len(std::size_t start) const {
    return start + 1 < n_ && stationary_[start + 1] ? still_block_samples_ : block_samples_;
  }
  /// The last sample, or the last before a still/motion boundary.
  bool ends_block(std::size_t k) const { return k + 1 == n_ || stationary_[k + 1] != stationary_[k]; }

  /// The state after the initial alignment; the local gravity g0 known to
  /// gravity_sigma measures the accel parameters along u,
  /// y = g0 - g_nom = -(u^T db_a + g_m u^T dM_a u).
  void start() {
    const SmoothedNoise& nz = settings_.noise;
    f_.x.q = alignment_.q_world_sensor;
    f_.x.bg = alignment_.gyro_bias_radps;
    f_.P = eskf::initial_covariance<NA, NG>(alignment_, settings_);
    if (alignment_.from_still_period && nz.gravity_sigma_mps2 > 0.0) {
      VecN<N> h = VecN<N>::Zero();
      h.template segment<3>(kBa) = -gravity_.u_up_sensor;
      if constexpr (accel_matrix) h.template segment<9>(kBa + 3) = -gravity_.g_m * gravity_.vec_uuT.transpose();
      eskf::inject<NA, NG>(f_.x,
                           eskf::update_linear<N>(f_.P, h, nz.gravity_mps2 - gravity_.template of<accel_matrix>(f_.x),
                                                  nz.gravity_sigma_mps2));
    }
    nodes_.reserve(64);
    start_window(0);
    window_start_t_ = rec_.t_s[0];
    still_since_t_ = stationary_[0] ? rec_.t_s[0] : -1.0;
  }

  /// The block after block_start_: its samples up to its node, by the test of run().
  void begin_block() {
    std::size_t k1 = block_start_ + 1;
    const std::size_t len = block_len(block_start_);
    while (!(k1 - block_start_ >= len || ends_block(k1))) ++k1;
    propagation_.begin_block(block_start_, k1 - block_start_, f_.x);
  }

  void record(std::size_t k) {
    auto& tr = out_.trajectory;
    tr.p_world_m[k] = f_.x.p;
    tr.v_world_mps[k] = f_.x.v;
    if (k < attitude_samples_) tr.q_world_sensor[k] = f_.x.q;
  }

  /// Node at sample k: the covariance propagated over the block, then the
  /// still updates; returns whether the block was still. (Blocks never cross
  /// a still/motion boundary: a block is a still phase's first when the
  /// sample before it moved.) A candidate stance is decided at its first block.
  bool close_block(std::size_t k) {
    Node<N>& node = nodes_.emplace_back();
    node.sample = k;
    node.p_prior = propagation_.propagate(f_.P, node.phi_p_post_prev);
    f_.P = node.p_prior;
    const std::uint8_t kind = stationary_[k];
    if (kind == kCandidateStance && stationary_[block_start_] == kMoving) {
      stance_accepted_ = eskf::stance_on_ground<N>(f_.x, f_.P, settings_, seen_motion_, stance_rejections_);
      stance_rejections_ = stance_accepted_ ? 0 : stance_rejections_ + 1;
    }
    const bool still = kind == kStill || (kind == kCandidateStance && stance_accepted_);
    if (still) {
      eskf::StillBlock b;
      b.gyro_mean_radps = block_gyro_sum_ / static_cast<double>(k - block_start_);
      b.length_samples = static_cast<double>(k - block_start_);
      b.block_samples = static_cast<double>(block_samples_);
      b.still_for_s = rec_.t_s[k] - still_since_t_;
      b.first_of_still = !stationary_[block_start_];
      b.after_motion = seen_motion_;
      b.candidate_stance = kind == kCandidateStance;
      const auto c = eskf::still_update<NA, NG>(f_.x, f_.P, b, settings_.noise, adaptation_);
      node.dx = c.dx;
      ++out_.zupt_updates;
      if (c.zaru) ++out_.zaru_updates;
      record(k);
    }
    if (!still) seen_motion_ = true;
    const std::uint8_t flag =
        still ? kind : std::uint8_t{kMoving};  // kStill, or kCandidateStance for an accepted running stance
    for (std::size_t i = block_start_ + 1; i <= k; ++i) out_.stationary[i] = flag;
    if (kind == kStill) stance_rejections_ = 0;
    node.p_post = f_.P;
    block_start_ = k;
    block_gyro_sum_.setZero();
    return still;
  }

  /// A window ends at the last block of a still phase, at the end, or after
  /// max_window_s. Long rest: once a still phase has lasted smoothing_rest_s
  /// the window is closed, and every later block of that rest is its own
  /// window, filtered only (a two-node window: nothing after it to smooth with).
  void close_window_if_due(std::size_t k, bool still) {
    const bool last = k + 1 == n_;
    const bool end_of_still = still && (last || !stationary_[k + 1]);
    const bool long_rest =
        still && settings_.smoothing_rest_s > 0.0 && rec_.t_s[k] - still_since_t_ >= settings_.smoothing_rest_s;
    if (!(end_of_still || last || long_rest || rec_.t_s[k] - window_start_t_ >= settings_.max_window_s)) return;
    if (long_rest && nodes_.size() == 2) {
      smoother_.filtered_only(nodes_[0], nodes_[1]);
    } else {
      smoother_.smooth(nodes_);
      ++out_.windows;
    }
    // The next window starts from this (terminal, filtered) node; position
    // is re-anchored: its covariance is reset to the floor.
    f_.P.template middleRows<3>(kP).setZero();
    f_.P.template middleCols<3>(kP).setZero();
    f_.P.template block<3, 3>(kP, kP) = eskf::kPositionFloorM * eskf::kPositionFloorM * Mat3::Identity();
    start_window(k);
    window_start_t_ = rec_.t_s[k];
  }

  /// A window's first node: the filtered state at `sample`, no transition into it.
  void start_window(std::size_t sample) {
    Node<N> start;
    start.sample = sample;
    start.p_prior = start.p_post = f_.P;
    start.phi_p_post_prev.setZero();
    nodes_.clear();
    nodes_.push_back(start);
  }

  const ImuRecording& rec_;
  const std::vector<std::uint8_t>& stationary_;
  const InitialAlignment& alignment_;
  const SmoothedSettings& settings_;
  const std::size_t n_;
  const std::size_t attitude_samples_;  ///< samples whose attitude is stored (SmoothedSettings::attitude_per_sample)
  const std::size_t block_samples_, still_block_samples_;
  const eskf::RestGravity gravity_;
  SmoothedTrack out_;
  eskf::FilterState<NA, NG> f_;
  eskf::Propagation<NA, NG> propagation_;
  eskf::Smoother<N, gyro_matrix ? 9 : 0> smoother_;
  std::vector<Node<N>> nodes_;
  eskf::VelocityNoiseAdaptation adaptation_;
  std::size_t block_start_ = 0;
  Vec3 block_gyro_sum_ = Vec3::Zero();
  double window_start_t_ = 0.0;
  double still_since_t_ = -1.0;
  bool seen_motion_ = false;  ///< the level-ground update needs a motion before the still phase
  bool stance_accepted_ = false;
  int stance_rejections_ = 0;  ///< candidate stances rejected since the last still phase  ///< the current candidate
                               ///< stance was taken as a stance
};

}  // namespace

SmoothedTrack eskf_smooth(const ImuRecording& rec, const std::vector<std::uint8_t>& stationary,
                          const std::vector<std::uint8_t>& saturated, const FullScale& full_scale,
                          const InitialAlignment& alignment, double rate_hz, const SmoothedSettings& settings,
                          const std::vector<BridgedNoise>& bridged) {
  using eskf::kBiasAndMatrix;
  using eskf::kBiasOnly;
  const SmoothedNoise& nz = settings.noise;
  const bool accel_matrix = nz.accel_scale_sigma_fraction > 0.0 || nz.accel_cross_axis_sigma_fraction > 0.0;
  const bool gyro_matrix = nz.gyro_scale_sigma_fraction > 0.0 || nz.gyro_cross_axis_sigma_fraction > 0.0;
  if (accel_matrix && gyro_matrix)
    return EskfRun<kBiasAndMatrix, kBiasAndMatrix>(rec, stationary, saturated, full_scale, alignment, rate_hz, settings,
                                                   bridged)
        .run();
  if (accel_matrix)
    return EskfRun<kBiasAndMatrix, kBiasOnly>(rec, stationary, saturated, full_scale, alignment, rate_hz, settings,
                                              bridged)
        .run();
  if (gyro_matrix)
    return EskfRun<kBiasOnly, kBiasAndMatrix>(rec, stationary, saturated, full_scale, alignment, rate_hz, settings,
                                              bridged)
        .run();
  return EskfRun<kBiasOnly, kBiasOnly>(rec, stationary, saturated, full_scale, alignment, rate_hz, settings, bridged)
      .run();
}

}  // namespace kt
