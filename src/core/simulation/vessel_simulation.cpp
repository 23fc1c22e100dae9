// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/simulation/vessel_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace svs {

struct VesselSimulation::Checkpoint {
  const VesselSimulation* owner = nullptr;
  long steps = 0;
  IncidentWaveField waves;
  Eigen::Vector3d wrench = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_wrench = Eigen::Vector3d::Zero();
  std::vector<PrescribedTankSimulation::Checkpoint> prescribed;
  std::unique_ptr<CoupledSimulation::Checkpoint> coupled;
  std::unique_ptr<HullHydrodynamics::Checkpoint> sea;
  BallastControl ballast;
  std::vector<double> inflow, applied;
};

VesselSimulation::VesselSimulation(const ScenarioConfig& scenario) : scenario_(scenario) {
  build();
  initial_ = checkpoint();  // reset() returns here without rebuilding the outer-flow kernels
}

VesselSimulation::~VesselSimulation() = default;

std::vector<std::string> VesselSimulation::warnings() const {
  std::vector<std::string> out;
  const double dt = scenario_.time_step_s;
  for (int k = 0; k < numTanks(); ++k) {
    const TankConfig& c = tankConfig(k);
    const TankFlow& flow = coupled_ ? coupled_->tank(k)
                                    : prescribed_[static_cast<std::size_t>(k)]->flow();
    // Rounded down to 3 significant digits: the advice stays true as printed.
    const double raw = flow.stableTimeStep();
    const double limit = roundDownToSignificantDigits(raw, 3);
    if (dt <= raw) continue;
    out.push_back("tanks." + std::to_string(k) + " ('" + c.name + "'): simulation.time_step " +
                  formatValue(dt) + " s is above the tank's explicit stability limit " +
                  formatValue(limit) + " s (" + std::to_string(c.numerics.free_surface_nodes) +
                  " free-surface markers over " + formatValue(c.breadth_m) +
                  " m), so every step is split into at least " +
                  std::to_string(static_cast<int>(std::ceil(dt / raw))) +
                  " sub-steps; to avoid that, set simulation.time_step <= " + formatValue(limit) +
                  " s or fewer markers (tanks." + std::to_string(k) +
                  ".numerics.free_surface_nodes: the limit grows as their spacing's square root)");
  }
  return out;
}

void VesselSimulation::build() {
  const VesselScenario& v = scenario_.vessel;
  waves_ = IncidentWaveField(scenario_.waves, 0.0);
  wrench_ = v.constant_wrench;
  body_wrench_.setZero();
  ballast_ = BallastControl(v);
  inflow_.assign(v.tanks.size(), 0.0);
  applied_.assign(v.tanks.size(), 0.0);
  if (v.body.motion == BodyMotionMode::kPrescribed) {
    motion_ = PrescribedMotion(v.body.prescribed);
    for (const TankConfig& t : v.tanks)
      prescribed_.push_back(
          std::make_unique<PrescribedTankSimulation>(t, scenario_.gravity_m_s2, motion_));
    return;
  }
  coupled_ = std::make_unique<CoupledSimulation>(v.body.rigid, v.tanks, scenario_.gravity_m_s2,
                                                 v.coupling);
  const MooringConfig mooring = v.mooring;
  coupled_->addLoad("mooring",
                    [mooring](double, const PlanarMotion& m) { return mooring.load(m.q, m.v); });
  const double bl = v.body.roll_linear_damping, bq = v.body.roll_quadratic_damping;
  coupled_->addLoad("roll_damping", [bl, bq](double, const PlanarMotion& m) {
    return Eigen::Vector3d(0, 0, -bl * m.v[2] - bq * m.v[2] * std::abs(m.v[2]));
  });
  // Earth-axes part plus the body-axes part turned by the stage's roll: F_E = R_EB(α) F_B
  // (docs/notation.md; the moment about x is the same in both frames).
  const Eigen::Vector3d* wrench = &wrench_;
  const Eigen::Vector3d* body_wrench = &body_wrench_;
  coupled_->addLoad("control", [wrench, body_wrench](double, const PlanarMotion& m) {
    const double c = std::cos(m.q[2]), s = std::sin(m.q[2]);
    const Eigen::Vector3d& b = *body_wrench;
    return Eigen::Vector3d(*wrench + Eigen::Vector3d(c * b[0] - s * b[1], s * b[0] + c * b[1], b[2]));
  });
  if (v.outer_flow_enabled) {
    // The sea: hydrostatics and Froude–Krylov on the body-exact wetted surface, the scattered
    // + radiated part from the outer flow (docs/coupled_vessel.md).
    sea_ = std::make_unique<HullHydrodynamics>(v.sea, &waves_);
    if (v.outer_stability_check) checkOuterStability();
    HullHydrodynamics* sea = sea_.get();
    coupled_->addLoad("hydrostatic", [sea](double t, const PlanarMotion& m) {
      return sea->pressureLoads(t, m.q).hydrostatic;
    });
    coupled_->addLoad("froude_krylov", [sea](double t, const PlanarMotion& m) {
      const FroudeKrylovLoad& fk = sea->pressureLoads(t, m.q).froude_krylov;
      return Eigen::Vector3d(fk.linear + fk.quadratic);
    });
    coupled_->addAcceleratedLoad("radiation_diffraction", sea);
  }
  coupled_->setState(v.body.initial, Eigen::Vector3d::Zero(), 0.0);
}

