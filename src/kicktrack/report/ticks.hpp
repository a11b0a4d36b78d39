#pragma once
// Axis ticks and their labels: "nice" steps of 1, 2 or 5 times a power of ten (Heckbert, "Nice
// numbers for graph labels", Graphics Gems, 1990), time steps, and an axis's labellings in other units.
#include <string>
#include <vector>

namespace kt::report {

struct Range {
  double min = 0.0, max = 1.0;
  double span() const { return max - min; }
};

struct Ticks {
  std::vector<double> values;  ///< inside [range.min, range.max], ascending
  double step = 1.0;
};

/// Expands a degenerate or empty range (min >= max, NaN) to a usable one.
Range usable_range(Range r);

/// Widens r by `fraction` of its span on both sides.
Range padded(Range r, double fraction);

/// About `target_count` ticks with a 1-2-5 step, covering r.
Ticks nice_ticks(Range r, int target_count);

/// r widened outwards to whole multiples of the nice step.
Range rounded_to_ticks(Range r, int target_count);

/// Tick label with as many decimals as the step needs ("0.25", "-1", "10").
std::string tick_label(double value, double step);

/// Ticks for a time axis in seconds: steps of 1, 2, 5, 10, 15, 30 s, 1, 2, 5, 10, 15, 30 min, 1, 2 h.
Ticks time_ticks(Range r_s, int target_count);

/// "m:ss" (or "h:mm:ss") of seconds; "HH:MM" (or "HH:MM:SS" when `seconds`) of seconds after midnight.
std::string elapsed_label(double t_s);
std::string clock_label(double clock_s, bool seconds);

/// One way of labelling an axis (m/s or km/h; elapsed or clock time), drawn in
/// its own <g class="css_class"> with its own ticks: the page shows one of them
/// (its CSS switches them; a standalone SVG shows the first).
struct AxisUnits {
  enum class Format { number, elapsed, clock };
  std::string css_class;  ///< e.g. "u-mps", "u-kmh", "t-elapsed", "t-clock"
  std::string label;      ///< the axis label with its unit
  double scale = 1.0;     ///< shown value = scale * data value + offset (scale > 0)
  double offset = 0.0;
  Format format = Format::number;  ///< elapsed: m:ss from seconds; clock: HH:MM from seconds after midnight
};

/// The ticks of one labelling of an axis: data values and their labels.
struct AxisTicks {
  std::vector<double> data;
  std::vector<std::string> labels;
};

/// About `count` ticks of the labelling `u` over the data range.
AxisTicks axis_ticks(const AxisUnits& u, Range data_range, int count);

}  // namespace kt::report
