#include "kicktrack/io/read_results.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/input_file.hpp"
#include "kicktrack/io/json_text.hpp"

namespace kt::io {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

std::string slurp(const fs::path& file) { return read_input_file(file.string()); }

/// A numeric CSV with one header line; returns rows of exactly `columns` values
/// (more columns allowed when allow_extra).
std::vector<std::vector<double>> read_numeric_csv(const fs::path& file, std::size_t columns, bool allow_extra,
                                                  const std::string& expected_header_prefix) {
  const std::string text = slurp(file);
  std::vector<std::vector<double>> rows;
  std::size_t pos = 0, line = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    std::string_view l(text.data() + pos, eol - pos);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    pos = eol + 1;
    ++line;
    if (line == 1) {
      if (l.substr(0, expected_header_prefix.size()) != expected_header_prefix)
        throw InputError({file.string(), line, {}}, "expected the header '" + expected_header_prefix + "...'");
      continue;
    }
    if (l.empty()) continue;
    std::vector<double> row;
    std::size_t i = 0;
    while (i <= l.size()) {
      std::size_t j = l.find(',', i);
      if (j == std::string_view::npos) j = l.size();
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(l.data() + i, l.data() + j, v);
      if (ec != std::errc() || ptr != l.data() + j || !std::isfinite(v))
        throw InputError({file.string(), line, {}},
                         "field " + std::to_string(row.size() + 1) + " is not a finite number");
      row.push_back(v);
      i = j + 1;
    }
    if (row.size() < columns || (!allow_extra && row.size() != columns))
      throw InputError({file.string(), line, {}},
                       "expected " + std::to_string(columns) + " columns, found " + std::to_string(row.size()));
    rows.push_back(std::move(row));
  }
  return rows;
}

Vec3 vec3(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) throw InputError({where, {}, {}}, "expected an [x, y, z] array");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

double number_or(const json& j, const char* key, double fallback) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}

std::size_t index_at(const std::vector<double>& t, double time_s) {
  auto it = std::lower_bound(t.begin(), t.end(), time_s - 1e-7);
  if (it == t.end()) return t.empty() ? 0 : t.size() - 1;
  return static_cast<std::size_t>(it - t.begin());
}

}  // namespace

AnalysisDir parse_kicks_json(const std::string& text, const std::string& source) {
  AnalysisDir a;
  const json j = parse_json_text(text, source);
  try {
    a.method = j.at("method").get<std::string>();
    a.sample_rate_hz = j.at("sample_rate_hz").get<double>();
    a.frame = j.value("frame", std::string("world"));
    auto text = [&](const char* key) {
      return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
    };
    a.session.player = text("player");
    a.session.foot = text("foot");
    a.session.session_date = text("session_date");
    a.source = text("source");
    a.duration_s = number_or(j, "duration_s", 0.0);
    for (const json& w : j.at("warnings")) {
      Warning wr{w.value("code", std::string()), w.value("message", std::string()), std::nullopt};
      if (w.contains("time_s") && w["time_s"].is_number()) wr.time_s = w["time_s"].get<double>();
      a.warnings.push_back(wr);
    }
    for (const json& k : j.at("kicks")) {
      KickMetrics m;
      m.start_s = k.at("start_s").get<double>();
      m.end_s = k.at("end_s").get<double>();
      m.peak_speed_mps = k.at("peak_speed_mps").get<double>();
      m.peak_speed_time_s = k.at("peak_speed_time_s").get<double>();
      m.peak_speed_position_m = vec3(k.at("peak_speed_position_m"), source);
      m.backswing_height_m = k.at("backswing_height_m").get<double>();
      m.backswing_top_time_s = k.at("backswing_top_time_s").get<double>();
      m.backswing_top_position_m = vec3(k.at("backswing_top_position_m"), source);
      m.path_length_m = k.at("path_length_m").get<double>();
      m.saturated_samples = static_cast<std::size_t>(number_or(k, "saturated_samples", 0.0));
      if (k.contains("peak_speed_sigma_mps") && k["peak_speed_sigma_mps"].is_number())
        m.peak_speed_sigma_mps = k["peak_speed_sigma_mps"].get<double>();
      if (k.contains("backswing_height_sigma_m") && k["backswing_height_sigma_m"].is_number())
        m.backswing_height_sigma_m = k["backswing_height_sigma_m"].get<double>();
      if (k.contains("kick_direction_world")) m.kick_direction_world = vec3(k["kick_direction_world"], source);
      a.kicks.push_back(m);
      KickPlausibility p;
      if (k.contains("flags") && k["flags"].is_array())
        for (const json& f : k["flags"]) p.flags.push_back(f.get<std::string>());
      if (k.contains("rest_tilt_change_deg") && k["rest_tilt_change_deg"].is_number())
        p.rest_tilt_change_deg = k["rest_tilt_change_deg"].get<double>();
      a.plausibility.push_back(std::move(p));
    }
  } catch (const json::exception& e) {
    throw InputError({source, {}, {}}, "not a kicks.json: " + json_error_text(e));
  }
  return a;
}

Trajectory read_trajectory_csv(const fs::path& file) {
  Trajectory tr;
  for (const auto& r : read_numeric_csv(file, 7, true, "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps")) {
    tr.t_s.push_back(r[0]);
    tr.p_world_m.emplace_back(r[1], r[2], r[3]);
    tr.v_world_mps.emplace_back(r[4], r[5], r[6]);
  }
  return tr;
}

AnalysisDir read_analysis_dir(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw InputError({dir.string(), {}, {}}, "expected an analysis folder written by `kicktrack analyze`");
  AnalysisDir a = parse_kicks_json(slurp(dir / "kicks.json"), (dir / "kicks.json").string());
  a.dir = dir;
  a.trajectory = read_trajectory_csv(dir / "trajectory.csv");
  if (fs::exists(dir / "attitude.csv")) {
    const auto rows = read_numeric_csv(dir / "attitude.csv", 5, false, "t_s,qw,qx,qy,qz");
    if (rows.size() != a.trajectory.size())
      throw InputError({(dir / "attitude.csv").string(), {}, {}}, "expected one row per trajectory row");
    for (const auto& r : rows) a.trajectory.q_world_sensor.push_back(Quat(r[1], r[2], r[3], r[4]).normalized());
  }
  if (fs::exists(dir / "signals.csv")) {
    const auto rows = read_numeric_csv(dir / "signals.csv", 9, true, "t_s,ax_mps2");
    for (const auto& r : rows) {
      a.signals.t_s.push_back(r[0]);
      a.signals.accel_mps2.emplace_back(r[1], r[2], r[3]);
      a.signals.gyro_radps.emplace_back(r[4], r[5], r[6]);
      a.stationary.push_back(static_cast<std::uint8_t>(r[7]));
      a.saturated.push_back(static_cast<std::uint8_t>(r[8]));
    }
    a.signals.nominal_rate_hz = a.sample_rate_hz;
    a.signals.source = (dir / "signals.csv").string();
  }
  for (KickMetrics& m : a.kicks) {
    m.start_index = index_at(a.trajectory.t_s, m.start_s);
    m.end_index = index_at(a.trajectory.t_s, m.end_s);
    m.peak_index = index_at(a.trajectory.t_s, m.peak_speed_time_s);
    m.backswing_top_index = index_at(a.trajectory.t_s, m.backswing_top_time_s);
  }
  return a;
}

}  // namespace kt::io
