// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Mean-position time-domain outer flow (docs/outer_flow.md): panels, Rankine matrices,
// memory kernels (model) and the time stepper.
#include "sloshing_vessel_sim/core/outer/outer_flow.hpp"

#include "sloshing_vessel_sim/core/bem/quadrature.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/common/parallel_for.hpp"
#include "sloshing_vessel_sim/core/outer/bspline_hull_rankine.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace svs {
namespace {

/// Automatic lid panel length / longest hull panel (docs §5.4: lid panels shorter than the hull
/// panels make the extended step unstable; 1.5 keeps a margin).
constexpr double kLidPanelFactor = 1.5;

}  // namespace

OuterPanels makeOuterPanels(const std::vector<Eigen::Vector2d>& c, const OuterFlowConfig& cfg) {
  ConfigErrors e;
  const std::string key = "outer_flow.mean_contour";
  if (c.size() < 2) {
    e.add(key, "needs at least 2 nodes, got " + std::to_string(c.size()));
    e.throwIfAny();
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c[i].allFinite() || c[i].y() > 1e-9)
      e.add(key, "node " + std::to_string(i) +
                     " is not finite or above z = 0 (z = " + formatValue(c[i].y()) + ")");
    if (i + 1 < c.size() && (c[i + 1] - c[i]).norm() < 1e-12)
      e.add(key, "segment " + std::to_string(i) + " is degenerate");
  }
  if (std::abs(c.front().y()) > 1e-9 || std::abs(c.back().y()) > 1e-9)
    e.add(key, "must start and end on the waterline z = 0");
  // Signed area of the closed polygon (contour + waterline back): < 0 for the clockwise
  // orientation that puts the fluid on the left of the travel direction.
  double area2 = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector2d& a = c[i];
    const Eigen::Vector2d& b = c[(i + 1) % c.size()];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  if (!(area2 < 0.0))
    e.add(key,
          "orientation reversed or zero area: list the nodes from the +y waterline point "
          "down and round to the −y one (fluid on the left)");
  e.throwIfAny();

  std::vector<Eigen::Vector2d> starts, ends;
  for (std::size_t s = 0; s + 1 < c.size(); ++s) {
    const double len = (c[s + 1] - c[s]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / cfg.max_panel_length_m - 1e-9)));
    auto node = [&](int m) {
      const double u = static_cast<double>(m) / n;
      const double f =
          (1.0 - cfg.panel_clustering) * u + cfg.panel_clustering * 0.5 * (1.0 - std::cos(kPi * u));
      return Eigen::Vector2d(c[s] + f * (c[s + 1] - c[s]));
    };
    for (int m = 0; m < n; ++m) {
      starts.push_back(node(m));
      ends.push_back(node(m + 1));
    }
  }
  std::vector<Eigen::Vector2d> nodes = starts;
  nodes.push_back(ends.back());
  return panelsFromNodes(nodes, Eigen::Vector2d::Zero());
}

OuterPanels panelsFromNodes(const std::vector<Eigen::Vector2d>& nodes_E,
                            const Eigen::Vector2d& origin_E) {
  const int np = static_cast<int>(nodes_E.size()) - 1;
  OuterPanels p;
  p.start_E.resize(2, np);
  p.end_E.resize(2, np);
  p.centre_E.resize(2, np);
  p.normal_E.resize(2, np);
  p.length_m.resize(np);
  p.modes.resize(np, 3);
  for (int j = 0; j < np; ++j) {
    const Eigen::Vector2d a = nodes_E[static_cast<std::size_t>(j)];
    const Eigen::Vector2d b = nodes_E[static_cast<std::size_t>(j) + 1];
    p.start_E.col(j) = a;
    p.end_E.col(j) = b;
    p.centre_E.col(j) = 0.5 * (a + b);
    const Eigen::Vector2d d = b - a;
    p.length_m(j) = d.norm();
    const Eigen::Vector2d t = d / p.length_m(j);
    p.normal_E.col(j) = Eigen::Vector2d(t.y(), -t.x());  // out of the fluid
    const double y = p.centre_E(0, j) - origin_E.x(), z = p.centre_E(1, j) - origin_E.y();
    const double ny = p.normal_E(0, j), nz = p.normal_E(1, j);
    p.modes.row(j) << ny, nz, y * nz - z * ny;
  }
  return p;
}

RankinePanelIntegrals integrateRankinePanel(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                            const Eigen::Vector2d& b, const Eigen::Vector2d& n,
                                            bool p_on_panel) {
  // Local coordinates: Q = a + s t, s ∈ [0, L]; x = s − u, |P − Q|² = x² + v².
  const Eigen::Vector2d d = b - a;
  const double L = d.norm();
  const Eigen::Vector2d t = d / L;
  const double u = (p - a).dot(t);
  const double v = p_on_panel ? 0.0 : (p - a).dot(n);
  const double x1 = -u, x2 = L - u;
  auto xlog = [v](double x) {
    const double r2 = x * x + v * v;
    return r2 > 0.0 ? x * std::log(r2) : 0.0;
  };
  // θ = atan(x2/v) − atan(x1/v), the signed angle the panel subtends at P.
  const double theta = (v == 0.0) ? 0.0 : std::atan2(v * (x2 - x1), v * v + x1 * x2);
  RankinePanelIntegrals r;
  r.source = 0.5 * (xlog(x2) - xlog(x1)) - L + v * theta;
  // ∂ ln|P−Q| / ∂n_Q = (Q−P)·n / |Q−P|² = −v / (x² + v²).
  r.dipole = -theta;
  return r;
}

