// `kicktrack validate`: compare an IMU analysis with two Tracker video views
// (docs/validation.md). A thin layer over kt::validate.
//
//   kicktrack validate --imu ANALYZE_DIR --side SIDE.txt --front FRONT.txt --out DIR
//   kicktrack validate --batch LIST.txt --out DIR
#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/io/atomic_dir.hpp"
#include "kicktrack/io/input_file.hpp"
#include "kicktrack/io/read_results.hpp"
#include "kicktrack/validate/validate_kick.hpp"
#include "kicktrack/validate/validation_output.hpp"

namespace kt::app {

namespace {

namespace fs = std::filesystem;
using namespace kt::validate;

struct ValidateOptions {
  std::string imu, side, front, out, batch;
  int kick = -1;
  std::string time_align = "speed-correlation";
  std::optional<double> time_offset_s;
  std::string origin = "rest";
  std::string fit_window = "start-to-peak";
  std::string side_axes = "+x,+z", front_axes = "+y,+z";
  std::string view_sync = "common-axis";
  double front_minus_side_s = 0.0;
  std::string side_track, front_track;
  double side_scale = 1.0, front_scale = 1.0;
  std::string delimiter = "auto", decimal = "auto";
  bool keep_going = false;
  TwoViewSettings views;
  ValidationSettings settings;
};

struct Job {
  KickInputs in;
  std::optional<std::size_t> kick;
};

void write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw OutputError(file.string(), "cannot write the file");
}

/// The side and front exports must be two files (the same file twice is one view).
void check_distinct_views(const std::string& side, const std::string& front) {
  std::error_code ec;
  if (side == front || fs::equivalent(side, front, ec))
    throw InputError({front, {}, {}}, "is also the side view; the front and side views must be two exports");
}

/// LIST.txt: one kick per line, `IMU_DIR SIDE FRONT [KICK|-] [LABEL]`, paths
/// relative to the list's folder, '#' starts a comment.
std::vector<Job> read_batch(const fs::path& list) {
  std::istringstream in(io::read_input_file(list.string()));
  std::vector<Job> jobs;
  const fs::path base = list.parent_path();
  const auto resolve = [&](const std::string& p) { return fs::path(p).is_absolute() ? p : (base / p).string(); };
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string s; fields >> s;) f.push_back(s);
    if (f.empty()) continue;
    if (f.size() < 3) throw InputError({list.string(), n, {}}, "expected 'IMU_DIR SIDE FRONT [KICK|-] [LABEL]'");
    Job j;
    j.in = {resolve(f[0]), resolve(f[1]), resolve(f[2]), ""};
    check_distinct_views(j.in.side_file, j.in.front_file);
    if (f.size() > 3 && f[3] != "-") {
      try {
        std::size_t used = 0;
        const int k = std::stoi(f[3], &used);
        if (used != f[3].size() || k < 1) throw std::invalid_argument(f[3]);
        j.kick = static_cast<std::size_t>(k - 1);  // kicks are numbered from 1, as in kicks.json
      } catch (const std::exception&) {
        throw InputError(
            {list.string(), n, {}},
            "expected a kick number (1, 2, ... as in kicks.json) or '-' in the 4th field, got '" + f[3] + "'");
      }
    }
    for (std::size_t k = 4; k < f.size(); ++k) j.in.label += (k > 4 ? " " : "") + f[k];
    if (j.in.label.empty()) j.in.label = fs::path(f[0]).filename().string() + (j.kick ? "#" + f[3] : "");
    jobs.push_back(j);
  }
  if (jobs.empty()) throw InputError({list.string(), {}, {}}, "the batch list names no kick");
  return jobs;
}

ValidationSettings settings_from(ValidateOptions& o) {
  static const std::map<std::string, TimeAlignment> align{{"speed-correlation", TimeAlignment::speed_correlation},
                                                          {"motion-start", TimeAlignment::motion_start},
                                                          {"fixed", TimeAlignment::fixed}};
  ValidationSettings s = o.settings;
  s.time_alignment = align.at(o.time_align);
  if (s.time_alignment == TimeAlignment::fixed && !o.time_offset_s)
    throw InputError({}, "--time-align fixed needs --time-offset-s (video time minus IMU time, s)");
  if (o.time_offset_s && s.time_alignment != TimeAlignment::fixed)
    throw InputError({}, "--time-offset-s applies to --time-align fixed only");
  s.fixed_offset_s = o.time_offset_s.value_or(0.0);
  s.origin = o.origin == "rest" ? OriginAlignment::rest_before_kick : OriginAlignment::least_squares;
  s.fit_window = o.fit_window == "whole-kick" ? FitWindow::whole_kick : FitWindow::start_to_peak;
  if (o.kick >= 1) s.kick_index = static_cast<std::size_t>(o.kick - 1);  // --kick counts from 1
  s.validate();
  return s;
}

