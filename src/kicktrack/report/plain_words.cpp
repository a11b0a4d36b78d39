#include "kicktrack/report/plain_words.hpp"

#include <fmt/format.h>

#include <regex>
#include <set>

#include "kicktrack/kick/session_info.hpp"

namespace kt::report {
namespace {

std::string reworded(const Warning& w) {
  if (w.code == "noise_model_inflated") {
    std::smatch m;
    const std::string factor =
        std::regex_search(w.message, m, std::regex(R"(off by ([0-9.]+)x)")) ? m[1].str() + " times" : "more than";
    return fmt::format(
        "the foot's speed did not come back to zero at rest as cleanly as the sensor's noise explains "
        "({} the expected error): the numbers are less certain than usual and their ± values were "
        "widened to match; strap the sensor firmly and calibrate it (kicktrack calibrate)",
        factor);
  }
  if (w.code == "no_initial_still")
    return "the recording does not begin with the foot still: the sensor's offsets could not be measured and the "
           "numbers are less accurate; next time keep the foot still for 2 s after starting the recording";
  if (w.code == "no_still_phase")
    return "the foot never stood still in this recording: its path cannot be corrected and drifts; record with the "
           "foot at rest before and after each kick";
  if (w.code == "saturation") {
    std::smatch m;
    static const std::regex recording(R"(^(\d+) samples saturated \(([^)]*)\))");
    static const std::regex kick(R"(^kick at [0-9.]+ s: (\d+) samples are saturated)");
    const std::string advice =
        "for full-power kicks use a sensor with a larger range or a high-g accelerometer (docs/clipping-and-timing.md)";
    if (std::regex_search(w.message, m, recording))
      return fmt::format(
          "{} samples reached the sensor's full scale ({}): the sensor could not measure the whole "
          "swing there, those values were rebuilt from their neighbours and the numbers near them are "
          "less certain; {}",
          m[1].str(), m[2].str(), advice);
    if (std::regex_search(w.message, m, kick))
      return fmt::format("{} samples reached the sensor's full scale: the peak speed is less certain; {}", m[1].str(),
                         advice);
  }
  return w.message;
}

}  // namespace

std::optional<std::size_t> kick_at(const std::vector<KickMetrics>& kicks, double time_s) {
  for (std::size_t k = 0; k < kicks.size(); ++k)
    if (time_s >= kicks[k].start_s && time_s <= kicks[k].end_s) return k;
  return std::nullopt;
}

std::string plain_warning(const Warning& w, const std::vector<KickMetrics>& kicks, double t0_s) {
  std::string text = reworded(w);
  const bool names_kick = text.rfind("kick ", 0) == 0 && text.rfind("kick at ", 0) != 0;
  if (!names_kick && w.time_s)
    if (const auto k = kick_at(kicks, *w.time_s))
      text = fmt::format("kick {} (at {}): {}", *k + 1, elapsed_text(kicks[*k].start_s - t0_s), text);
  return text;
}

std::vector<std::string> plain_warnings(const std::vector<Warning>& warnings, const std::vector<KickMetrics>& kicks,
                                        double t0_s) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const Warning& w : warnings) {
    std::string t = plain_warning(w, kicks, t0_s);
    if (seen.insert(t).second) out.push_back(std::move(t));
  }
  return out;
}

}  // namespace kt::report