OuterFlowModel::OuterFlowModel(const OuterFlowConfig& config,
                               const std::vector<Eigen::Vector2d>& contour_E)
    : config_(config),
      green_(std::isfinite(config.gravity_m_s2) && config.gravity_m_s2 > 0
                 ? config.gravity_m_s2
                 : TransientGreenFunction::kStandardGravity) {
  ConfigErrors e;
  config_.validate("outer_flow", e);
  e.throwIfAny();
  panels_ = makeOuterPanels(contour_E, config_);
  buildElements();
  if (config_.irregular_frequency_removal == IrregularFrequencyRemoval::kExtendedLid)
    placeLid(contour_E);
  memory_steps_ = std::max(
      1, static_cast<int>(std::floor(config_.memory_length_s / config_.time_step_s + 1e-9)));
  const auto t0 = std::chrono::steady_clock::now();
  assemble();
  if (config_.memory_precision == MemoryPrecision::kSingle) {
    const Eigen::Index nz = systemSize(), n = unknownCount(), K = memory_steps_;
    dipole_memory_f_ = dipole_kernels_.rightCols(nz * K).cast<float>();
    source_memory_f_ = source_kernels_.rightCols(n * K).cast<float>();
  }
  setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void OuterFlowModel::placeLid(const std::vector<Eigen::Vector2d>& c) {
  // Lid panels on z = 0 over [lo, hi] and one interior point under each panel midpoint at
  // depth d (docs §5.4). [lo, hi] is the widest interior interval of the section at depth d
  // (even-odd rule on the contour; the closing waterline never meets z < 0) and of the
  // waterplane, both shrunk by the clearance max(½ h_L, h_max, ½(1 − lid_fraction) B_w): the
  // lid stays clear of the waterline corners (uniqueness does not need it there) and covers
  // the middle `lid_fraction` of the waterplane; every point lies inside the body.
  ConfigErrors e;
  const double h = panels_.length_m.maxCoeff();  // the longest hull panel
  // What a scenario can change when the lid does not fit: the hull panels' length, or no lid.
  const std::string remedy =
      "; shorten the hull panels (outer_flow.max_panel_length; the longest is " + formatValue(h) +
      " m) or set outer_flow.irregular_frequency_removal: none (docs/outer_flow.md §5.4)";
  const double y_plus = c.front().x(), y_minus = c.back().x(), breadth = y_plus - y_minus;
  if (!(breadth > 0.0)) {
    e.add("outer_flow.mean_contour", "extended_lid needs the +y waterline point first (breadth " +
                                         formatValue(breadth) + " m)");
    e.throwIfAny();
  }
  const double g = green_.gravity();
  const double w0 = config_.lid_frequency_factor * std::sqrt(g * kPi / breadth);
  lid_alpha_ = -w0 * w0 / g;
  lid_beta_ = -2.0 * w0 / g;
  const double clearance0 = std::max(h, 0.5 * (1.0 - config_.lid_fraction) * breadth);
  // The panel length sets the depth and (a little) the clearance, the interval sets the panel
  // count: a few fixed-point passes from h_L = kLidPanelFactor h_max.
  double lo = y_minus, hi = y_plus, hl = kLidPanelFactor * h, clearance = clearance0;
  int m = 0;
  for (int pass = 0; pass < 4; ++pass) {
    const double d = config_.lid_point_depth_factor * hl;
    clearance = std::max(0.5 * hl, clearance0);
    std::vector<double> ys;
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
      const Eigen::Vector2d& a = c[i];
      const Eigen::Vector2d& b = c[i + 1];
      if ((a.y() > -d) != (b.y() > -d))
        ys.push_back(a.x() + (-d - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(ys.begin(), ys.end());
    double best_lo = 0.0, best_hi = 0.0;
    for (std::size_t k = 0; k + 1 < ys.size(); k += 2)
      if (ys[k + 1] - ys[k] > best_hi - best_lo) {
        best_lo = ys[k];
        best_hi = ys[k + 1];
      }
    lo = std::max(best_lo, y_minus) + clearance;
    hi = std::min(best_hi, y_plus) - clearance;
    if (!(hi - lo > 0.0)) {
      e.add("outer_flow.lid_fraction",
            "value " + formatValue(config_.lid_fraction) +
                " leaves no room for the extended lid and its interior points at depth " +
                formatValue(d) + " m with clearance " + formatValue(clearance) +
                " m from the hull; increase it" + remedy);
      e.throwIfAny();
    }
    m = config_.lid_panels > 0
            ? config_.lid_panels
            : std::max(2, static_cast<int>(std::floor((hi - lo) / (kLidPanelFactor * h) + 1e-9)));
    hl = (hi - lo) / m;
  }
  if (hl < h) {
    const std::string what = std::to_string(m) + " lid panels of " + formatValue(hl) +
                             " m are shorter than the longest hull panel (" + formatValue(h) +
                             " m): the extended step is then unstable";
    if (config_.lid_panels > 0)
      e.add("outer_flow.lid_panels", "value " + std::to_string(m) + ": " + what);
    else
      e.add("outer_flow.max_panel_length", "the waterplane leaves room for " + what + remedy);
    e.throwIfAny();
  }
  const double d = config_.lid_point_depth_factor * hl;
  lid_.start_E.resize(2, m);
  lid_.end_E.resize(2, m);
  lid_.centre_E.resize(2, m);
  lid_.normal_E.resize(2, m);
  lid_.length_m.setConstant(m, hl);
  lid_.modes.setZero(m, 3);  // no pressure on the lid
  interior_points_.resize(2, m);
  for (int j = 0; j < m; ++j) {  // from +y to −y, normal +z (out of the body's interior)
    lid_.start_E.col(j) << hi - j * hl, 0.0;
    lid_.end_E.col(j) << (j + 1 == m ? lo : hi - (j + 1) * hl), 0.0;
    lid_.centre_E.col(j) = 0.5 * (lid_.start_E.col(j) + lid_.end_E.col(j));
    lid_.normal_E.col(j) << 0.0, 1.0;
    interior_points_.col(j) << lid_.centre_E(0, j), -d;
  }
  // On a sloping hull the horizontal clearance is not the distance: check it.
  int too_close = 0;
  std::string first;
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector2d q = interior_points_.col(k);
    for (int j = 0; j < panels_.size(); ++j) {
      const Eigen::Vector2d a = panels_.start_E.col(j), dd = panels_.end_E.col(j) - a;
      const double u = std::clamp((q - a).dot(dd) / dd.squaredNorm(), 0.0, 1.0);
      if ((q - a - u * dd).norm() < 0.5 * h) {
        if (too_close++ == 0)
          first = "point " + std::to_string(k) + " at (" + formatValue(q.x()) + ", " +
                  formatValue(q.y()) + ") m to hull panel " + std::to_string(j);
        break;
      }
    }
  }
  if (too_close > 0)
    e.add("outer_flow.max_panel_length",
          std::to_string(too_close) + " of the extended lid's " + std::to_string(m) +
              " interior points are closer than " + formatValue(0.5 * h) +
              " m (half the longest hull panel) to the hull (the first: " + first + ")" + remedy);
  e.throwIfAny();
}

void rankineMatrices(const OuterPanels& panels, Eigen::MatrixXd* lhs, Eigen::MatrixXd* source) {
  const int n = panels.size();
  *lhs = kPi * Eigen::MatrixXd::Identity(n, n);
  source->setZero(n, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = panels.centre_E.col(i);
    const Eigen::Vector2d p_image(p.x(), -p.y());  // ln r₁ = ln|P̄ − Q|
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d a = panels.start_E.col(j), b = panels.end_E.col(j),
                            nn = panels.normal_E.col(j);
      const RankinePanelIntegrals direct = integrateRankinePanel(p, a, b, nn, i == j);
      const RankinePanelIntegrals image = integrateRankinePanel(p_image, a, b, nn, false);
      (*lhs)(i, j) -= direct.dipole - image.dipole;
      (*source)(i, j) = direct.source - image.source;
    }
  }
}

double uniformTailWeight(int k) {
  if (k == 1) return 2.0 * std::log(2.0);  // ∫₀² hat(u − 1)/u du
  const double kd = k;
  return (kd + 1.0) * std::log1p(1.0 / kd) + (kd - 1.0) * std::log1p(-1.0 / kd);
}

double memoryWindowWeight(MemoryWindow window, int k, int memory_steps) {
  if (window == MemoryWindow::kNone) return 1.0;
  const double x = std::min(1.0, static_cast<double>(k) / (memory_steps + 1));
  return (1.0 - x) * std::cos(kPi * x) + std::sin(kPi * x) / kPi;
}

UniformTailSum::UniformTailSum(int memory_steps) : k_(memory_steps) {
  // w(k) = ∫ e^{−k e^x} g(e^x) e^x dx, g(s) = (2 sinh(s/2)/s)². The trapezoid rule in x converges
  // like e^{−π²/h} for this integrand (analytic in a strip of half-width < π/2): h = 0.35 gives
  // ~1e-12. Above x_max the integrand is below e^{−45} for every k > K; below x_min it is ≈ e^x,
  // whose tail e^{x_min} is 1e-10 of w(10⁸) ≈ 1e-8.
  const double h = 0.35;
  const double x_max = std::log(45.0 / (k_ + 1.0)), x_min = std::log(1e-18);
  for (double x = x_max; x >= x_min; x -= h) {
    const double s = std::exp(x), sh = 2.0 * std::sinh(0.5 * s) / s;
    s_.push_back(s);
    a_.push_back(h * s * sh * sh);
    decay_.push_back(std::exp(-s));
    entry_.push_back(std::exp(-s * (k_ + 1.0)));
  }
  sums_.assign(s_.size(), 0.0);
  pending_.assign(static_cast<std::size_t>(std::max(k_, 1)), 0.0);
}

void UniformTailSum::clear() {
  std::fill(sums_.begin(), sums_.end(), 0.0);
  head_ = count_ = 0;
}

void UniformTailSum::push(double q) {
  // With n + 1 fluxes, Q_{n+1−K} becomes a lag-(K+1) term: S_j ← e^{−s_j} S_j + e^{−s_j(K+1)} Q.
  // While fewer than K fluxes are held, nothing enters (entering = 0).
  double entering = 0.0;
  if (k_ == 0) {
    entering = q;
  } else {
    if (count_ == pending_.size())
      entering = pending_[head_];
    else
      ++count_;
    pending_[head_] = q;
    head_ = (head_ + 1) % pending_.size();
  }
  for (std::size_t j = 0; j < sums_.size(); ++j)
    sums_[j] = decay_[j] * sums_[j] + entry_[j] * entering;
}

double UniformTailSum::weight(double k) const {
  double w = 0.0;
  for (std::size_t j = 0; j < s_.size(); ++j) w += a_[j] * std::exp(-s_[j] * k);
  return w;
}

double UniformTailSum::value() const {
  double c = 0.0;
  for (std::size_t j = 0; j < sums_.size(); ++j) c += a_[j] * sums_[j];
  return c;
}

std::vector<LagSample> lagSamples(const OuterFlowConfig& config, int k, bool product,
                                  int gauss_points) {
  const double dt = config.time_step_s;
  std::vector<LagSample> samples;
  if (product || k == 0 || k * dt <= config.fine_kernel_time_s + 1e-12) {
    // The product rule: Gauss in time against the hat on each half-interval.
    std::vector<double> tx, tw;
    gaussLegendreSymmetric(gauss_points > 0 ? gauss_points : config.time_gauss_points, &tx, &tw);
    const double tk = k * dt;
    auto addGauss = [&](double lo, double hi) {
      for (std::size_t m = 0; m < tx.size(); ++m) {
        const double s = 0.5 * (lo + hi) + 0.5 * (hi - lo) * tx[m];
        const double hat = 1.0 - std::abs(s - tk) / dt;
        samples.push_back({s, 0.5 * (hi - lo) * tw[m] * hat});
      }
    };
    if (k > 0) addGauss(tk - dt, tk);
    addGauss(tk, tk + dt);
    return samples;
  }
  // Δt [K_k + (K_{k+1} − 2K_k + K_{k−1})/12] (the hat's second moment, docs §5.5).
  samples.push_back({(k - 1) * dt, dt / 12.0});
  samples.push_back({k * dt, dt * 10.0 / 12.0});
  samples.push_back({(k + 1) * dt, dt / 12.0});
  return samples;
}

namespace {

Eigen::Matrix3d addedMassOf(const OuterPanels& panels, const Eigen::MatrixXd& lhs,
                            const Eigen::MatrixXd& source, double density) {
  const Eigen::MatrixXd wn = panels.length_m.asDiagonal() * panels.modes;  // W N
  const Eigen::MatrixXd response = lhs.partialPivLu().solve(source * panels.modes);
  return -density * wn.transpose() * response;
}

}  // namespace

std::complex<double> kochinAmplitude(const OuterPanels& p, const Eigen::VectorXcd& x,
                                     const Eigen::VectorXcd& b, double K, int side) {
  if (x.size() != p.size() || b.size() != p.size() || (side != 1 && side != -1))
    throw std::invalid_argument("kochinAmplitude: " + std::to_string(x.size()) + " and " +
                                std::to_string(b.size()) + " values for " +
                                std::to_string(p.size()) + " panels, side " +
                                std::to_string(side) + " (need equal sizes and side +1 or -1)");
  using cd = std::complex<double>;
  std::vector<double> gx, gw;
  gaussLegendreSymmetric(4, &gx, &gw);
  cd h = 0.0;
  for (int j = 0; j < p.size(); ++j) {
    const Eigen::Vector2d a = p.start_E.col(j), d = p.end_E.col(j) - a;
    const double ny = p.normal_E(0, j), nz = p.normal_E(1, j);
    for (std::size_t g = 0; g < gx.size(); ++g) {
      const Eigen::Vector2d q = a + 0.5 * (1 + gx[g]) * d;
      const cd e = std::exp(cd(K * q.y(), side * K * q.x()));
      const cd dedn = cd(K * nz, side * K * ny) * e;
      h += 0.5 * p.length_m(j) * gw[g] * (x(j) * dedn - e * b(j));
    }
  }
  return h;
}

Eigen::Matrix3d rankineAddedMass(const OuterPanels& panels, double density_kg_m3) {
  Eigen::MatrixXd lhs, source;
  rankineMatrices(panels, &lhs, &source);
  return addedMassOf(panels, lhs, source, density_kg_m3);
}

OuterHullElements hullElements(const OuterPanels& panels, const BsplineHullBasis* basis) {
  OuterHullElements e;
  if (basis == nullptr) {
    e.point_E = panels.centre_E;
    e.normal_E = panels.normal_E;
    e.modes = panels.modes;
    e.weighted_modes = panels.length_m.asDiagonal() * panels.modes;
    e.flux_weights = panels.length_m;
    return e;
  }
  const BsplineHullBasis& b = *basis;
  e.point_E = b.collocation;
  e.normal_E = b.normal;
  e.modes = b.modes;
  e.weighted_modes = b.weighted_modes;
  // ∫ b dS = Σ_m c_m ∫ B_m with c = B⁻¹ b: weights B⁻ᵀ ∫ B_m (2-point Gauss per panel: exact).
  Eigen::VectorXd integral = Eigen::VectorXd::Zero(b.unknowns);
  for (int j = 0; j < panels.size(); ++j)
    for (double u : {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)}) {
      const auto v = b.basisOnPanel(panels, j, u);
      for (int r = 0; r < 3; ++r)
        integral(b.panel_first_basis[static_cast<std::size_t>(j)] + r) +=
            0.5 * panels.length_m(j) * v[static_cast<std::size_t>(r)];
    }
  e.flux_weights = b.values.transpose().partialPivLu().solve(integral);
  return e;
}

