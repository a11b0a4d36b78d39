#include "kicktrack/report/validation_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/input_file.hpp"
#include "kicktrack/io/json_text.hpp"

namespace kt::report {
namespace fs = std::filesystem;
namespace {

ValidationMetrics metrics_of(const nlohmann::json& j) {
  ValidationMetrics m;
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.value().is_number()) m.numbers[it.key()] = it.value().get<double>();
  if (j.contains("bland_altman") && j["bland_altman"].is_object()) {
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      const auto& ba = j["bland_altman"];
      if (!ba.contains(axes[a]) || !ba[axes[a]].is_object()) continue;
      const auto& e = ba[axes[a]];
      auto get = [&](const char* k) -> std::optional<double> {
        if (e.contains(k) && e[k].is_number()) return e[k].get<double>();
        return std::nullopt;
      };
      if (!get("bias_m") || !get("loa_lower_m") || !get("loa_upper_m")) continue;
      m.bland_altman[a] = BlandAltmanAxis{*get("bias_m"), *get("loa_lower_m"), *get("loa_upper_m"), get("outside_pct")};
    }
  }
  if (j.contains("warnings") && j["warnings"].is_array())
    for (const auto& w : j["warnings"])
      if (w.is_object() && w.contains("message") && w["message"].is_string())
        m.warnings.push_back(w["message"].get<std::string>());
  return m;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// Source (0 imu, 1 video, -1 none), quantity (0 position, 1 velocity), axis of a column.
struct ColumnRole {
  int source = -1, quantity = -1, axis = -1;
};

ColumnRole role_of(const std::string& name) {
  ColumnRole r;
  for (const auto& tok : split(lower(name), '_')) {
    if (tok == "imu") r.source = 0;
    if (tok == "video" || tok == "cam" || tok == "camera" || tok == "tracker" || tok == "ref") r.source = 1;
    if (tok.size() == 1 && tok[0] >= 'x' && tok[0] <= 'z') r.quantity = 0, r.axis = tok[0] - 'x';
    if (tok.size() == 2 && tok[0] == 'v' && tok[1] >= 'x' && tok[1] <= 'z') r.quantity = 1, r.axis = tok[1] - 'x';
  }
  return r;
}

std::string read_text(const fs::path& file) { return io::read_input_file(file.string()); }

bool looks_aligned(const fs::path& file) {
  std::ifstream in(file);
  std::string header;
  if (!std::getline(in, header)) return false;
  int found = 0;
  for (const auto& c : split(header, ',')) {
    const ColumnRole r = role_of(c);
    if (r.source >= 0 && r.quantity == 0) ++found;
  }
  return found >= 6;
}

}  // namespace

std::optional<double> ValidationMetrics::number(const std::string& key) const {
  auto it = numbers.find(key);
  if (it == numbers.end()) return std::nullopt;
  return it->second;
}

ValidationData parse_validation_json(const std::string& text, const std::string& source) {
  const nlohmann::json j = io::parse_json_text(text, source);
  if (!j.is_object()) throw InputError({source, {}, {}}, "expected a JSON object at the top level");
  ValidationData v;
  v.overall = j.contains("summary") && j["summary"].is_object() ? metrics_of(j["summary"]) : metrics_of(j);
  if (j.contains("kicks") && j["kicks"].is_array())
    for (const auto& k : j["kicks"]) {
      if (!k.is_object()) continue;
      std::size_t index = v.per_kick.size();
      if (k.contains("kick") && k["kick"].is_number_integer() && k["kick"].get<long>() >= 1)
        index = static_cast<std::size_t>(k["kick"].get<long>() - 1);
      else if (k.contains("kick_index") && k["kick_index"].is_number_integer() && k["kick_index"].get<long>() >= 0)
        index = static_cast<std::size_t>(k["kick_index"].get<long>());
      v.per_kick.push_back(metrics_of(k));
      v.per_kick_index.push_back(index);
    }
  else if (j.contains("kick") && j["kick"].is_number_integer() && j["kick"].get<long>() >= 1) {
    v.per_kick.push_back(v.overall);  // one kick's validation: about that kick
    v.per_kick_index.push_back(static_cast<std::size_t>(j["kick"].get<long>() - 1));
  }
  return v;
}

AlignedSamples read_aligned_samples_csv(const fs::path& file) {
  const std::string text = read_text(file);
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError({file.string(), 1, {}}, "expected a header line");
  const auto names = split(line, ',');
  int t_col = -1, kick_col = -1;
  int cols[2][2][3];
  for (auto& a : cols)
    for (auto& b : a)
      for (int& c : b) c = -1;
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::string n = lower(names[c]);
    if (t_col < 0 && (n == "t_s" || n == "t_imu_s" || n == "time_s" || n == "t")) t_col = static_cast<int>(c);
    if (n == "kick" || n == "kick_index") kick_col = static_cast<int>(c);
    const ColumnRole r = role_of(names[c]);
    if (r.source >= 0 && r.quantity >= 0 && cols[r.source][r.quantity][r.axis] < 0)
      cols[r.source][r.quantity][r.axis] = static_cast<int>(c);
  }
  for (int s = 0; s < 2; ++s)
    for (int a = 0; a < 3; ++a)
      if (cols[s][0][a] < 0)
        throw InputError({file.string(), 1, {}},
                         "expected position columns for imu and video on x, y and z (e.g. imu_x_m, video_x_m)");
  if (t_col < 0) throw InputError({file.string(), 1, {}}, "expected a time column t_s");
  bool has_v = true;
  for (int s = 0; s < 2; ++s)
    for (int a = 0; a < 3; ++a) has_v = has_v && cols[s][1][a] >= 0;

  AlignedSamples out;
  out.source = file.string();
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const auto cells = split(line, ',');
    if (cells.size() < names.size())
      throw InputError({file.string(), line_no, {}}, "expected " + std::to_string(names.size()) + " columns");
    auto value = [&](int c) {
      const std::string& s = cells[static_cast<std::size_t>(c)];
      if (s.empty() || lower(s) == "nan") return std::nan("");
      try {
        std::size_t used = 0;
        const double v = std::stod(s, &used);
        if (used != s.size()) throw std::invalid_argument(s);
        return v;
      } catch (const std::exception&) {
        throw InputError({file.string(), line_no, {}},
                         "expected a number in column " + names[static_cast<std::size_t>(c)] + ", got '" + s + "'");
      }
    };
    out.t_s.push_back(value(t_col));
    Vec3 p[2], v[2];
    for (int s = 0; s < 2; ++s)
      for (int a = 0; a < 3; ++a) {
        p[s][a] = value(cols[s][0][a]);
        v[s][a] = has_v ? value(cols[s][1][a]) : 0.0;
      }
    out.p_imu_m.push_back(p[0]);
    out.p_video_m.push_back(p[1]);
    if (has_v) {
      out.v_imu_mps.push_back(v[0]);
      out.v_video_mps.push_back(v[1]);
    }
    if (kick_col >= 0) out.kick.push_back(static_cast<int>(value(kick_col)));
  }
  return out;
}

