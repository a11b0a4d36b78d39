#pragma once
// Agreement statistics between a method under test (IMU) and a reference (video).
//
// Bland-Altman (Bland & Altman 1986, Lancet 327:307; 1999, Stat Methods Med Res 8:135):
//   d_i = a_i - b_i  (IMU minus video),  m_i = (a_i + b_i) / 2
//   bias = mean(d),  s = SD(d) (n - 1),  95% limits of agreement bias -/+ 1.96 s
//   outside = share of |d_i - bias| > 1.96 s, in percent.
//   Proportional bias (1999, sec. 3.2): least-squares line d = b0 + b1 m; b1 != 0 means the
//   difference grows with the magnitude. Its standard error is reported with the
//   usual normal approximation; note that samples of one time series are not
//   independent, so treat the limits and the slope's SE as descriptive.
//
// Repeated-measures limits of agreement (Bland & Altman 2007, J Biopharm Stat
// 17:571, "true value varies" case; 1999 sec. 5.2): n subjects (kicks), m_i
// paired observations each, N = sum m_i, one-way ANOVA of the differences:
//   MS_w = sum_i sum_j (d_ij - dbar_i)^2 / (N - n)
//   MS_b = sum_i m_i (dbar_i - dbar)^2 / (n - 1)
//   lambda = (N^2 - sum m_i^2) / ((n - 1) N)
//   s_b^2 = max(0, (MS_b - MS_w) / lambda),  s_w^2 = MS_w
//   LoA = dbar -/+ 1.96 sqrt(s_b^2 + s_w^2),  dbar the mean of all N differences.
#include <cstddef>
#include <vector>

namespace kt::validate {

struct BlandAltman {
  std::size_t n = 0;
  double bias = 0.0;
  double sd = 0.0;
  double loa_lower = 0.0, loa_upper = 0.0;
  double outside_pct = 0.0;
  double slope = 0.0;  ///< proportional bias: d = intercept + slope * mean
  double intercept = 0.0;
  double slope_se = 0.0;
};

/// Bland-Altman of a against b (same length, at least 3 pairs; asserted).
BlandAltman bland_altman(const std::vector<double>& a, const std::vector<double>& b);

struct RepeatedMeasuresLoa {
  std::size_t subjects = 0, observations = 0;
  double bias = 0.0;
  double sd_within = 0.0, sd_between = 0.0, sd_total = 0.0;
  double loa_lower = 0.0, loa_upper = 0.0;
};

/// Differences grouped by subject (kick); needs >= 2 subjects and N > n (asserted).
RepeatedMeasuresLoa repeated_measures_loa(const std::vector<std::vector<double>>& differences);

/// sqrt(mean(d^2)); 0 for no values.
double rms(const std::vector<double>& d);

}  // namespace kt::validate