void OuterFlowModel::buildElements() {
  if (config_.hull_elements == HullElements::kConstant) {
    elements_ = hullElements(panels_, nullptr);
    return;
  }
  bspline_ = std::make_shared<const BsplineHullBasis>(bsplineHullBasis(panels_));
  elements_ = hullElements(panels_, bspline_.get());
}

void rankineRows(const OuterPanels& panels, const Eigen::Matrix2Xd& field, Eigen::MatrixXd* lhs,
                 Eigen::MatrixXd* src) {
  lhs->resize(field.cols(), panels.size());
  src->resize(field.cols(), panels.size());
  for (Eigen::Index i = 0; i < field.cols(); ++i) {
    const Eigen::Vector2d p = field.col(i), p_image(p.x(), -p.y());
    for (int j = 0; j < panels.size(); ++j) {
      const Eigen::Vector2d a = panels.start_E.col(j), b = panels.end_E.col(j),
                            nn = panels.normal_E.col(j);
      const RankinePanelIntegrals direct = integrateRankinePanel(p, a, b, nn, false);
      const RankinePanelIntegrals image = integrateRankinePanel(p_image, a, b, nn, false);
      (*lhs)(i, j) = -(direct.dipole - image.dipole);
      (*src)(i, j) = direct.source - image.source;
    }
  }
}

