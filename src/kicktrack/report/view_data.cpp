#include "kicktrack/report/view_data.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "kicktrack/report/kick_figures.hpp"

namespace kt::report {
namespace {

std::size_t index_at(const std::vector<double>& t, double time_s) {
  auto it = std::lower_bound(t.begin(), t.end(), time_s);
  if (it == t.end()) return t.empty() ? 0 : t.size() - 1;
  return static_cast<std::size_t>(it - t.begin());
}

void put(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  std::string s = fmt::format("{:.4f}", v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  out += s;
}

}  // namespace

std::string kick_view_json(const io::AnalysisDir& a, const ValidationData* v, const ReportSettings& s, std::size_t k) {
  const auto& tr = a.trajectory;
  std::string out;
  {
    const auto& m = a.kicks[k];
    const std::size_t i0 = index_at(tr.t_s, m.start_s), i1 = std::max(index_at(tr.t_s, m.end_s), i0);
    const std::size_t ip = std::clamp(index_at(tr.t_s, m.peak_speed_time_s), i0, i1);
    const std::size_t ib = std::clamp(index_at(tr.t_s, m.backswing_top_time_s), i0, i1);
    const std::size_t n = i1 - i0 + 1;
    const std::size_t stride =
        (n + static_cast<std::size_t>(s.view_max_points) - 1) / static_cast<std::size_t>(s.view_max_points);
    std::vector<std::size_t> idx;
    for (std::size_t i = i0; i <= i1; ++i)
      if ((i - i0) % stride == 0 || i == i1 || i == ip || i == ib) idx.push_back(i);
    const auto pos = [&](std::size_t i) {
      return static_cast<std::size_t>(std::find(idx.begin(), idx.end(), i) - idx.begin());
    };
    out += fmt::format("{{\"id\":\"kick{}\",\"peak\":{},\"top\":{},\"dir\":[", k + 1, pos(ip), pos(ib));
    put(out, m.kick_direction_world.x());
    out += ',';
    put(out, m.kick_direction_world.y());
    out += "],\"t\":[";
    for (std::size_t j = 0; j < idx.size(); ++j) {
      if (j) out += ',';
      put(out, tr.t_s[idx[j]]);
    }
    out += "],\"p\":[";
    for (std::size_t j = 0; j < idx.size(); ++j)
      for (int c = 0; c < 3; ++c) {
        if (j || c) out += ',';
        put(out, tr.p_world_m[idx[j]][c]);
      }
    out += "],\"q\":[";
    if (tr.q_world_sensor.size() == tr.size())
      for (std::size_t j = 0; j < idx.size(); ++j) {
        const Quat q = tr.q_world_sensor[idx[j]].normalized();
        const double c4[4] = {q.w(), q.x(), q.y(), q.z()};
        for (int c = 0; c < 4; ++c) {
          if (j || c) out += ',';
          put(out, c4[c]);
        }
      }
    out += "],\"speed\":[";
    for (std::size_t j = 0; j < idx.size(); ++j) {
      if (j) out += ',';
      put(out, tr.v_world_mps[idx[j]].norm());
    }
    out += "],\"video\":";
    std::vector<std::size_t> rows;
    if (v && v->samples.size() > 0) {
      ReportSettings inside = s;
      inside.margin_s = 0.0;
      rows = validation_rows(a, k, v->samples, inside);
    }
    if (rows.empty()) {
      out += "null,\"vt\":null";
    } else {
      out += '[';
      const std::size_t vs =
          (rows.size() + static_cast<std::size_t>(s.view_max_points) - 1) / static_cast<std::size_t>(s.view_max_points);
      bool first = true;
      for (std::size_t j = 0; j < rows.size(); j += vs)
        for (int c = 0; c < 3; ++c) {
          if (!first) out += ',';
          first = false;
          put(out, v->samples.video_overlay()[rows[j]][c]);
        }
      out += "],\"vt\":[";
      for (std::size_t j = 0; j < rows.size(); j += vs) {
        if (j) out += ',';
        put(out, v->samples.t_s[rows[j]]);
      }
      out += ']';
    }
    out += '}';
  }
  return out;
}

std::string view_data_json(const io::AnalysisDir& a, const ValidationData* v, const ReportSettings& s,
                           std::size_t kicks) {
  std::string out = "{\"kicks\":[";
  for (std::size_t k = 0; k < std::min(kicks, a.kicks.size()); ++k) {
    if (k) out += ',';
    out += kick_view_json(a, v, s, k);
  }
  return out + "]}";
}

}  // namespace kt::report
