// `kicktrack calibrate INPUT [reader options] [--model paper|full] --out FILE.json`
// finds the still poses of a calibration recording, fits the accelerometer
// model and the gyroscope bias (calib/calibration.hpp) and writes FILE.json
// atomically. Prints the poses, the parameters and the warnings.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/io/read.hpp"
#include "reader_options.hpp"

namespace kt::app {
namespace {

struct CalibrateOptions {
  std::string input;
  std::string out;
  std::string model = "full";
  std::string gyro_model = "full";
  io::ReadSettings read;
  double min_pose_s = 1.0;
  bool quiet = false;
};

std::string v3(const Vec3& v, double k, const char* f = "{:+.3f}") {
  return fmt::format("[{}, {}, {}]", fmt::format(fmt::runtime(f), v.x() * k), fmt::format(fmt::runtime(f), v.y() * k),
                     fmt::format(fmt::runtime(f), v.z() * k));
}

void print_summary(const calib::Calibration& c) {
  const double mg = 1e3 / c.gravity_mps2;
  std::printf("%s\n",
              fmt::format("{} still poses found, {} used ({} model)", c.poses_found, c.poses_used, c.model).c_str());
  std::printf(
      "  #   start_s    end_s  samples  mean accel (g)              mean gyro (deg/s)           resid mg  status\n");
  int i = 0;
  for (const calib::PoseReport& r : c.poses) {
    std::printf("%s\n", fmt::format("  {:<2} {:8.2f} {:8.2f} {:8d}  {:27} {:27} {:8.2f}  {}", i++, r.pose.start_s,
                                    r.pose.end_s, r.pose.count(), v3(r.pose.accel_mean_mps2, 1.0 / c.gravity_mps2),
                                    v3(r.pose.gyro_mean_radps, kRadToDeg), r.residual_after_mps2 * mg,
                                    r.used ? "used" : r.rejected)
                            .c_str());
  }
  std::printf("%s\n", fmt::format("accel bias (mg)         {} ± {}", v3(c.accel.bias_mps2, mg, "{:+.2f}"),
                                  v3(c.accel_bias_sigma_mps2, mg, "{:.2f}"))
                          .c_str());
  std::printf("%s\n", fmt::format("accel scale             {} ± {}", v3(c.accel.scale, 1.0, "{:.5f}"),
                                  v3(c.accel_scale_sigma, 1.0, "{:.5f}"))
                          .c_str());
  std::printf("%s\n", fmt::format("misalignment yx,zx,zy (deg) {} ± {}", v3(c.accel.misalignment, kRadToDeg, "{:+.3f}"),
                                  v3(c.accel_misalignment_sigma, kRadToDeg, "{:.3f}"))
                          .c_str());
  std::printf("%s\n", fmt::format("gyro bias (deg/s)       {} ± {}", v3(c.gyro_bias_radps, kRadToDeg, "{:+.3f}"),
                                  v3(c.gyro_bias_sigma_radps, kRadToDeg, "{:.3f}"))
                          .c_str());
  if (c.gyro_matrix_estimated) {
    const Mat3& M = c.gyro_matrix;
    std::printf(
        "%s\n",
        fmt::format("gyro matrix ({} turns)   [{:.5f} {:+.5f} {:+.5f}; {:+.5f} {:.5f} {:+.5f}; {:+.5f} {:+.5f} "
                    "{:.5f}], turn misfit {:.3f} -> {:.3f} deg RMS",
                    c.gyro_turns_used, M(0, 0), M(0, 1), M(0, 2), M(1, 0), M(1, 1), M(1, 2), M(2, 0), M(2, 1), M(2, 2),
                    c.gyro_residual_rms_before_rad * kRadToDeg, c.gyro_residual_rms_after_rad * kRadToDeg)
            .c_str());
  }
  std::printf("%s\n", fmt::format("residual RMS before {:.2f} mg, after {:.3f} mg (noise floor {:.3f} mg); coverage: "
                                  "min eigenvalue {:.3f} (1/3 ideal), {} octants, largest empty cap {:.0f} deg",
                                  c.residual_rms_before_mps2 * mg, c.residual_rms_after_mps2 * mg,
                                  c.residual_noise_floor_mps2 * mg, c.coverage.min_eigenvalue,
                                  c.coverage.octants_covered, c.coverage.largest_empty_cap_deg)
                          .c_str());
  for (const Warning& w : c.warnings) std::fprintf(stderr, "warning [%s]: %s\n", w.code.c_str(), w.message.c_str());
}

void run(const CalibrateOptions& o) {
  const calib::CalibrationSettings s = check_options([&] {
    o.read.validate();
    calib::CalibrationSettings cs;
    cs.model = calib::parse_accel_model(o.model);
    cs.gyro_model = calib::parse_gyro_model(o.gyro_model);
    cs.still.min_duration_s = o.min_pose_s;
    cs.validate();
    return cs;
  });
  std::error_code ec;
  if (std::filesystem::is_directory(o.out, ec))  // before the work, not after it
    throw OutputError(o.out, "is a folder; the calibration file to write (FILE.json) expected");
  const ImuRecording rec = io::read_recording(o.input, o.read);
  calib::Calibration c = calib::calibrate(rec, s);
  for (const Warning& w : rec.warnings) c.warnings.insert(c.warnings.begin(), w);
  calib::write_calibration(c, o.out);
  if (!o.quiet) print_summary(c);
  if (!o.quiet) std::printf("wrote %s\n", o.out.c_str());
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand(
      "calibrate", "Calibrate the accelerometer (bias, scale, misalignment) and gyroscope bias from still poses");
  cmd->add_option("INPUT", o->input, "Recording with the sensor held still in >= 9 (ideally 12-24) orientations")
      ->required();
  cmd->add_option("--out", o->out, "Calibration file to write (JSON)")->required();
  cmd->add_option("--model", o->model,
                  "paper: sphere model G = L(g + b) of Yu et al. 2022; full: bias, scale and misalignment "
                  "(Tedaldi et al. 2014)")
      ->check(CLI::IsMember({"paper", "full"}))
      ->capture_default_str();
  cmd->add_option("--gyro-model", o->gyro_model,
                  "bias: gyroscope bias only; full: also scale, misalignment and alignment to the accelerometer "
                  "from the turns between the poses")
      ->check(CLI::IsMember({"bias", "full"}))
      ->capture_default_str();
  cmd->add_option("--min-pose-s", o->min_pose_s, "Shortest still pose, s")
      ->check(positive_finite())
      ->capture_default_str();
  cmd->add_flag("--quiet", o->quiet, "Print nothing but warnings and errors");
  add_reader_options(cmd, o->read);
  cmd->callback([o] { run(*o); });
}

}  // namespace kt::app