void extendedRankine(const Eigen::MatrixXd& hh_lhs, const Eigen::MatrixXd& hh_src,
                     const Eigen::Matrix2Xd& hull_points, const Eigen::MatrixXd& ih_lhs,
                     const Eigen::MatrixXd& ih_src, const OuterPanels& lid,
                     const Eigen::Matrix2Xd& interior, Eigen::MatrixXd* r_lhs,
                     Eigen::MatrixXd* r_src) {
  const Eigen::Index n = hh_lhs.rows(), m = lid.size(), nz = n + m;
  if (m == 0) {
    *r_lhs = hh_lhs;
    *r_src = hh_src;
    return;
  }
  r_lhs->resize(nz, nz);
  r_src->resize(nz, n);
  r_lhs->topLeftCorner(n, n) = hh_lhs;
  r_src->topRows(n) = hh_src;
  r_lhs->bottomLeftCorner(m, n) = ih_lhs;
  r_src->bottomRows(m) = ih_src;
  Eigen::MatrixXd lid_lhs, lid_src;
  rankineRows(lid, hull_points, &lid_lhs, &lid_src);
  r_lhs->topRightCorner(n, m) = lid_lhs;
  rankineRows(lid, interior, &lid_lhs, &lid_src);
  r_lhs->bottomRightCorner(m, m) = lid_lhs;
}

OuterStepSystem OuterFlowModel::stepSystem(const Eigen::MatrixXd& r_lhs,
                                           const Eigen::MatrixXd& r_src,
                                           const OuterHullElements& elements) const {
  // Implicit step matrices with the lag-0 weights folded in (docs §4, (O.8); §5.4 with the lid).
  const int n = unknownCount(), nz = systemSize();
  OuterStepSystem s;
  s.points_E = elements.point_E;
  s.normals_E = elements.normal_E;
  s.lu.compute(r_lhs - dipole_kernels_.leftCols(nz));
  s.source = r_src + source_kernels_.leftCols(n);
  s.modes = elements.modes;
  s.weighted_modes = elements.weighted_modes;
  Eigen::MatrixXd wm = Eigen::MatrixXd::Zero(nz, 3);
  wm.topRows(n) = s.weighted_modes;
  s.pressure_to_force = config_.density_kg_m3 * wm.transpose() * s.lu.inverse();
  s.added_mass = -s.pressure_to_force * s.source * s.modes;
  s.accel_response = -(s.lu.solve(s.source * s.modes)).topRows(n);
  return s;
}

void OuterFlowModel::hullRankine(const OuterPanels& hull, const BsplineHullBasis* basis,
                                 const Eigen::Matrix2Xd& interior, Eigen::MatrixXd* hh_lhs,
                                 Eigen::MatrixXd* hh_src, Eigen::MatrixXd* ih_lhs,
                                 Eigen::MatrixXd* ih_src, OuterHullElements* e) const {
  *e = hullElements(hull, basis);
  if (basis == nullptr) {
    rankineMatrices(hull, hh_lhs, hh_src);
    rankineRows(hull, interior, ih_lhs, ih_src);
    return;
  }
  // B-splines: lhs = πB − D0 on the coefficients, sources on b's values (× B⁻¹).
  const BsplineHullBasis& b = *basis;
  const Eigen::PartialPivLU<Eigen::MatrixXd> bt(Eigen::MatrixXd(b.values.transpose()));
  *hh_lhs = b.lhs;
  *hh_src = bt.solve(Eigen::MatrixXd(b.source.transpose())).transpose();
  Eigen::MatrixXd dip, src;
  bsplineRankineRows(hull, b, interior, &src, &dip);
  *ih_lhs = -dip;
  *ih_src = interior.cols() > 0 ? Eigen::MatrixXd(bt.solve(Eigen::MatrixXd(src.transpose())).transpose())
                                : Eigen::MatrixXd(0, b.unknowns);
  e->flux_weights = elements_.flux_weights;  // the memory's (mean) net flux, not the posed one
}