void VesselSimulation::checkOuterStability() {
  const OuterFlowConfig& c = sea_->outerModel().config();
  // Cut off: 20 memory lengths, 200 … 10000 steps: the growth seen on the default barge
  // (e-folding ≈ 30 s at T_mem = 7.5 s) and the LNG section (T_mem = 75 s) shows within that
  // (docs §10). With the Bohman window (passive, §4.1) the test is a confirmation over 10 memory
  // lengths, 200 … 4000 steps: its default memory is 2.8× longer and every windowed case measured
  // decayed (docs/stability_matrix.md).
  const bool windowed = c.memory_window != MemoryWindow::kNone;
  const double duration = std::clamp((windowed ? 10.0 : 20.0) * c.memory_length_s,
                                     200 * c.time_step_s, (windowed ? 4000 : 10000) * c.time_step_s);
  stability_ = outerMemoryStability(sea_->sharedOuterModel(), duration);
  if (!stability_.grows()) return;
  const char* modes[3] = {"sway", "heave", "roll"};
  const double sb = sea_->upright().froudeTime(c.gravity_m_s2);
  char figures[160];
  std::snprintf(figures, sizeof figures,
                "; here the time step is %.2g sqrt(B_wp/g) and a memory of %.3g sqrt(B_wp/g)",
                c.time_step_s / sb, c.memory_length_s / sb);
  const std::string growth = "its free response to an impulse grows by a factor " +
                             formatValue(stability_.ratio) + " in " + modes[stability_.mode] +
                             " over " + formatValue(stability_.duration_s) + " s";
  ConfigErrors e;
  if (!windowed) {
    // Measured (docs/stability_matrix.md): cut off without a window, memories under
    // 15-25 sqrt(B_wp/g) grow on every hull, with the lid at full scale long ones at coarse steps.
    e.add("outer_flow.memory_length",
          "value " + formatValue(c.memory_length_s) + " s makes the outer flow unstable on its "
          "own: " + growth + " (docs/outer_flow.md §4.1, §10); outer_flow.stability_check: false "
          "skips this test" + figures + ". Cut off without a window, memories under 15-25 "
          "sqrt(B_wp/g) grow on every hull measured, and with the extended lid on the 46 m LNG "
          "section also long memories at time steps above 0.2 sqrt(B_wp/g); "
          "outer_flow.memory_window: bohman (the default) decayed in every case measured "
          "(docs/stability_matrix.md)");
  } else {
    // Windowed (docs/stability_matrix.md, constant and B-spline elements, the vessel
    // quadrature): every memory of 10-200 sqrt(B_wp/g) decayed at every step the schema allows
    // (up to kMaxOuterTimeStepScale sqrt(B_wp/g)) on the three hulls measured, with and
    // without the lid. A growth here is outside what was measured.
    e.add("simulation.time_step",
          "value " + formatValue(c.time_step_s) +
              " s makes the outer flow unstable on its own: " + growth + figures +
              ". With the Bohman memory window every memory of 10-200 "
              "sqrt(B_wp/g) decayed at every step up to the allowed " +
              formatValue(kMaxOuterTimeStepScale) +
              " sqrt(B_wp/g) on the 0.3 m, 3 m and 46 m hulls measured (docs/stability_matrix.md), "
              "so these numerics are outside that: a smaller time step, a shorter "
              "outer_flow.memory_length, or outer_flow.irregular_frequency_removal: none; "
              "outer_flow.stability_check: false skips this test");
  }
  e.throwIfAny();
}

