#pragma once
// Helpers of the stream tests: simulated recordings, feeding an analyzer,
// matching live kicks with batch kicks; running the CLI and temporary folders
// from support/run_cli.hpp.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "kicktrack/pipeline/analyze.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "kicktrack/stream/live_analyzer.hpp"
#include "support/run_cli.hpp"

namespace kt::test {

inline ImuRecording simulated(const std::string& scenario, std::uint64_t seed) {
  return sim::simulate(seed, sim::scenario_settings(scenario)).recording;
}

inline io::StreamFormat format_of(const ImuRecording& rec) {
  io::StreamFormat f;
  f.accel_full_scale_mps2 = rec.accel_full_scale_mps2;
  f.gyro_full_scale_radps = rec.gyro_full_scale_radps;
  f.sample_timing = rec.sample_timing;
  f.sensor_delay_s = rec.sensor_delay_s;
  return f;
}

/// Every event of the recording fed sample by sample, then the end of the stream.
inline std::vector<stream::LiveEvent> feed(stream::LiveAnalyzer& live, const ImuRecording& rec) {
  std::vector<stream::LiveEvent> all;
  for (std::size_t i = 0; i < rec.size(); ++i) {
    io::LineSample s;
    s.t_s = rec.t_s[i];
    s.accel_mps2 = rec.accel_mps2[i];
    s.gyro_radps = rec.gyro_radps[i];
    for (const auto& e : live.push(s)) all.push_back(e);
  }
  for (const auto& e : live.restart(stream::Interruption::EndOfStream)) all.push_back(e);
  return all;
}

inline std::vector<KickMetrics> complete_kicks(const std::vector<stream::LiveEvent>& events) {
  std::vector<KickMetrics> k;
  for (const auto& e : events)
    if (e.complete) k.push_back(e.kick);
  return k;
}

/// Largest relative difference of the scalar metrics of two kicks (times relative to the duration).
inline double worst_relative_difference(const KickMetrics& live, const KickMetrics& batch) {
  auto rel = [](double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-9); };
  const double d = batch.end_s - batch.start_s;
  double w = rel(live.peak_speed_mps, batch.peak_speed_mps);
  w = std::max(w, rel(live.backswing_height_m, batch.backswing_height_m));
  w = std::max(w, rel(live.path_length_m, batch.path_length_m));
  w = std::max(w, rel(live.end_s - live.start_s, d));
  for (const auto& [a, b] : {std::pair{live.start_s, batch.start_s}, std::pair{live.end_s, batch.end_s},
                             std::pair{live.peak_speed_time_s, batch.peak_speed_time_s},
                             std::pair{live.backswing_top_time_s, batch.backswing_top_time_s}})
    w = std::max(w, std::abs(a - b) / d);
  return w;
}

inline std::string cli() { return KICKTRACK_CLI; }

}  // namespace kt::test
