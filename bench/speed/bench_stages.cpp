// Google Benchmark of kicktrack's stages, one core, on a tiled simulated
// session (synthetic.hpp) at 1 kHz held in memory:
//   readers (x-io CSV, ICM-20649 hex, generic CSV) on in-memory text,
//   attitude integration (default coning-corrected rotation vector, batch and
//   one attitude_step per sample, and the paper's first-order update), the
//   paper and smoothed methods and the smoothed method's sub-stages, kick
//   detection, and the output writers.
// Each reports samples/s ("samples_per_s"); readers also bytes/s.
//
//   bench_speed_stages [--length-s=300] [--quick] [google benchmark flags]
//   e.g. --benchmark_out=stages.json --benchmark_out_format=json
// --quick uses 30 s of data (for a smoke run); the default 300 s (300 k
// samples, about 20 MB of x-io CSV) is large enough not to sit in cache.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "kicktrack/io/read.hpp"
#include "kicktrack/io/write_results.hpp"
#include "kicktrack/kick/metrics.hpp"
#include "kicktrack/motion/attitude/rotation_vector.hpp"
#include "kicktrack/motion/method.hpp"
#include "kicktrack/motion/paper/paper_stages.hpp"
#include "kicktrack/motion/smoothed/eskf_smoother.hpp"
#include "kicktrack/motion/smoothed/initial_alignment.hpp"
#include "kicktrack/motion/stationary/shoe_detector.hpp"
#include "kicktrack/pipeline/analyze.hpp"
#include "kicktrack/sensor/saturation.hpp"
#include "synthetic.hpp"

namespace {

using namespace kt;

double g_length_s = 300.0;
constexpr double kRate_hz = 1000.0;

struct Data {
  ImuRecording rec;
  std::string xio, hex, csv;
  Reconstruction paper, smoothed;
};

const Data& data() {
  static const std::unique_ptr<Data> d = [] {
    auto p = std::make_unique<Data>();
    p->rec = bench::tiled_session(kRate_hz, g_length_s);
    p->xio = bench::as_xio_csv(p->rec);
    p->hex = bench::as_icm20649_hex(p->rec);
    p->csv = bench::as_generic_csv(p->rec);
    // The recording as the x-io reader returns it (rate, warnings) for the later stages.
    p->rec = io::parse_recording(p->xio, "tiled session", {});
    p->paper = reconstruct_paper(p->rec, {});
    p->smoothed = reconstruct_smoothed(p->rec, {});
    return p;
  }();
  return *d;
}

void per_sample(benchmark::State& state, std::size_t n, std::size_t bytes = 0) {
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["samples"] = static_cast<double>(n);
  if (bytes) state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(bytes));
}

void read_text(benchmark::State& state, const std::string& text, const io::ReadSettings& settings) {
  std::size_t n = 0;
  for (auto _ : state) {
    ImuRecording r = io::parse_recording(text, "bench", settings);
    n = r.size();
    benchmark::DoNotOptimize(r.accel_mps2.data());
  }
  per_sample(state, n, text.size());
}

void BM_read_xio_csv(benchmark::State& state) { read_text(state, data().xio, {}); }
void BM_read_icm20649_hex(benchmark::State& state) { read_text(state, data().hex, {}); }
void BM_read_generic_csv(benchmark::State& state) {
  io::ReadSettings s;
  s.columns = "t,ax,ay,az,gx,gy,gz";
  s.accel_unit = io::AccelUnit::Mps2;
  s.gyro_unit = io::GyroUnit::Radps;
  read_text(state, data().csv, s);
}

void BM_attitude_coning(benchmark::State& state) {
  const ImuRecording& r = data().rec;
  for (auto _ : state) {
    AttitudeTrack a = integrate_attitude(r.t_s, r.gyro_radps, Vec3::Zero(), Quat::Identity());
    benchmark::DoNotOptimize(a.q_world_sensor.data());
  }
  per_sample(state, r.size());
}

// The same update one sample at a time through attitude_step, as the smoothed
// method's filter calls it (exact normalisation per step, no blocks).
void BM_attitude_coning_per_step(benchmark::State& state) {
  const ImuRecording& r = data().rec;
  for (auto _ : state) {
    AttitudeTrack a;
    a.q_world_sensor.resize(r.size());
    a.q_mid.resize(r.size());
    Quat q = Quat::Identity();
    Vec3 alpha_prev = Vec3::Zero();
    a.q_world_sensor[0] = a.q_mid[0] = q;
    for (std::size_t k = 1; k < r.size(); ++k) {
      const AttitudeStep st =
          attitude_step(q, r.gyro_radps[k], r.t_s[k] - r.t_s[k - 1], alpha_prev, AttitudeUpdate::ConingCorrected);
      q = a.q_world_sensor[k] = st.q_end;
      a.q_mid[k] = st.q_mid;
      alpha_prev = st.alpha;
    }
    benchmark::DoNotOptimize(a.q_world_sensor.data());
  }
  per_sample(state, r.size());
}