void VesselSimulation::step() {
  const double dt = scenario_.time_step_s;
  // The pumps' step starts at steps_·dt (as the offline runner's n·dt did), not at the
  // integrator's running sum of dt.
  ballast_.beginStep(steps_ * dt, dt, [this](int k, double q) { return setInflow(k, q); });
  applied_ = inflow_;
  for (auto& p : prescribed_) p->step(dt);
  if (coupled_) coupled_->step(dt);
  ballast_.endStep(dt);
  ++steps_;
}

double VesselSimulation::time() const {
  if (coupled_) return coupled_->time();
  return steps_ * scenario_.time_step_s;
}

Eigen::Vector3d VesselSimulation::pose() const {
  return coupled_ ? coupled_->pose() : motion_.at(time()).q;
}

Eigen::Vector3d VesselSimulation::velocity() const {
  return coupled_ ? coupled_->velocity() : motion_.at(time()).v;
}

Eigen::Vector3d VesselSimulation::acceleration() const {
  return coupled_ ? coupled_->acceleration() : motion_.at(time()).a;
}

void VesselSimulation::setSeaState(const SeaStateConfig& sea) { waves_.setSeaState(sea, time()); }

namespace {
void checkWrench(const Eigen::Vector3d& w, const char* what) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(w[i]) || std::abs(w[i]) > 1e12)
      throw std::invalid_argument(std::string(what) + (i == 0   ? " fy"
                                                       : i == 1 ? " fz"
                                                                : " mx") +
                                  ": value " + formatValue(w[i]) +
                                  " is outside the allowed range [-1e12, 1e12] " +
                                  (i == 2 ? "N m/m" : "N/m"));
}
}  // namespace

void VesselSimulation::setControlWrench(const Eigen::Vector3d& w) {
  checkWrench(w, "control wrench");
  wrench_ = w;
}

void VesselSimulation::setBodyControlWrench(const Eigen::Vector3d& w) {
  checkWrench(w, "body-axes control wrench");
  body_wrench_ = w;
}

double VesselSimulation::setInflow(int k, double flow) {
  const double got = tank(k).setInflow(flow, tankState(k), scenario_.time_step_s);
  inflow_[static_cast<std::size_t>(k)] = got;
  return got;
}

void VesselSimulation::commandPump(int k, double flow) {
  const TankConfig& c = tankConfig(k);
  const double range = maxPumpFlow(k);
  if (!std::isfinite(flow) || std::abs(flow) > range)
    throw std::invalid_argument("pump command of tank '" + c.name + "': value " +
                                formatValue(flow) + " m^2/s is outside the allowed range [" +
                                formatValue(-range) + ", " + formatValue(range) +
                                "] (0.1 breadth sqrt(g height) of the tank)");
  ballast_.command(k, flow);
}

double VesselSimulation::maxPumpFlow(int k) const {
  return tankConfig(k).maxPumpFlow(scenario_.gravity_m_s2);
}

void VesselSimulation::releasePump(int k) {
  tankConfig(k);
  ballast_.release(k);
}

