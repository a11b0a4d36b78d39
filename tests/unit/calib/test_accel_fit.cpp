// The accelerometer models against analytic truth.
#include <gtest/gtest.h>

#include "kicktrack/calib/accel_fit.hpp"
#include "kicktrack/calib/coverage.hpp"
#include "kicktrack/core/error.hpp"
#include "support/calib_test_util.hpp"

namespace kt::calib {
namespace {
using test::kG;
using test::kMg;

// Hand-computed case of the paper model G = L(g + b) (Yu et al. 2022, sec. 2.1):
// six ideal poses ±x, ±y, ±z read G = L (±g e_i + b). The algebraic sphere fit
// of the pairs c ± L_i g e_i has its centre exactly at c = L b whatever L
// (the residuals of a pair are r_i^2 ∓ 2 r_i δ_i + e, minimised at δ = 0);
// step 2 then gives u_i (L_i g)^2 = g^2, so L_i exactly, and the calibrated
// magnitudes are all g, so the normalisation factor is 1.
TEST(PaperModel, SixAxisPosesHandComputed) {
  const Vec3 L(1.02, 0.97, 1.005);
  const Vec3 b_g(0.040, -0.025, 0.010);  // paper's b, in g
  std::vector<Vec3> G;
  for (int i = 0; i < 3; ++i)
    for (double sgn : {1.0, -1.0}) {
      Vec3 g_true = Vec3::Zero();
      g_true(i) = sgn;  // in g
      G.push_back(L.cwiseProduct(g_true + b_g) * kG);
    }
  const AccelFit fit = fit_accel_paper(G, {});
  const Vec3 L_fit = fit.model.scale.cwiseInverse();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(L_fit(i), L(i), 1e-12);
    // Raw-space centre c = L b; the paper's b = c / L.
    EXPECT_NEAR(fit.model.bias_mps2(i), L(i) * b_g(i) * kG, 1e-12);
    EXPECT_NEAR(fit.model.bias_mps2(i) / L_fit(i) / kG, b_g(i), 1e-12);
  }
  EXPECT_EQ(fit.model.misalignment, Vec3::Zero());
  for (double r : fit.residual_after_mps2) EXPECT_NEAR(r, 0.0, 1e-12);
  // Before: |G| - g is not zero.
  EXPECT_GT(std::abs(fit.residual_before_mps2[0]), 0.05 * kG);
}

// Step 3: after normalisation the calibrated still readings have mean
// magnitude exactly g, even when the ellipsoid is not axis-aligned.
TEST(PaperModel, NormalisationGivesMeanMagnitudeG) {
  const AccelModel truth = test::model({30, -20, 10}, {1.01, 0.99, 1.02}, {0.8, -0.5, 0.6});
  std::vector<Vec3> a;
  for (const Vec3& d : fibonacci_sphere(20)) a.push_back(test::raw_from_true(truth, kG * d));
  const AccelFit fit = fit_accel_paper(a, {});
  double mean = 0.0;
  for (const Vec3& ai : a) mean += fit.model.apply(ai).norm();
  EXPECT_NEAR(mean / a.size(), kG, 1e-12);
  // Without misalignment in the model the residual stays well above zero.
  double ss = 0.0;
  for (double r : fit.residual_after_mps2) ss += r * r;
  EXPECT_GT(std::sqrt(ss / a.size()), 0.5 * kMg);
}

// Full model, noise-free: apply the inverse of known errors to ideal readings,
// fit, recover them to numerical precision.
TEST(FullModel, RecoversKnownErrorsNoiseFree) {
  const AccelModel truth = test::model({45, -38, 22}, {1.019, 0.982, 1.008}, {0.9, -0.7, 0.4});
  std::vector<Vec3> a;
  for (const Vec3& d : fibonacci_sphere(15)) a.push_back(test::raw_from_true(truth, kG * d));
  const AccelFit fit = fit_accel_full(a, {});
  EXPECT_TRUE(fit.converged);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(fit.model.bias_mps2(i), truth.bias_mps2(i), 1e-9);
    EXPECT_NEAR(fit.model.scale(i), truth.scale(i), 1e-10);
    EXPECT_NEAR(fit.model.misalignment(i), truth.misalignment(i), 1e-10);
  }
  for (double r : fit.residual_after_mps2) EXPECT_NEAR(r, 0.0, 1e-9);
}

// The analytic Jacobian of the header comment, against central differences,
// checked through the covariance: with s^2 fixed (noise only, zero residuals)
// Cov = (J^T J)^-1 s^2, so J^T J = s^2 Cov^-1.
TEST(FullModel, CovarianceMatchesNumericalJacobian) {
  const AccelModel truth = test::model({10, 20, -30}, {1.01, 0.995, 0.99}, {0.3, 0.2, -0.4});
  std::vector<Vec3> a;
  for (const Vec3& d : fibonacci_sphere(12)) a.push_back(test::raw_from_true(truth, kG * d));
  const double s2 = 1e-6;
  const AccelFit fit = fit_accel_full(a, std::vector<double>(a.size(), s2));
  auto res = [&](const Params9& th) {
    AccelModel m;
    m.bias_mps2 = th.segment<3>(0);
    m.scale = th.segment<3>(3);
    m.misalignment = th.segment<3>(6);
    Eigen::VectorXd r(a.size());
    for (std::size_t p = 0; p < a.size(); ++p) r(p) = m.apply(a[p]).norm() - kG;
    return r;
  };
  Params9 th0;
  th0 << fit.model.bias_mps2, fit.model.scale, fit.model.misalignment;
  Eigen::MatrixXd J(a.size(), 9);
  for (int k = 0; k < 9; ++k) {
    Params9 d = Params9::Zero();
    d(k) = 1e-6;
    J.col(k) = (res(th0 + d) - res(th0 - d)) / 2e-6;
  }
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  const Eigen::MatrixXd expected = JtJ.inverse() * s2;
  for (int r = 0; r < 9; ++r) EXPECT_NEAR(fit.covariance(r, r), expected(r, r), 1e-4 * expected(r, r));
}

TEST(FullModel, TooFewPosesIsInputError) {
  std::vector<Vec3> a(8, Vec3(0, 0, kG));
  EXPECT_THROW(fit_accel_full(a, {}), InputError);
}

TEST(Coverage, SixAxisPosesAndOnePlane) {
  const std::vector<Vec3> six = {Vec3::UnitX(),  -Vec3::UnitX(), Vec3::UnitY(),
                                 -Vec3::UnitY(), Vec3::UnitZ(),  -Vec3::UnitZ()};
  const SphereCoverage c = sphere_coverage(six);
  EXPECT_NEAR(c.min_eigenvalue, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(c.octants_covered, 4);                     // a 0 component counts as positive: +x,+y,+z share one octant
  EXPECT_NEAR(c.largest_empty_cap_deg, 54.7356, 1.0);  // acos(1/sqrt(3))
  std::vector<Vec3> ring;
  for (int i = 0; i < 12; ++i) ring.emplace_back(std::cos(i * 0.5236), std::sin(i * 0.5236), 0.0);
  const SphereCoverage r = sphere_coverage(ring);
  EXPECT_NEAR(r.min_eigenvalue, 0.0, 1e-12);
  EXPECT_NEAR(r.largest_empty_cap_deg, 90.0, 1.5);
}

}  // namespace
}  // namespace kt::calib
