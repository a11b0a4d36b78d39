#pragma once
// Per-axis saturation detection (SaturationMask, core/types.hpp). Four rules,
// each for the accelerometer and the gyroscope separately:
//
//  1. Full scale known (hex input: its range setting's 32767 LSB; CSV: the range
//     given with --accel-range-g / --gyro-range-dps): |x| >= full_scale_fraction * F.
//  2. Rail touch. A sensor's output filter (or its analogue front end) lets a
//     fast peak touch the rail for a single sample, a little below it. The
//     plausible rails are spans [L, H] of full scale: a standard range (L = H),
//     or a part whose analogue chain saturates anywhere between its specified
//     range L and its digital full scale H (the ICM-20649 at +-30 g reads
//     1024 LSB/g: codes reach 32 g, and per axis its rail lies where its front
//     end saturates). For each axis and sign the recording's extreme E is a rail
//     when, for one span and tol = rail_tolerance_fraction,
//       |E| in [L (1 - tol), H (1 + tol)],
//       M <= H (1 + tol)   and   |E| >= (M - (H - L)) (1 - tol),
//     M the largest |value| on any axis of that sensor (the axes share one
//     range: a level another axis exceeds is no rail, unless by no more than
//     the span's width, where each axis saturates at its own level); then every sample of that
//     axis and sign within rail_band_fraction of E, s x >= |E| (1 - band), is
//     saturated. The spans: with a known full scale F, F itself and the
//     standard spans that reach into [0.9 F, F] (cut at F); without one, every
//     standard span (below). A channel clipped digitally (rule 1) on some samples
//     may be clipped in its analogue chain on others, a little below F (a scale
//     trim or cross-axis term applied after the clip): the rule applies to it too,
//     with the band digital_rail_band_fraction (the samples rising into a digital
//     clip, a few % below F, are genuine values).
//  3. Full scale unknown: a plateau, runs of >= min_run samples at the axis's
//     recording-wide extreme (a clipped ADC repeats its rail value).
//  4. Partly clipped intervals (partly_clipped, separate from the mask): a decimating
//     sensor averages its fast internal samples after the analogue clip, so a sample
//     next to a clipped one, or another axis of a clipped sample, can read well
//     below the rail while its interval held a clip (a ball impact of a few ms:
//     -19 g recorded where the interval's true mean is -71 g). Such axes, with
//     |x| >= partial_interval_fraction x the largest clipped value, next to a clipped run
//     of at least partial_min_run samples, are candidates that only a high-g channel
//     can settle (the smoothed method takes its values there; without one it keeps them
//     with the noise of a clip, SmoothedSettings::partial_clip_noise_fraction).
//
// The tolerance of rule 2 (3 %) covers a part's sensitivity tolerance (ICM-20649
// +-0.5 % accelerometer, +-1 % gyroscope at 25 C; 1-3 % for most consumer MEMS)
// and the scale correction a logger applies before it writes calibrated values
// (x-io's exports; typically < 2 %). The band (5 %) keeps the samples next to the
// rail whose interval was partly clipped by an analogue clip before the averaging
// (they read below the rail but are not the true value; taken as exact they pull
// the bridge's fit low). A genuine peak that happens to end within
// 3 % of a standard range is taken for a clip: the bridge then constrains it to at
// least its recorded value and fits it from its neighbours, so such a false mark
// costs one sample's exactness, while a missed clip hides up to several m/s.
#include <vector>

#include "kicktrack/core/types.hpp"

namespace kt {

/// A span of full scale [low, high] in a sensor's unit (g or deg/s): a standard range
/// (low = high) or a specified range below its digital full scale.
struct FullScaleSpan {
  double low = 0.0;
  double high = 0.0;
};

struct SaturationSettings {
  /// Rule 1: a sample is saturated on an axis when |value| >= fraction * full scale
  /// (full scale known); the last LSB step of a 16-bit ADC is 0.99997.
  double full_scale_fraction = 0.999;
  /// Rule 2: the recording's extreme counts as a rail within this relative
  /// distance of a plausible full scale ...
  double rail_tolerance_fraction = 0.03;
  /// ... and the samples within this fraction of that extreme are saturated.
  double rail_band_fraction = 0.05;
  /// ... and this fraction on a channel that also reaches the known digital full scale
  /// (its analogue clips sit within the errors after the clip, cross-axis +-2 % of
  /// the other axes' share, of F).
  double digital_rail_band_fraction = 0.02;
  /// Standard full-scale spans of MEMS accelerometers (g) and gyroscopes (deg/s),
  /// [specified range, digital full scale]: +-2/4/8/16 g (MPU-6050, BMI160, LSM6DSO,
  /// ICM-42688); 30-32 g, the ICM-20649's specified +-30 g up to its 16-bit 32 g,
  /// which also holds the +-32 g parts (KX134, LSM6DSO32); 64 g (KX134);
  /// 100/200/400 g (H3LIS331, ADXL375); 125/250/500/1000/2000/4000 deg/s. Rarer
  /// ranges (BMI088's 3/6/12/24 g, 245 or 300 deg/s) are left out: every level added
  /// is a band where a genuine peak of a walk is taken for a clip; give such a
  /// sensor's range with --accel-range-g.
  std::vector<FullScaleSpan> standard_accel_ranges_g = {{2, 2},   {4, 4},     {8, 8},     {16, 16},  {30, 32},
                                                        {64, 64}, {100, 100}, {200, 200}, {400, 400}};
  std::vector<FullScaleSpan> standard_gyro_ranges_dps = {{125, 125},   {250, 250},   {500, 500},
                                                         {1000, 1000}, {2000, 2000}, {4000, 4000}};
  /// Rule 3: without a known full scale, an axis is saturated where it sits at
  /// its recording-wide extreme value (within this relative tolerance) for at
  /// least `min_run` consecutive samples.
  double plateau_rel_tol = 1e-6;
  int min_run = 3;  // 3: duplicated rows (repeated time stamps) must not look like a plateau
  /// ... and that extreme is at least this large: no accelerometer has a range
  /// below +-2 g and no gyro one below +-125 deg/s, so a plateau below 95 % of
  /// those is a still axis of noise-free or coarsely rounded data, not a clip.
  double min_plateau_accel_mps2 = 0.95 * 2.0 * 9.80665;
  double min_plateau_gyro_radps = 0.95 * 125.0 * 0.017453292519943295;
  /// Rule 4 (partly_clipped): an accelerometer axis of a sample at or next to a clipped
  /// one may hide a clip inside its interval where |value| >= this fraction of the
  /// clip level (0: never).
  double partial_interval_fraction = 0.3;
  /// ... next to a clipped run of at least this many samples on its axis (the band
  /// of rule 2 may hold a genuine peak of one or two samples).
  int partial_min_run = 3;
};

/// The saturated axes of every sample of `rec` (its saturated_mask when it
/// carries one of the right size, else the rules above).
std::vector<SaturationMask> detect_saturation(const ImuRecording& rec, const SaturationSettings& settings = {});

/// Rule 4: the accelerometer axes, not in `clipped`, of the samples at or next to a clipped
/// run (>= partial_min_run samples on its axis) with |value| >=
/// partial_interval_fraction x the largest value of those runs.
std::vector<SaturationMask> partly_clipped(const ImuRecording& rec, const std::vector<SaturationMask>& clipped,
                                           const SaturationSettings& settings = {});

}  // namespace kt