void OuterFlowModel::assemble() {
  const int n = unknownCount();
  const BsplineHullBasis* basis = bspline_.get();  // nullptr with constant elements
  Eigen::Matrix2Xd field(2, systemSize());
  field << elements_.point_E, interior_points_;
  memoryKernels(field, &dipole_kernels_, &source_kernels_);
  if (basis != nullptr) {
    // B-splines: the source kernels of every lag act on b's values.
    const Eigen::PartialPivLU<Eigen::MatrixXd> bt(Eigen::MatrixXd(basis->values.transpose()));
    parallelFor(static_cast<std::size_t>(memory_steps_) + 1, config_.setup_threads,
                [&](std::size_t k) {
                  auto block = source_kernels_.middleCols(static_cast<Eigen::Index>(k) * n, n);
                  block = bt.solve(Eigen::MatrixXd(block.transpose())).transpose();
                });
  }
  applyMemoryWindow();
  // The hull block (constant: πI − D0, S0; B-splines: πB − D0, S0 B⁻¹), kept as
  // rankineLhs()/rankineSource(), and the interior rows of the extended system.
  Eigen::MatrixXd ih_lhs, ih_src, r_lhs, r_src;
  OuterHullElements e;
  hullRankine(panels_, basis, interior_points_, &rankine_lhs_, &rankine_source_, &ih_lhs,
              &ih_src, &e);
  extendedRankine(rankine_lhs_, rankine_source_, elements_.point_E, ih_lhs, ih_src, lid_,
                  interior_points_, &r_lhs, &r_src);
  mean_system_ = stepSystem(r_lhs, r_src, elements_);
  // A∞ from the Rankine part (the Δt → 0 limit of A_step): of the extended system with the lid.
  const Eigen::MatrixXd response = r_lhs.partialPivLu().solve(r_src * elements_.modes);
  added_mass_inf_ =
      -config_.density_kg_m3 * elements_.weighted_modes.transpose() * response.topRows(n);
}

void OuterFlowModel::applyMemoryWindow() {
  // W_k = U_k + w_k (W_k − U_k), k = 1 … K: U_k the uniform −4/t part that the tail continues
  // beyond K (source columns −4 h_k × flux weight; the lid's columns α × −4 h_k L_l; none without
  // the tail), so that the kernel the model keeps is U at every lag plus the windowed rest.
  if (config_.memory_window == MemoryWindow::kNone) return;
  const int n = unknownCount(), nz = systemSize(), K = memory_steps_;
  for (int k = 1; k <= K; ++k) {
    const double w = memoryWindowWeight(config_.memory_window, k, K);
    const double h = config_.uniform_tail ? uniformTailWeight(k) : 0.0;
    auto source = source_kernels_.middleCols(static_cast<Eigen::Index>(k) * n, n);
    for (int c = 0; c < n; ++c) {
      const double u = -4.0 * h * elements_.flux_weights(c);
      source.col(c).array() = u + w * (source.col(c).array() - u);
    }
    auto dipole = dipole_kernels_.middleCols(static_cast<Eigen::Index>(k) * nz, nz);
    dipole.leftCols(n) *= w;
    for (int c = n; c < nz; ++c) {
      const double u = -4.0 * h * lid_alpha_ * lid_.length_m(c - n);
      dipole.col(c).array() = u + w * (dipole.col(c).array() - u);
    }
  }
}

OuterStepSystem OuterFlowModel::posedStepSystem(const OuterPanels& posed,
                                                const Eigen::Vector2d& origin) const {
  if (posed.size() != panels_.size())
    throw std::invalid_argument("posedStepSystem: " + std::to_string(posed.size()) +
                                " panels for a model of " + std::to_string(panels_.size()));
  OuterPanels lid = lid_;
  Eigen::Matrix2Xd interior = interior_points_;
  if (lid.size() > 0) {
    lid.start_E.row(0).array() += origin.x();
    lid.end_E.row(0).array() += origin.x();
    lid.centre_E.row(0).array() += origin.x();
    interior.row(0).array() += origin.x();
  }
  Eigen::MatrixXd hh_lhs, hh_src, ih_lhs, ih_src, r_lhs, r_src;
  OuterHullElements e;
  if (config_.hull_elements == HullElements::kConstant) {
    hullRankine(posed, nullptr, interior, &hh_lhs, &hh_src, &ih_lhs, &ih_src, &e);
  } else {
    const BsplineHullBasis basis = bsplineHullBasis(posed, origin);
    hullRankine(posed, &basis, interior, &hh_lhs, &hh_src, &ih_lhs, &ih_src, &e);
  }
  if (e.size() != unknownCount())
    throw std::invalid_argument("posedStepSystem: the posed panels give " +
                                std::to_string(e.size()) + " unknowns, the model has " +
                                std::to_string(unknownCount()) + " (a corner changed)");
  extendedRankine(hh_lhs, hh_src, e.point_E, ih_lhs, ih_src, lid, interior, &r_lhs, &r_src);
  return stepSystem(r_lhs, r_src, e);
}

// The source quadrature of the memory kernels: Gauss points of the hull panels, then of the
// lid panels (panel j's point g at j·ng + g), and the columns each hull point feeds: its panel
// (constant elements) or the three B-splines on it, with the basis values as weights.
struct OuterFlowModel::KernelQuadrature {
  int ns = 0, n = 0, nl = 0, nz = 0, npan = 0, ng = 0, nq = 0;
  std::vector<double> qy, qz, qw, qny, qnz;
  GaussPointColumns columns;  ///< of the hull points
};