double VesselSimulation::appliedPumpFlow(int k) const {
  tankConfig(k);
  return applied_[static_cast<std::size_t>(k)];
}

const TankConfig& VesselSimulation::tankConfig(int k) const {
  if (k < 0 || k >= numTanks())
    throw std::out_of_range("tank index " + std::to_string(k) + " is outside [0, " +
                            std::to_string(numTanks()) + ")");
  return scenario_.vessel.tanks[static_cast<std::size_t>(k)];
}

const TankState& VesselSimulation::tankState(int k) const {
  tankConfig(k);
  return coupled_ ? coupled_->tankState(k) : prescribed_[static_cast<std::size_t>(k)]->state();
}

TankFlow& VesselSimulation::tank(int k) {
  tankConfig(k);
  return coupled_ ? coupled_->tank(k) : prescribed_[static_cast<std::size_t>(k)]->flow();
}

bool VesselSimulation::onReducedModel(int k) const {
  tankConfig(k);
  return coupled_ ? coupled_->onReducedModel(k)
                  : prescribed_[static_cast<std::size_t>(k)]->onReducedModel();
}

TankDiagnostics VesselSimulation::tankDiagnostics(int k) {
  if (coupled_ && coupled_->onReducedModel(k))
    return coupled_->fallback(k).diagnostics(coupled_->tank(k));
  if (coupled_) {
    PlanarMotion m;
    m.q = coupled_->pose();
    m.v = coupled_->velocity();
    return coupled_->tank(k).diagnostics(coupled_->tankState(k),
                                         TankFrame(m, tankConfig(k).position_B));
  }
  tankConfig(k);
  return prescribed_[static_cast<std::size_t>(k)]->diagnostics();
}

std::vector<std::pair<std::string, Eigen::Vector3d>> VesselSimulation::loads() {
  if (coupled_) return coupled_->loadBreakdown();
  std::vector<std::pair<std::string, Eigen::Vector3d>> out;
  for (auto& p : prescribed_)
    out.emplace_back("tank." + p->flow().config().name, p->loads().at(motion_.at(time()).a));
  return out;
}

TankDiagnostics VesselSimulation::tankDiagnosticsAfterLoads(int k) {
  if (coupled_) return tankDiagnostics(k);
  auto& p = prescribed_[static_cast<std::size_t>(k)];
  if (p->onReducedModel()) return p->diagnostics();
  return p->flow().diagnostics(p->state(), TankFrame(motion_.at(time()), tankConfig(k).position_B));
}

std::shared_ptr<const VesselSimulation::Checkpoint> VesselSimulation::checkpoint() const {
  auto c = std::make_shared<Checkpoint>();
  c->owner = this;
  c->steps = steps_;
  c->waves = waves_;
  c->wrench = wrench_;
  c->body_wrench = body_wrench_;
  for (const auto& p : prescribed_) c->prescribed.push_back(p->checkpoint());
  if (coupled_) c->coupled = std::make_unique<CoupledSimulation::Checkpoint>(coupled_->checkpoint());
  if (sea_) c->sea = std::make_unique<HullHydrodynamics::Checkpoint>(sea_->checkpoint());
  c->ballast = ballast_;
  c->inflow = inflow_;
  c->applied = applied_;
  return c;
}

void VesselSimulation::restore(const Checkpoint& c) {
  if (c.owner != this)
    throw std::invalid_argument("checkpoint of another simulation (restore only into the "
                                "simulation that made it)");
  steps_ = c.steps;
  waves_ = c.waves;
  wrench_ = c.wrench;
  body_wrench_ = c.body_wrench;
  for (std::size_t k = 0; k < prescribed_.size(); ++k) prescribed_[k]->restore(c.prescribed[k]);
  if (coupled_) coupled_->restore(*c.coupled);
  if (sea_) sea_->restore(*c.sea);
  ballast_ = c.ballast;
  inflow_ = c.inflow;
  applied_ = c.applied;
}

void VesselSimulation::reset() { restore(*initial_); }

}  // namespace svs
