// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Tests of the `exact` memory mode (docs/outer_flow.md §8): on a fixed surface it is the
// mean-position stepper fed with velocities, to rounding; in forced harmonic motion of small
// amplitude its added mass and damping are the mean mode's; the difference grows linearly with
// the amplitude (a second-order effect); large motion is reported.
#include "sloshing_vessel_sim/core/outer/exact_outer_flow.hpp"
#include "sloshing_vessel_sim/core/outer/hull_hydrodynamics.hpp"
#include "sloshing_vessel_sim/core/outer/hydrodynamic_coefficients.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>

namespace svs {
namespace {

HullConfig box(double breadth, double draught) {
  HullConfig h;
  h.type = HullType::kBox;
  h.breadth_m = breadth;
  h.draught_m = draught;
  h.depth_m = 2.0 * draught;
  return h;
}

// Coarse but complete: 16 panels, Δt = 0.1 s, 6 s of memory (60 lags). Both modes run the same
// discretisation, so they are compared to each other, not to the converged coefficients.
OuterFlowConfig coarseConfig() {
  OuterFlowConfig c;
  c.time_step_s = 0.1;
  c.memory_length_s = 6.0;
  c.max_panel_length_m = 0.25;
  c.fine_kernel_time_s = 0.5;
  c.space_gauss_points = 3;
  c.density_kg_m3 = 1025.0;
  return c;
}

ForcedRunOptions shortRun() {
  ForcedRunOptions o;
  o.ramp_periods = 2;
  o.total_periods = 8;
  o.fit_periods = 2;
  return o;
}

// Max |φ_exact − φ_mean| (and, with the lid, of the lid strengths) over 80 steps of a surface
// that does not move, relative to max |φ|.
double fixedSurfaceDifference(HullElements elements, bool lid) {
  OuterFlowConfig c = coarseConfig();
  c.memory_length_s = 2.0;  // 20 lags, and 80 steps, so the uniform tail is used
  c.hull_elements = elements;
  if (lid) c.irregular_frequency_removal = IrregularFrequencyRemoval::kExtendedLid;
  const HullSection hull(box(2.0, 1.0));
  const auto model = std::make_shared<const OuterFlowModel>(c, meanContour(hull, c));
  OuterFlowStepper mean(model);
  ExactOuterFlow exact(*model);
  const ExactSurface surface = exact.surfaceAt(model->panels());
  EXPECT_EQ(exact.unknownCount(), model->unknownCount());
  EXPECT_EQ(surface.lid.size(), model->lidPanels().size());
  double worst = 0.0, peak = 0.0;
  const double w = 2.5;
  for (int n = 1; n <= 80; ++n) {
    const double t = n * c.time_step_s;
    const double r = std::min(1.0, t / 2.0);
    const Eigen::Vector3d v(0.3 * r * std::cos(w * t), 0.2 * r * std::sin(1.3 * w * t),
                            0.1 * r * std::cos(0.7 * w * t));
    mean.advance(v);
    const Eigen::VectorXd& phi_mean = mean.phiT();  // fed with velocities: φ (its unknowns)
    exact.advance(surface, surface.elements.modes * v);
    worst = std::max(worst, (exact.phi() - phi_mean).cwiseAbs().maxCoeff());
    if (lid)
      worst = std::max(worst, (exact.lidStrengths() - mean.lidDipoleT()).cwiseAbs().maxCoeff());
    peak = std::max(peak, phi_mean.cwiseAbs().maxCoeff());
  }
  std::printf("[ MEASURED ] fixed surface, %s elements%s (%d unknowns, %d lid panels): max "
              "|φ_exact − φ_mean| = %.3e of max |φ| = %.3e\n",
              elements == HullElements::kConstant ? "constant" : "B-spline",
              lid ? ", extended lid" : "", exact.unknownCount(), surface.lid.size(), worst, peak);
  return worst / peak;
}

TEST(ExactOuterFlow, FixedSurfaceIsTheMeanModeFedWithVelocities) {
  // A surface that does not move: (O.12) is the mean mode's φ equation, the lag weights the
  // same rule. Fed the same normal velocities, the two give the same φ to rounding, with either
  // element type (B-splines: the same basis, collocation points and b's interpolant) and with
  // the extended lid (the same lid layer, interior points and lid strengths).
  for (bool lid : {false, true}) {
    EXPECT_LT(fixedSurfaceDifference(HullElements::kConstant, lid), 1e-11) << lid;
    EXPECT_LT(fixedSurfaceDifference(HullElements::kQuadraticBspline, lid), 1e-11) << lid;
  }
}

// Relative differences of a and b (the diagonal term of `mode`) of an exact run from the mean
// mode's impedance zm.
struct Difference {
  double a, b;
};
Difference relative(const Eigen::Vector3cd& zm, const ExactForcedRun& run, int mode) {
  return {run.impedance[mode].real() / zm[mode].real() - 1.0,
          run.impedance[mode].imag() / zm[mode].imag() - 1.0};
}

class ExactOuterFlowBox : public ::testing::Test {
 protected:
  static constexpr double kOmega = 2.5;  // below the first irregular frequency (~4 rad/s)
  void SetUp() override {
    model_ = std::make_shared<const OuterFlowModel>(config_, meanContour(hull_, config_));
  }
  Eigen::Vector3cd meanImpedance(int mode) const {
    return radiationImpedance(model_, mode, kOmega, shortRun());
  }
  ExactForcedRun exactRun(int mode, double amplitude, bool waterline_term = true) const {
    ExactOuterFlowOptions o;
    o.waterline_term = waterline_term;
    return exactRadiationImpedance(hull_, *model_, mode, kOmega, amplitude, shortRun(), o);
  }
  /// The same box with quadratic B-spline elements (cosine clustering, where they converge at
  /// ≈ h^2.6, docs/outer_flow.md §9b), and its mean-mode model.
  static OuterFlowConfig bsplineConfig() {
    OuterFlowConfig c = coarseConfig();
    c.hull_elements = HullElements::kQuadraticBspline;
    c.panel_clustering = 1.0;
    return c;
  }
  /// Forced sway, heave and roll at 0.01 m / 0.01 rad in the exact mode with `model`'s config
  /// against `model`'s mean mode: a and b within 1 %.
  void expectSmallMotionAgreement(const std::shared_ptr<const OuterFlowModel>& model,
                                  const char* elements) const {
    const char* names[3] = {"sway", "heave", "roll"};
    for (int mode = 0; mode < 3; ++mode) {
      const ExactForcedRun run =
          exactRadiationImpedance(hull_, *model, mode, kOmega, 0.01, shortRun(), {});
      const Difference d =
          relative(radiationImpedance(model, mode, kOmega, shortRun()), run, mode);
      std::printf("[ MEASURED ] %s, %s amplitude 0.01: exact vs mean a %+.3f %%, "
                  "b %+.3f %%; %.1f ms per step (%d panels, %d unknowns, %d lags)\n",
                  elements, names[mode], 100 * d.a, 100 * d.b, 1e3 * run.seconds_per_step,
                  model->panelCount(), model->unknownCount(), model->memorySteps());
      EXPECT_LT(std::abs(d.a), 0.01) << elements << " " << names[mode];
      EXPECT_LT(std::abs(d.b), 0.01) << elements << " " << names[mode];
    }
  }
  const OuterFlowConfig config_ = coarseConfig();
  const HullSection hull_{box(2.0, 1.0)};
  std::shared_ptr<const OuterFlowModel> model_;
};

TEST_F(ExactOuterFlowBox, SmallMotionAgreesWithTheMeanMode) {
  // The requirement: within 1 % at small motion (1 % of the draught, 0.01 rad). What
  // remains at amplitude → 0 is φ_t by fourth-order backward differences, (ωΔt)⁴/5 ≈ 8e-4.
  expectSmallMotionAgreement(model_, "constant elements");
}

TEST_F(ExactOuterFlowBox, WaterlineTermIsSecondOrderAndCarriesLargeSway) {
  // The waterline term (σ V± [φ F_s + F φ_τ]) is a product of two first-order quantities:
  // without it, small sway is unchanged; at X = 0.1 B the memory over the moved surfaces alone
  // is far from the linear result, and the term brings it back (measured: a +22 % → +3 %).
  const Eigen::Vector3cd zm = meanImpedance(0);
  const Difference small_on = relative(zm, exactRun(0, 0.01), 0);
  const Difference small_off = relative(zm, exactRun(0, 0.01, false), 0);
  const Difference large_on = relative(zm, exactRun(0, 0.2), 0);
  const Difference large_off = relative(zm, exactRun(0, 0.2, false), 0);
  std::printf("[ MEASURED ] sway X = 0.01 m: a %+.3f %% (waterline term off %+.3f %%), b %+.3f %% "
              "(off %+.3f %%)\n",
              100 * small_on.a, 100 * small_off.a, 100 * small_on.b, 100 * small_off.b);
  std::printf("[ MEASURED ] sway X = 0.2 m:  a %+.3f %% (waterline term off %+.3f %%), b %+.3f %% "
              "(off %+.3f %%)\n",
              100 * large_on.a, 100 * large_off.a, 100 * large_on.b, 100 * large_off.b);
  EXPECT_LT(std::abs(small_on.a - small_off.a), 2e-4);
  EXPECT_LT(std::abs(small_on.b - small_off.b), 2e-4);
  EXPECT_GT(std::abs(large_off.a - large_on.a), 0.05);
  EXPECT_LT(std::abs(large_on.a), std::abs(large_off.a));
  EXPECT_LT(std::abs(large_on.b), std::abs(large_off.b));
}

TEST_F(ExactOuterFlowBox, BsplineElementsAtSmallMotionAgreeWithTheMeanMode) {
  // B-spline elements on the instantaneous surface (the basis rebuilt on S(t) every step)
  // against the mean mode with the same B-splines on S_0: the 1 % at small motion.
  const OuterFlowConfig c = bsplineConfig();
  expectSmallMotionAgreement(std::make_shared<const OuterFlowModel>(c, meanContour(hull_, c)),
                             "B-spline elements");
}

TEST_F(ExactOuterFlowBox, ExtendedLidAtSmallMotionAgreesWithTheMeanMode) {
  // The extended lid carried with the body (its strengths x' are extra unknowns at every
  // step, interior points inside the moving body) against the mean mode with the same lid; both
  // with the Bohman memory window, the vessel default (docs/outer_flow.md §4.1), which each mode
  // applies on its own (OuterFlowModel::applyMemoryWindow, the lag sums of ExactOuterFlow). At
  // this short memory (6 s, 13 √(B/g)) the window moves a and b by several per cent, so a mode
  // that left it out would fail the 1 %.
  OuterFlowConfig c = config_;
  c.irregular_frequency_removal = IrregularFrequencyRemoval::kExtendedLid;
  c.memory_window = MemoryWindow::kBohman;
  expectSmallMotionAgreement(std::make_shared<const OuterFlowModel>(c, meanContour(hull_, c)),
                             "constant elements, extended lid, Bohman window");
}

TEST_F(ExactOuterFlowBox, LargeHeaveAndRollAreReported) {
  // Reported, not asserted (the issue): 0.2 T heave and 0.2 rad roll against the mean mode,
  // and the mean (second-order) loads.
  for (int mode : {1, 2}) {
    const double x = 0.2;
    const ExactForcedRun run = exactRun(mode, x);
    const Difference d = relative(meanImpedance(mode), run, mode);
    std::printf("[ MEASURED ] %s amplitude %.1f: exact vs mean a %+.2f %%, b %+.2f %%; mean load "
                "(%.4g N/m, %.4g N/m, %.4g N m/m)\n",
                mode == 1 ? "heave" : "roll", x, 100 * d.a, 100 * d.b, run.mean_load[0],
                run.mean_load[1], run.mean_load[2]);
    EXPECT_TRUE(run.impedance.allFinite());
  }
}

}  // namespace
}  // namespace svs