OuterFlowModel::KernelQuadrature OuterFlowModel::kernelQuadrature() const {
  KernelQuadrature kq;
  const int ns = kq.ns = panels_.size();  // hull panels (spans)
  kq.n = unknownCount();                  // hull unknowns (columns)
  const int ng = kq.ng = config_.space_gauss_points;
  std::vector<double> gx, gw;
  gaussLegendreSymmetric(ng, &gx, &gw);
  kq.columns = gaussPointColumns(panels_, bspline_.get(), gx);  // no basis: constant panels
  kq.nl = lid_.size();
  kq.nz = kq.n + kq.nl;
  const int npan = kq.npan = ns + kq.nl;
  const int nq = kq.nq = npan * ng;
  kq.qy.resize(nq);
  kq.qz.resize(nq);
  kq.qw.resize(nq);
  kq.qny.resize(nq);
  kq.qnz.resize(nq);
  for (int j = 0; j < npan; ++j) {
    const OuterPanels& pp = j < ns ? panels_ : lid_;
    const int jj = j < ns ? j : j - ns;
    const Eigen::Vector2d a = pp.start_E.col(jj), d = pp.end_E.col(jj) - a;
    for (int g = 0; g < ng; ++g) {
      const Eigen::Vector2d q = a + 0.5 * (1.0 + gx[g]) * d;
      kq.qy[j * ng + g] = q.x();
      kq.qz[j * ng + g] = q.y();
      kq.qw[j * ng + g] = 0.5 * pp.length_m(jj) * gw[g];
      kq.qny[j * ng + g] = pp.normal_E(0, jj);
      kq.qnz[j * ng + g] = pp.normal_E(1, jj);
    }
  }
  return kq;
}

void OuterFlowModel::accumulateKernels(const KernelQuadrature& kq, const std::vector<double>& dy,
                                       const std::vector<double>& ds, int np,
                                       const std::vector<LagSample>& samples, double* dk,
                                       double* sk, int j0, int j1,
                                       std::vector<TransientGreenValue>* out_buffer) const {
  const int ns = kq.ns, n = kq.n, ng = kq.ng, nq = kq.nq, per = kq.columns.per;
  const std::vector<double>&qw = kq.qw, &qny = kq.qny, &qnz = kq.qnz, &bw = kq.columns.wt;
  const std::vector<int>& bcol = kq.columns.col;
  std::vector<TransientGreenValue>& out = *out_buffer;
  const int q0 = j0 * ng, count = j1 * ng - q0;
  for (const auto& [s, ws] : samples) {
    for (int i = 0; i < np; ++i) {
      green_.evaluateBatch(&dy[static_cast<std::size_t>(i) * nq + q0],
                           &ds[static_cast<std::size_t>(i) * nq + q0], s, count, out.data() + q0);
      for (int j = j0; j < j1; ++j) {
        if (j < ns) {
          for (int r = 0; r < per; ++r) {
            double sum_s = 0.0, sum_d = 0.0;
            for (int g = 0; g < ng; ++g) {
              const int q = j * ng + g;
              const double w = qw[q] * bw[static_cast<std::size_t>(q * per + r)];
              sum_s += w * out[q].F;
              // ∂F/∂n_Q = n_ξ ∂F/∂ξ + n_η ∂F/∂η = −n_y F_y + n_z F_z.
              sum_d += w * (qny[q] * out[q].dF_dxi() + qnz[q] * out[q].dF_deta());
            }
            // Column-major block: element (i, c) at c*np + i.
            const std::size_t c =
                static_cast<std::size_t>(bcol[static_cast<std::size_t>(j * ng * per + r)]);
            sk[c * np + i] += ws * sum_s;
            dk[c * np + i] += ws * sum_d;
          }
          continue;
        }
        // Lid panel: one layer with the kernel (∂/∂η + β ∂/∂t + α) F, kept with the
        // dipoles (its Rankine part is the dipole's alone: G0 ≡ 0 on η = 0).
        double sum_s = 0.0, sum_d = 0.0, sum_t = 0.0;
        for (int g = 0; g < ng; ++g) {
          const int q = j * ng + g;
          sum_s += qw[q] * out[q].F;
          sum_d += qw[q] * (qny[q] * out[q].dF_dxi() + qnz[q] * out[q].dF_deta());
          sum_t += qw[q] * out[q].dF_dt;
        }
        const std::size_t c = static_cast<std::size_t>(n + j - ns);
        dk[c * np + i] += ws * (sum_d + lid_beta_ * sum_t + lid_alpha_ * sum_s);
      }
    }
  }
}

