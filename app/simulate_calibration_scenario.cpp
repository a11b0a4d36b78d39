#include "simulate_calibration_scenario.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "kicktrack/calib/simulate_calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/sim/simulate.hpp"

namespace kt::app {

void simulate_calibration_scenario(const CalibrationScenarioOptions& o) {
  if (o.count < 1) throw InputError({}, "--count must be >= 1");
  for (int i = 0; i < o.count; ++i) {
    const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(i);
    // The sensor of kick-<seed>: the kick simulation draws its errors.
    sim::SimulationSettings kick = sim::scenario_settings("paper");
    if (o.rate_hz) kick.sensor.rate_hz = *o.rate_hz;
    if (o.accel_range_g) kick.sensor.accel_range_g = *o.accel_range_g;
    if (o.gyro_range_dps) kick.sensor.gyro_range_dps = *o.gyro_range_dps;
    kick.sensor.ideal = o.ideal;
    kick.validate();
    const sim::SensorErrors errors = sim::simulate(seed, kick).errors;
    const calib::CalibrationSimSettings s = calib::calibration_settings_for(kick.sensor, errors, seed);
    const calib::SimulatedCalibration cal = calib::simulate_calibration(s);
    const std::filesystem::path dir = std::filesystem::path(o.out_dir) / fmt::format("calibration-{}", s.seed);
    calib::write_calibration_simulation(cal, s, dir);
    if (!o.quiet) {
      const double mg = 1e3 / kStandardGravity_mps2;
      const Vec3& b = cal.errors.accel_bias_mps2;
      std::printf("%s\n",
                  fmt::format("{}: calibration ({} samples at {:g} Hz, {} poses); accel bias [{:+.1f}, {:+.1f}, "
                              "{:+.1f}] mg",
                              dir.string(), cal.recording.size(), s.rate_hz, cal.pose_start_s.size(), b.x() * mg,
                              b.y() * mg, b.z() * mg)
                      .c_str());
    }
  }
}

}  // namespace kt::app