KickValidation run_one(const Job& job, const ValidateOptions& o, const TwoViewSettings& views, ValidationSettings s) {
  TrackerReadSettings side_read, front_read;
  side_read.delimiter = front_read.delimiter = parse_delimiter(o.delimiter);
  const DecimalSeparator dec = o.decimal == "point"   ? DecimalSeparator::point
                               : o.decimal == "comma" ? DecimalSeparator::comma
                                                      : DecimalSeparator::automatic;
  side_read.decimal = front_read.decimal = dec;
  side_read.track = o.side_track;
  front_read.track = o.front_track;
  side_read.scale_to_m = o.side_scale;
  front_read.scale_to_m = o.front_scale;
  const TrackerTrack side = read_tracker_export(job.in.side_file, side_read);
  const TrackerTrack front = read_tracker_export(job.in.front_file, front_read);
  const io::AnalysisDir imu = io::read_analysis_dir(job.in.imu_dir);
  const VideoTrajectory video = merge_views(side, front, views);
  if (job.kick) s.kick_index = job.kick;
  return validate_kick(imu, video, s);
}

void print_summary(const KickValidation& k) {
  fmt::print("kick {} (IMU {:.3f}..{:.3f} s): video clock offset {:+.4f} s (speed r = {:.4f}), heading {:.1f} deg\n",
             k.kick_index + 1, k.kick_start_s, k.kick_end_s, k.time_offset_s, k.speed_correlation,
             k.space.heading_rad * 180.0 / 3.14159265358979);
  fmt::print("  views: front minus side {:+.4f} s, height RMS difference {:.4f} m\n", k.front_minus_side_s,
             k.common_axis_rms_difference_m);
  fmt::print("  path length     IMU {:.3f} m   video {:.3f} m\n", k.imu.path_length_m, k.video.path_length_m);
  fmt::print("  position RMSE   {:.4f} m (x {:.4f}, y {:.4f}, z {:.4f})\n", k.position_rmse_m,
             k.position_rmse_axis_m.x(), k.position_rmse_axis_m.y(), k.position_rmse_axis_m.z());
  fmt::print("  velocity RMSE   {:.4f} m/s (along the kick {:.4f} m/s)\n", k.velocity_rmse_mps,
             k.velocity_rmse_kick_direction_mps);
  fmt::print("  peak speed      IMU {:.3f} m/s   video {:.3f} m/s   error {:+.1f} %\n", k.imu.peak_speed_mps,
             k.video.peak_speed_mps, k.peak_speed_error_pct);
  fmt::print("  backswing       IMU {:.3f} m     video {:.3f} m     error {:+.1f} %\n", k.imu.backswing_height_m,
             k.video.backswing_height_m, k.backswing_height_error_pct);
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a)
    fmt::print("  Bland-Altman {}  bias {:+.4f} m, limits [{:+.4f}, {:+.4f}] m, {:.1f} % outside\n", axes[a],
               k.bland_altman[a].bias, k.bland_altman[a].loa_lower, k.bland_altman[a].loa_upper,
               k.bland_altman[a].outside_pct);
  for (const Warning& w : k.warnings) fmt::print("  warning: {}\n", w.message);
}