void OuterFlowModel::memoryKernels(const Eigen::Matrix2Xd& field, Eigen::MatrixXd* dipole,
                                   Eigen::MatrixXd* source) const {
  const KernelQuadrature kq = kernelQuadrature();
  const int ns = kq.ns, n = kq.n, nl = kq.nl, nz = kq.nz, npan = kq.npan, nq = kq.nq;
  const int np = static_cast<int>(field.cols());
  const int K = memory_steps_;
  const double dt = config_.time_step_s;

  dipole->setZero(np, nz * (K + 1));
  source->setZero(np, n * (K + 1));
  std::vector<double> dy(static_cast<std::size_t>(np) * nq), ds(dy.size());
  for (int i = 0; i < np; ++i)
    for (int q = 0; q < nq; ++q) {
      dy[static_cast<std::size_t>(i) * nq + q] = field(0, i) - kq.qy[q];
      ds[static_cast<std::size_t>(i) * nq + q] = field(1, i) + kq.qz[q];
    }

  // Lag-k time samples (s, weight) of ∫ hat_k(s) K(s) ds (lagSamples()), accumulated into the
  // column blocks (dk, sk) of one lag, panels j0 … npan − 1 only. Every lag writes its own
  // blocks with its own scratch, so the lags of each loop below are spread over the threads.
  const int threads = config_.setup_threads;
  auto accumulate = [&](const std::vector<LagSample>& samples, double* dk, double* sk, int j0 = 0,
                        int j1 = -1) {
    std::vector<TransientGreenValue> out(nq);
    accumulateKernels(kq, dy, ds, np, samples, dk, sk, j0, j1 < 0 ? npan : j1, &out);
  };
  // Lags up to fine_kernel_time_s: the product rule, Gauss in time against the hat.
  // Beyond: the hat integral from samples at the lag and its neighbours,
  //   ∫ hat_k K ≈ Δt [K_k + (K_{k+1} − 2K_k + K_{k−1})/12]
  // (the hat's second moment; O(Δt⁵) per lag), so that the two rules agree to O(Δt⁴) at the
  // seam. Sampling the lag alone (error Δt³K″/12 per lag) left an O(Δt²) spurious damping
  // there (docs §5.5). Each sample time k₀−1 … K+1 is evaluated once into R_k, then spread.
  int first_sampled = K + 1;
  for (int k = 1; k <= K; ++k)
    if (k * dt > config_.fine_kernel_time_s + 1e-12) {
      first_sampled = k;
      break;
    }
  // The lid's columns take lid_time_gauss_points (their kernel chirps, see below).
  const int lid_gauss = config_.lid_time_gauss_points;
  const bool split = nl > 0 && lid_gauss != config_.time_gauss_points;
  const int product_lags = std::min(first_sampled, K + 1);
  parallelFor(static_cast<std::size_t>(product_lags), threads, [&](std::size_t kk) {
    const int k = static_cast<int>(kk);
    double* dk = dipole->data() + static_cast<std::size_t>(k) * np * nz;
    double* sk = source->data() + static_cast<std::size_t>(k) * np * n;
    accumulate(lagSamples(config_, k), dk, sk, 0, split ? ns : npan);
    if (split) accumulate(lagSamples(config_, k, true, lid_gauss), dk, sk, ns);
  });
  if (first_sampled > K) return;
  const int raw_count = K + 3 - first_sampled;  // lags first_sampled − 1 … K + 1
  Eigen::MatrixXd raw_d = Eigen::MatrixXd::Zero(np, static_cast<Eigen::Index>(nz) * raw_count);
  Eigen::MatrixXd raw_s = Eigen::MatrixXd::Zero(np, static_cast<Eigen::Index>(n) * raw_count);
  parallelFor(static_cast<std::size_t>(raw_count), threads, [&](std::size_t r) {
    accumulate({LagSample{(first_sampled - 1 + static_cast<int>(r)) * dt, 1.0}},
               raw_d.data() + r * np * nz, raw_s.data() + r * np * n);
  });
  for (int k = first_sampled; k <= K; ++k) {
    const int r = k - first_sampled + 1;
    const Eigen::Index cd = nz, cs = n;
    dipole->middleCols(k * cd, cd) =
        dt * (raw_d.middleCols(r * cd, cd) +
              (raw_d.middleCols((r + 1) * cd, cd) - 2.0 * raw_d.middleCols(r * cd, cd) +
               raw_d.middleCols((r - 1) * cd, cd)) / 12.0);
    source->middleCols(k * cs, cs) =
        dt * (raw_s.middleCols(r * cs, cs) +
              (raw_s.middleCols((r + 1) * cs, cs) - 2.0 * raw_s.middleCols(r * cs, cs) +
               raw_s.middleCols((r - 1) * cs, cs)) / 12.0);
  }
  // The lid's columns: the product rule at every lag, with lid_time_gauss_points. Their kernel
  // (∂/∂η + β∂/∂t + α)F from sources on η = 0 oscillates ever faster with the lag near the
  // surface; the sampled weights alias it, and the extended system then grew at coarse time
  // steps on small panels (docs/outer_flow.md §10: the 0.3 m box at Δt 0.05 s, ×1.5e3; with the
  // product rule it decays). With 3 Gauss points long memories still grew at coarse steps (the
  // 46 m section at 0.25-0.3 sqrt(B_wp/g) from 70 sqrt(B_wp/g); 4 were enough at 100, 5 at 150).
  if (nl == 0) return;
  parallelFor(static_cast<std::size_t>(K + 1 - first_sampled), threads, [&](std::size_t kk) {
    const int k = first_sampled + static_cast<int>(kk);
    double* dk = dipole->data() + static_cast<std::size_t>(k) * np * nz;
    std::fill(dk + static_cast<std::size_t>(n) * np, dk + static_cast<std::size_t>(nz) * np, 0.0);
    accumulate(lagSamples(config_, k, true, lid_gauss), dk,
               source->data() + static_cast<std::size_t>(k) * np * n, ns);
  });
}

Eigen::Ref<const Eigen::MatrixXd> OuterFlowModel::dipoleKernel(int k) const {
  const int n = unknownCount();
  return dipole_kernels_.block(0, static_cast<Eigen::Index>(k) * systemSize(), n, n);
}

Eigen::Ref<const Eigen::MatrixXd> OuterFlowModel::systemDipoleKernel(int k) const {
  const int nz = systemSize();
  return dipole_kernels_.block(0, static_cast<Eigen::Index>(k) * nz, nz, nz);
}

Eigen::Ref<const Eigen::MatrixXd> OuterFlowModel::sourceKernel(int k) const {
  const int n = unknownCount();
  return source_kernels_.block(0, static_cast<Eigen::Index>(k) * n, n, n);
}

// ------------------------------------------------------------------------------------------

OuterFlowStepper::OuterFlowStepper(std::shared_ptr<const OuterFlowModel> model)
    : model_(std::move(model)) {
  reset();
}

void OuterFlowStepper::reset() {
  const int n = model_->unknownCount();
  const int nz = model_->systemSize();
  const int K = model_->memorySteps();
  steps_ = 0;
  head_ = 0;
  x_hist_.setZero(static_cast<Eigen::Index>(2) * K * nz);
  b_hist_.setZero(static_cast<Eigen::Index>(2) * K * n);
  if (model_->config_.memory_precision == MemoryPrecision::kSingle) {
    x_hist_f_.setZero(x_hist_.size());
    b_hist_f_.setZero(b_hist_.size());
    memory_f_.setZero(nz);
  }
  tail_ = UniformTailSum(model_->memorySteps());
  memory_rhs_.setZero(nz);
  memory_stale_ = false;
  memory_now_.setZero(nz);
  stage_rhs_.setZero(nz);
  stage_x_.setZero(nz);
  stage_b_.setZero(n);
  x_now_.setZero(n);
  z_now_.setZero(nz);
  b_now_.setZero(n);
  rhs_.setZero(nz);
}

const Eigen::VectorXd& OuterFlowStepper::memoryRhs() const {
  if (memory_stale_) {
    updateMemoryRhs();
    memory_stale_ = false;
  }
  return memory_rhs_;
}

void OuterFlowStepper::updateMemoryRhs() const {
  // Memory of step n+1 (n = steps_): lags 1…K, window = z_n, z_{n−1}, …, z_{n−K+1}.
  const int n = model_->unknownCount();
  const int nz = model_->systemSize();
  const int K = model_->memorySteps();
  const Eigen::Index head = head_;
  const Eigen::Index z0 = head * nz, zl = static_cast<Eigen::Index>(nz) * K;
  const Eigen::Index b0 = head * n, bl = static_cast<Eigen::Index>(n) * K;
  if (model_->config_.memory_precision == MemoryPrecision::kSingle) {
    memory_f_.noalias() = model_->dipole_memory_f_ * x_hist_f_.segment(z0, zl);
    memory_f_.noalias() -= model_->source_memory_f_ * b_hist_f_.segment(b0, bl);
    memory_rhs_ = memory_f_.cast<double>();
  } else {
    memory_rhs_.noalias() = model_->dipole_kernels_.rightCols(zl) * x_hist_.segment(z0, zl);
    memory_rhs_.noalias() -= model_->source_kernels_.rightCols(bl) * b_hist_.segment(b0, bl);
  }
  if (model_->config_.uniform_tail) {
    // c = Σ_{m=1}^{n−K} 4 h_{n+1−m} Q_m (lags beyond K, uniform part −4/t of F; the same for
    // every collocation point, interior ones included; the lid layer's α F part adds −α Σ L x'
    // to Q, its ∂F/∂η and ∂F/∂t parts decay like t⁻³ and t⁻²).
    memory_rhs_.array() += 4.0 * tail_.value();
  }
}

