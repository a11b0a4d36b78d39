// kicktrack.simulate(): the simulator of `kicktrack simulate` (sim/simulate.hpp)
// in memory: the recording and its truth, with the GIL released.
#include <memory>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "kicktrack/sim/write_simulation.hpp"
#include "objects.hpp"
#include "options.hpp"

namespace kt::python {

namespace {

/// The scenario's settings with the command line's overrides (app/cmd_simulate.cpp).
sim::SimulationSettings simulation_settings(const std::string& scenario, Keywords& kw) {
  if (scenario == "calibration")
    throw InputError({},
                     "the calibration scenario is not available here; use `kicktrack simulate --scenario "
                     "calibration` and kicktrack.calibrate on its recording");
  sim::SimulationSettings s = sim::scenario_settings(scenario);
  if (auto v = kw.number("rate_hz")) s.sensor.rate_hz = *v;
  if (auto v = kw.integer("accel_range_g")) s.sensor.accel_range_g = *v;
  if (auto v = kw.integer("gyro_range_dps")) s.sensor.gyro_range_dps = *v;
  if (auto v = kw.number("impact")) s.motion.kick.impact_probability = *v;
  if (auto v = kw.number("lowpass_group_delay_s")) s.sensor.lowpass_group_delay_s = *v;
  if (auto v = kw.number("high_g_range_g")) {
    s.high_g.enabled = true;
    s.high_g.lsb_g *= *v / s.high_g.range_g;  // the ADXL375's resolution relative to its range
    s.high_g.range_g = *v;
  }
  s.sensor.ideal = kw.flag("ideal").value_or(false);
  s.validate();
  return s;
}

py::tuple simulate_call(std::uint64_t seed, const std::string& scenario, py::kwargs kwargs) {
  Keywords kw(kwargs);
  const sim::SimulationSettings settings = simulation_settings(scenario, kw);
  kw.finish("simulate", {"rate_hz", "accel_range_g", "gyro_range_dps", "impact", "lowpass_group_delay_s",
                         "high_g_range_g", "ideal"});
  auto recording = std::make_shared<PyRecording>();
  std::shared_ptr<PyResult> truth;
  {
    py::gil_scoped_release unlocked;
    sim::Simulation s = sim::simulate(seed, settings);
    recording->rec = s.recording;
    if (!s.high_g_accel_mps2.empty()) {  // the channel of recording.highg.csv
      recording->rec.high_g_accel_mps2 = s.high_g_accel_mps2;
      recording->rec.high_g_full_scale_mps2 = settings.high_g.range_g * kStandardGravity_mps2;
    }
    Analysis a;
    a.recording = s.recording;
    a.reconstruction = s.truth;
    for (const sim::TrueKick& k : s.kicks) a.kicks.push_back(k.metrics);
    truth = std::make_shared<PyResult>(make_result(std::move(a), "world"));
    truth->json = sim::truth_json(s);
  }
  return py::make_tuple(recording, truth);
}

}  // namespace

void bind_simulate(py::module_& m) {
  m.def("simulate", &simulate_call, py::arg("seed"), py::arg("scenario") = "paper",
        R"(Simulates kicks with ground truth, as `kicktrack simulate --seed SEED --scenario NAME` (docs/simulator.md).

scenario: 'paper' (default), 'hard', 'fast-rate', 'any-mount', 'session', 'runup',
'training'. Keywords as the command line's: rate_hz, accel_range_g (4, 8, 16,
30), gyro_range_dps (500, 1000, 2000, 4000), impact (0..1), lowpass_group_delay_s,
high_g_range_g, ideal. The same seed and options give the same recording.

Returns (recording, truth): a kicktrack.Recording (what recording.xio.csv holds,
in SI units; with high_g_range_g also the high-g channel of recording.highg.csv)
and a kicktrack.Result with method 'truth': the true trajectory at
every recorded sample (truth.csv), the true kicks with the columns of kicks.json,
and truth.kicks_json() the text of truth.json.)");
}

}  // namespace kt::python
