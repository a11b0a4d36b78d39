// The causal sampling kernel (sim/causal_sampling.hpp) against closed forms
// and against an independent discretisation of the same filter chain.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "kicktrack/sim/causal_sampling.hpp"

namespace kt::sim {
namespace {

/// A scalar wrapper so causal_sample can be used on plain doubles.
struct Scalar {
  double v = 0.0;
};
Scalar operator+(Scalar a, Scalar b) { return {a.v + b.v}; }
Scalar operator*(double s, Scalar a) { return {s * a.v}; }

double sample(double (*x)(double), double t, const CausalSampling& s) {
  return causal_sample([x](double u) { return Scalar{x(u)}; }, t, s, Scalar{}).v;
}

// sin(ωt) through H(ω) = [(1 - e^{-iωΔt}) / (iωΔt)] / (1 + iωτ): the mean over the
// interval ending at t of the first-order low-passed signal.
double sinusoid_response(double omega, double t, double dt, double tau) {
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> box = (1.0 - std::exp(-i * omega * dt)) / (i * omega * dt);
  const std::complex<double> h = box / (1.0 + i * omega * tau);
  return (h * std::exp(i * omega * t)).imag();
}

double g_omega = 0.0;
double sine(double t) { return std::sin(g_omega * t); }

TEST(CausalSampling, SinusoidsMatchTheClosedFormOfTheIntervalEndMeanAfterTheLowPass) {
  for (double rate : {100.0, 1000.0})
    for (double tau : {0.0, 6.5e-4, 3e-3})
      for (double f_hz : {2.0, 13.0, 37.0}) {
        g_omega = 2.0 * std::numbers::pi * f_hz;
        CausalSampling s{1.0 / rate, tau, 2.5e-4};
        for (double t : {0.1, 0.2537, 1.0}) {
          const double expected = sinusoid_response(g_omega, t, 1.0 / rate, tau);
          EXPECT_NEAR(sample(sine, t, s), expected, 2e-6)
              << rate << " Hz, tau " << tau << ", " << f_hz << " Hz, t " << t;
        }
      }
}

double ramp(double t) { return 3.0 + 2.0 * t; }

TEST(CausalSampling, ALinearSignalIsDelayedByHalfAnIntervalPlusTheGroupDelay) {
  for (double tau : {0.0, 1e-4, 2e-3}) {
    const CausalSampling s{0.01, tau, 2.5e-4};
    const double t = 0.5;
    EXPECT_NEAR(sample(ramp, t, s), ramp(t - 0.005 - tau), 1e-8) << "tau " << tau;
    // ... which a window centred on the stamp (no delay) would not give
    EXPECT_GT(std::abs(sample(ramp, t, s) - ramp(t)), 0.009);
  }
}

double bump(double t) { return std::exp(-std::pow((t - 0.30) / 0.004, 2)) + 0.3 * std::sin(90.0 * t); }

// The low-pass as its own recursion: y' = (x - y)/τ integrated exactly for a
// piecewise-linear x on a 1 µs grid, then averaged over the interval.
double recursive_reference(double t_end, double dt, double tau) {
  const double h = 1e-6;
  double t = t_end - dt - 30.0 * tau;
  double y = bump(t);  // the filter settled on the signal long before
  double mean = 0.0;
  const double a = std::exp(-h / tau), b = tau / h * (1.0 - a);
  while (t < t_end - 0.5 * h) {
    const double x0 = bump(t), x1 = bump(t + h);
    // exact response of the first-order filter to a ramp from x0 to x1 over h
    const double y1 = a * y + (1.0 - a) * x0 + (x1 - x0) * (1.0 - b);
    if (t >= t_end - dt - 0.5 * h) mean += 0.5 * (y + y1) * h;
    y = y1;
    t += h;
  }
  return mean / dt;
}

TEST(CausalSampling, TheLowPassEqualsAnIndependentRecursiveFilter) {
  for (double tau : {2e-4, 1e-3, 4e-3}) {
    const CausalSampling s{0.01, tau, 2.5e-4};
    for (double t : {0.298, 0.305, 0.312, 0.33}) {
      const double ref = recursive_reference(t, 0.01, tau);
      EXPECT_NEAR(sample(bump, t, s), ref, 2e-6) << "tau " << tau << " t " << t;
    }
  }
}

TEST(CausalSampling, KernelIntegratesToOne) {
  for (double tau : {0.0, 5e-5, 1e-3, 2e-2}) {
    const CausalSampling s{0.004, tau, 2.5e-4};
    double sum = 0.0;
    const double h = 1e-7;
    for (double u = 0.5 * h; u < s.support_s(); u += h) sum += s.kernel(u) * h;
    EXPECT_NEAR(sum, 1.0, 1e-5) << "tau " << tau;
    EXPECT_NEAR(sample([](double) { return 7.25; }, 1.0, s), 7.25, 1e-12);
  }
}

}  // namespace
}  // namespace kt::sim