const ValidationMetrics* ValidationData::for_kick(std::size_t k) const {
  for (std::size_t i = 0; i < per_kick.size() && i < per_kick_index.size(); ++i)
    if (per_kick_index[i] == k) return &per_kick[i];
  return nullptr;
}

namespace {

/// A batch's aligned_1.csv ... aligned_<N>.csv, each row tagged with its entry's kick.
bool read_batch_samples(const fs::path& dir, ValidationData& v) {
  if (v.per_kick.empty() || !fs::exists(dir / "aligned_1.csv")) return false;
  for (std::size_t i = 0; i < v.per_kick.size(); ++i) {
    const fs::path csv = dir / ("aligned_" + std::to_string(i + 1) + ".csv");
    if (!fs::exists(csv)) {
      v.notes.push_back("no " + csv.string() + ": kick " + std::to_string(v.per_kick_index[i] + 1) +
                        " is drawn without video");
      continue;
    }
    AlignedSamples part = read_aligned_samples_csv(csv);
    AlignedSamples& all = v.samples;
    if (all.source.empty()) all.source = (dir / "aligned_<N>.csv").string();
    const bool with_velocity = part.v_imu_mps.size() == part.size() && part.v_video_mps.size() == part.size();
    if (i > 0 && with_velocity != (all.v_imu_mps.size() == all.size())) {
      v.notes.push_back(csv.string() + " has other columns than aligned_1.csv: not drawn");
      continue;
    }
    for (std::size_t r = 0; r < part.size(); ++r) {
      all.t_s.push_back(part.t_s[r]);
      all.p_imu_m.push_back(part.p_imu_m[r]);
      all.p_video_m.push_back(part.p_video_m[r]);
      if (with_velocity) {
        all.v_imu_mps.push_back(part.v_imu_mps[r]);
        all.v_video_mps.push_back(part.v_video_mps[r]);
      }
      all.kick.push_back(static_cast<int>(v.per_kick_index[i]));
    }
  }
  return true;
}

}  // namespace

ValidationData read_validation_dir(const fs::path& dir) {
  const fs::path json = dir / "validation.json";
  if (!fs::exists(json))
    throw InputError({json.string(), {}, {}}, "expected validation.json (written by kicktrack validate)");
  ValidationData v = parse_validation_json(read_text(json), json.string());
  v.dir = dir;
  if (read_batch_samples(dir, v)) return v;
  fs::path csv;
  for (const char* name : {"aligned_samples.csv", "aligned.csv"})
    if (fs::exists(dir / name)) {
      csv = dir / name;
      break;
    }
  if (csv.empty()) {
    std::vector<fs::path> candidates;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() == ".csv" && looks_aligned(e.path()))
        candidates.push_back(e.path());
    std::sort(candidates.begin(), candidates.end());
    if (!candidates.empty()) csv = candidates.front();
  }
  if (csv.empty())
    v.notes.push_back("no aligned-samples CSV in " + dir.string() + ": overlays and Bland-Altman points not drawn");
  else v.samples = read_aligned_samples_csv(csv);
  return v;
}

BlandAltmanAxis bland_altman(const std::vector<double>& imu, const std::vector<double>& video) {
  std::vector<double> d;
  for (std::size_t i = 0; i < std::min(imu.size(), video.size()); ++i)
    if (std::isfinite(imu[i]) && std::isfinite(video[i])) d.push_back(imu[i] - video[i]);
  BlandAltmanAxis b;
  if (d.empty()) return b;
  double sum = 0.0;
  for (double x : d) sum += x;
  b.bias_m = sum / static_cast<double>(d.size());
  double ss = 0.0;
  for (double x : d) ss += (x - b.bias_m) * (x - b.bias_m);
  const double sd = d.size() > 1 ? std::sqrt(ss / static_cast<double>(d.size() - 1)) : 0.0;
  b.loa_lower_m = b.bias_m - 1.96 * sd;
  b.loa_upper_m = b.bias_m + 1.96 * sd;
  std::size_t outside = 0;
  for (double x : d) outside += (x < b.loa_lower_m || x > b.loa_upper_m);
  b.outside_pct = 100.0 * static_cast<double>(outside) / static_cast<double>(d.size());
  return b;
}

}  // namespace kt::report