OuterForceSplit OuterFlowStepper::predict(const Eigen::VectorXd* extra_normal,
                                          const OuterStepSystem* system) const {
  const OuterStepSystem& y = sys(system);
  OuterForceSplit s;
  s.memory_force = -y.pressure_to_force * memoryRhs();
  if (extra_normal != nullptr) s.memory_force += y.pressure_to_force * (y.source * (*extra_normal));
  s.added_mass = y.added_mass;
  return s;
}

Eigen::Vector3d OuterFlowStepper::advance(const Eigen::Vector3d& accel,
                                          const Eigen::VectorXd* extra_normal,
                                          const OuterStepSystem* system) {
  const OuterStepSystem& y = sys(system);
  const int n = model_->unknownCount();
  const int nz = model_->systemSize();
  const int K = model_->memorySteps();
  b_now_.noalias() = y.modes * accel;
  if (extra_normal != nullptr) b_now_ += *extra_normal;
  rhs_ = memoryRhs();
  rhs_.noalias() -= y.source * b_now_;
  z_now_ = y.lu.solve(rhs_);
  x_now_ = z_now_.head(n);
  const Eigen::Vector3d force = -y.pressure_to_force * rhs_;

  // Push into the doubled ring: new newest slot head_−1 (mod K), written twice.
  head_ = (head_ + K - 1) % K;
  for (int copy = 0; copy < 2; ++copy) {
    const Eigen::Index slot = static_cast<Eigen::Index>(head_) + copy * K;
    x_hist_.segment(slot * nz, nz) = z_now_;
    b_hist_.segment(slot * n, n) = b_now_;
    if (model_->config_.memory_precision == MemoryPrecision::kSingle) {
      x_hist_f_.segment(slot * nz, nz) = z_now_.cast<float>();
      b_hist_f_.segment(slot * n, n) = b_now_.cast<float>();
    }
  }
  if (model_->config_.uniform_tail) {
    double q = model_->elements_.flux_weights.dot(b_now_);
    if (nz > n) q -= model_->lid_alpha_ * model_->lid_.length_m.dot(z_now_.tail(nz - n));
    tail_.push(q);
  }
  ++steps_;
  memory_now_ = memory_rhs_;
  memory_stale_ = true;  // summed when first needed: in a coupled step, beside the tanks
  return force;
}

OuterForceSplit OuterFlowStepper::stageSplit(double theta, const Eigen::VectorXd* extra_normal,
                                             const OuterStepSystem* system) const {
  const OuterStepSystem& y = sys(system);
  OuterForceSplit s;
  s.memory_force.noalias() = -(1.0 - theta) * (y.pressure_to_force * memory_now_);
  s.memory_force.noalias() -= theta * (y.pressure_to_force * memoryRhs());
  if (extra_normal != nullptr) s.memory_force += y.pressure_to_force * (y.source * (*extra_normal));
  s.added_mass = y.added_mass;
  return s;
}

StagePanelValues OuterFlowStepper::stagePanels(double theta, const Eigen::VectorXd* extra_normal,
                                               const OuterStepSystem* system) const {
  const OuterStepSystem& y = sys(system);
  Eigen::VectorXd rhs = (1.0 - theta) * memory_now_ + theta * memoryRhs();
  if (extra_normal != nullptr) rhs.noalias() -= y.source * (*extra_normal);
  StagePanelValues v;
  v.phi_t = y.lu.solve(rhs).head(model_->unknownCount());
  v.accel_response = y.accel_response;
  return v;
}

Eigen::Vector3d OuterFlowStepper::stageForce(double theta, const Eigen::Vector3d& accel,
                                             const Eigen::VectorXd* extra_normal,
                                             const OuterStepSystem* system) {
  const OuterStepSystem& y = sys(system);
  stage_b_.noalias() = y.modes * accel;
  if (extra_normal != nullptr) stage_b_ += *extra_normal;
  stage_rhs_ = (1.0 - theta) * memory_now_ + theta * memoryRhs();
  stage_rhs_.noalias() -= y.source * stage_b_;
  stage_x_ = y.lu.solve(stage_rhs_);
  // f = −ρ Nᵀ W φ_S,t (pressure −ρ φ_S,t integrated against the generalised normals; the
  // lid unknowns x' carry no pressure).
  return -model_->config_.density_kg_m3 *
         (y.weighted_modes.transpose() * stage_x_.head(model_->unknownCount()));
}

OuterMemoryStability outerMemoryStability(std::shared_ptr<const OuterFlowModel> model,
                                          double duration_s) {
  const double dt = model->config().time_step_s;
  const int steps = static_cast<int>(std::floor(duration_s / dt + 1e-9));
  if (!(steps >= 10))
    throw std::invalid_argument("outerMemoryStability: duration " + formatValue(duration_s) +
                                " s is shorter than 10 time steps of " + formatValue(dt) + " s");
  const auto t0 = std::chrono::steady_clock::now();
  OuterFlowStepper stepper(std::move(model));
  const int early_from = steps / 5, early_to = 2 * steps / 5, late_from = 4 * steps / 5;
  Eigen::Array3d early = Eigen::Array3d::Zero(), late = Eigen::Array3d::Zero();
  for (int n = 1; n <= steps; ++n) {
    const Eigen::Vector3d a = n == 1 ? Eigen::Vector3d::Ones() : Eigen::Vector3d::Zero();
    const Eigen::Array3d f = stepper.advance(a).array().abs();
    if (!f.allFinite()) {  // grown past double range
      late.setConstant(std::numeric_limits<double>::infinity());
      break;
    }
    if (n > early_from && n <= early_to) early = early.max(f);
    if (n > late_from) late = late.max(f);
  }
  OuterMemoryStability r;
  r.duration_s = steps * dt;
  for (int k = 0; k < 3; ++k) {
    // A mode the section does not feel (|f| ≡ 0, e.g. a symmetric section's cross terms) has
    // no ratio.
    if (!(early[k] > 0.0) && !(late[k] > 0.0)) continue;
    const double q = early[k] > 0.0 ? late[k] / early[k] : std::numeric_limits<double>::infinity();
    if (!(q <= r.ratio)) {
      r.ratio = q;
      r.mode = k;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace svs