void run(ValidateOptions& o) {
  const bool batch = !o.batch.empty();
  TwoViewSettings views;
  const ValidationSettings s = check_options([&] {
    views = o.views;
    views.side = parse_view_mapping(o.side_axes);
    views.front = parse_view_mapping(o.front_axes);
    views.sync = o.view_sync == "fixed" ? ViewSync::fixed : ViewSync::common_axis;
    views.front_minus_side_s = o.front_minus_side_s;
    views.validate();
    if (!batch && (o.imu.empty() || o.side.empty() || o.front.empty()))
      throw InputError({}, "give --imu, --side and --front (or --batch LIST.txt)");
    return settings_from(o);
  });
  if (!batch) check_distinct_views(o.side, o.front);
  const std::pair<std::string, const char*> inputs_of[] = {
      {o.imu, "--imu"}, {o.side, "--side"}, {o.front, "--front"}, {o.batch, "--batch"}};
  for (const auto& [in, option] : inputs_of) check_not_inside(in, o.out, option);
  std::vector<Job> jobs = batch ? read_batch(o.batch) : std::vector<Job>{{{o.imu, o.side, o.front, ""}, {}}};
  std::vector<KickValidation> results;
  std::vector<KickInputs> inputs;
  std::vector<FailedKick> failed;
  for (const Job& j : jobs) {
    try {
      results.push_back(run_one(j, o, views, s));
      inputs.push_back(j.in);
    } catch (const InputError& e) {
      if (!batch || !o.keep_going) throw;
      failed.push_back({j.in, e.what()});
    }
  }
  if (results.empty())
    throw InputError({o.batch, {}, {}}, "no kick of the batch could be validated: " + failed.front().error);
  io::AtomicOutputDir out(o.out);
  if (!batch) {
    write_file(out.file("validation.json"), validation_json(results.front(), inputs.front()));
    write_file(out.file("aligned.csv"), aligned_csv(results.front()));
    out.commit();
    print_summary(results.front());
    fmt::print("wrote {}/validation.json and aligned.csv\n", o.out);
    return;
  }
  const SetSummary summary = summarize(results);
  const std::string table = table1_text(results, inputs, summary, failed);
  write_file(out.file("validation.json"), set_json(results, inputs, summary, failed));
  for (std::size_t i = 0; i < results.size(); ++i)
    write_file(out.file(fmt::format("aligned_{}.csv", i + 1)), aligned_csv(results[i]));
  write_file(out.file("table1.txt"), table);
  out.commit();
  fmt::print("{}", table);
  fmt::print("wrote {}/validation.json, table1.txt and aligned_1..{}.csv\n", o.out, results.size());
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  auto* cmd = app.add_subcommand("validate", "compare an IMU analysis with two Tracker video views (front and side)");
  cmd->add_option("--imu", o->imu, "analysis folder written by `kicktrack analyze`");
  cmd->add_option("--side", o->side, "Tracker export of the side view (image x forward, y up)");
  cmd->add_option("--front", o->front, "Tracker export of the front view (image x kicker's left, y up)");
  cmd->add_option("--out", o->out, "output folder (validation.json, aligned.csv)")->required();
  cmd->add_option("--batch", o->batch,
                  "list of kicks, one 'IMU_DIR SIDE FRONT [KICK|-] [LABEL]' per line; prints Table 1");
  cmd->add_flag("--keep-going", o->keep_going,
                "batch: list a kick that cannot be validated under \"failed\" and go on with the others");
  cmd->add_option("--kick", o->kick,
                  "kick of kicks.json to validate (its number, from 1; default: the best-matching one)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--time-align", o->time_align, "speed-correlation (default), motion-start (the paper's) or fixed")
      ->check(CLI::IsMember({"speed-correlation", "motion-start", "fixed"}));
  cmd->add_option("--time-offset-s", o->time_offset_s, "video time minus IMU time, for --time-align fixed");
  cmd->add_option("--motion-threshold-mps", o->settings.motion_threshold_mps,
                  "speed that starts the motion (motion-start)");
  cmd->add_option("--min-correlation", o->settings.min_correlation, "weakest accepted speed correlation");
  cmd->add_option("--origin", o->origin, "rest (align at the rest before the kick, default) or least-squares")
      ->check(CLI::IsMember({"rest", "least-squares"}));
  cmd->add_option("--fit-window", o->fit_window,
                  "samples the time offset and heading are fitted on: start-to-peak (the kick's start to "
                  "--fit-after-peak-s after its peak speed, default) or whole-kick")
      ->check(CLI::IsMember({"start-to-peak", "whole-kick"}));
  cmd->add_option("--fit-after-peak-s", o->settings.fit_after_peak_s, "end of the fit window after the peak speed (s)");
  cmd->add_option("--rest-window-s", o->settings.rest_window_s, "rest before the kick used for the origin");
  cmd->add_option("--cutoff-hz", o->settings.video_cutoff_hz, "low-pass cutoff of the video positions (Hz)");
  cmd->add_option("--side-axes", o->side_axes, "world axes of the side view's image x,y (default +x,+z)");
  cmd->add_option("--front-axes", o->front_axes, "world axes of the front view's image x,y (default +y,+z)");
  cmd->add_option("--view-sync", o->view_sync, "common-axis (correlate the height, default) or fixed")
      ->check(CLI::IsMember({"common-axis", "fixed"}));
  cmd->add_option("--front-minus-side-s", o->front_minus_side_s, "front clock minus side clock, for --view-sync fixed");
  cmd->add_option("--max-height-rms-m", o->views.max_common_axis_rms_m, "views disagreeing more on the height: error");
  cmd->add_option("--max-gap-s", o->views.max_gap_s, "longest run of unmarked frames bridged by interpolation");
  cmd->add_option("--side-track", o->side_track, "track name in a multi-track side export");
  cmd->add_option("--front-track", o->front_track, "track name in a multi-track front export");
  cmd->add_option("--side-scale", o->side_scale, "multiplies the side view's values to give metres");
  cmd->add_option("--front-scale", o->front_scale, "multiplies the front view's values to give metres");
  cmd->add_option("--delimiter", o->delimiter, "auto, tab, comma, space or semicolon")
      ->check(CLI::IsMember({"auto", "tab", "comma", "space", "semicolon"}));
  cmd->add_option("--decimal", o->decimal, "auto, point or comma")->check(CLI::IsMember({"auto", "point", "comma"}));
  cmd->callback([o] { run(*o); });
}

}  // namespace kt::app