void BM_attitude_paper_eq6(benchmark::State& state) {
  const ImuRecording& r = data().rec;
  for (auto _ : state) {
    std::vector<Quat> q = paper::integrate_attitude(r.t_s, r.gyro_radps);
    benchmark::DoNotOptimize(q.data());
  }
  per_sample(state, r.size());
}

void BM_method_paper(benchmark::State& state) {
  const ImuRecording& r = data().rec;
  for (auto _ : state) {
    Reconstruction x = reconstruct_paper(r, {});
    benchmark::DoNotOptimize(x.trajectory.p_world_m.data());
  }
  per_sample(state, r.size());
}

void BM_method_smoothed(benchmark::State& state) {
  const ImuRecording& r = data().rec;
  for (auto _ : state) {
    Reconstruction x = reconstruct_smoothed(r, {});
    benchmark::DoNotOptimize(x.trajectory.p_world_m.data());
  }
  per_sample(state, r.size());
}

// The smoothed method's stages, in its order (reconstruct_smoothed.cpp).
void BM_smoothed_1_saturation(benchmark::State& state) {
  const ImuRecording& r = data().rec;
  for (auto _ : state) {
    auto s = detect_saturation(r);
    benchmark::DoNotOptimize(s.data());
  }
  per_sample(state, r.size());
}

void BM_smoothed_2_shoe_detector(benchmark::State& state) {
  const ImuRecording& r = data().rec;
  const auto sat = detect_saturation(r);
  for (auto _ : state) {
    ShoeResult s = detect_stationary(r, r.nominal_rate_hz, sat, SmoothedSettings{}.stationary);
    benchmark::DoNotOptimize(s.stationary.data());
  }
  per_sample(state, r.size());
}

void BM_smoothed_3_eskf_rts(benchmark::State& state) {
  const ImuRecording& r = data().rec;
  const SmoothedSettings settings;
  const auto sat = detect_saturation(r);
  const ShoeResult still = detect_stationary(r, r.nominal_rate_hz, sat, settings.stationary);
  const auto min_still = static_cast<std::size_t>(std::lround(settings.min_initial_still_s * r.nominal_rate_hz));
  const auto fallback = static_cast<std::size_t>(std::lround(settings.fallback_initial_s * r.nominal_rate_hz));
  const InitialAlignment al = initial_alignment(r, still.stationary, min_still, fallback);
  FullScale fs;
  fs.accel_mps2 = Vec3::Constant(1e9);
  fs.gyro_radps = Vec3::Constant(1e9);
  for (auto _ : state) {
    SmoothedTrack t = eskf_smooth(r, still.stationary, sat, fs, al, r.nominal_rate_hz, settings);
    benchmark::DoNotOptimize(t.trajectory.p_world_m.data());
  }
  per_sample(state, r.size());
}

void kicks_of(benchmark::State& state, const Reconstruction& x) {
  for (auto _ : state) {
    KickDetection k = detect_kicks(x, {});
    benchmark::DoNotOptimize(k.kicks.data());
  }
  per_sample(state, x.trajectory.size());
  state.counters["kicks"] = static_cast<double>(detect_kicks(x, {}).kicks.size());
}
void BM_kicks_on_paper(benchmark::State& state) { kicks_of(state, data().paper); }
void BM_kicks_on_smoothed(benchmark::State& state) { kicks_of(state, data().smoothed); }

void BM_write_analysis(benchmark::State& state) {
  const Data& d = data();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("kicktrack-speed-out-" + std::to_string(::getpid()));
  io::AnalysisResult res;
  res.method = "paper";
  res.sample_rate_hz = d.rec.nominal_rate_hz;
  res.recording = &d.rec;
  res.reconstruction = &d.paper;
  res.kicks = detect_kicks(d.paper, {}).kicks;
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    io::write_analysis(res, dir);
    state.PauseTiming();
    bytes = 0;
    for (const auto& f : std::filesystem::directory_iterator(dir)) bytes += f.file_size();
    state.ResumeTiming();
  }
  std::filesystem::remove_all(dir);
  per_sample(state, d.rec.size(), bytes);
}

}  // namespace

BENCHMARK(BM_read_xio_csv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_read_icm20649_hex)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_read_generic_csv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_attitude_coning)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_attitude_coning_per_step)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_attitude_paper_eq6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_method_paper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_method_smoothed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_smoothed_1_saturation)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_smoothed_2_shoe_detector)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_smoothed_3_eskf_rts)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_kicks_on_paper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_kicks_on_smoothed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_analysis)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  // Our own flags first, then Google Benchmark's.
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      g_length_s = 30.0;
    } else if (std::strncmp(argv[i], "--length-s=", 11) == 0) {
      g_length_s = std::atof(argv[i] + 11);
    } else {
      argv[out++] = argv[i];
    }
  }
  argc = out;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  data();  // build the data before timing starts
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
