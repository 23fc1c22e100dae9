// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/coupling/coupled_simulation.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace svs {

bool parseCouplingMethod(const std::string& name, CouplingMethod* out) {
  if (name == "isitimfb")
    *out = CouplingMethod::kIsitimfb;
  else if (name == "mode_decomposition")
    *out = CouplingMethod::kModeDecomposition;
  else
    return false;
  return true;
}

void CouplingConfig::validate(const std::string& p, ConfigErrors& e) const {
  e.requireAboveAtMost(p + ".tolerance", tolerance, 0.0, 1e-2, "");
  e.requireIntInRange(p + ".max_iterations", max_iterations, 1, 10000);
  e.requireAboveAtMost(p + ".initial_relaxation", initial_relaxation, 0.0, 1.0, "");
  e.requireIntInRange(p + ".threads", threads, 0, 64);
}

namespace {
// Runs f for tank k; a failure is recorded as tank k's (*failed = k) and rethrown, so that
// step() knows which tank to put on its reduced model.
template <typename F>
void attributeTo(int* failed, std::size_t k, F&& f) {
  try {
    f();
  } catch (...) {
    *failed = static_cast<int>(k);
    throw;
  }
}

const RigidBodyConfig& checked(const RigidBodyConfig& b, const CouplingConfig& c) {
  ConfigErrors e;
  c.validate("coupling", e);
  e.throwIfAny();
  return b;
}
}  // namespace

CoupledSimulation::CoupledSimulation(const RigidBodyConfig& body,
                                     const std::vector<TankConfig>& tanks, double g,
                                     const CouplingConfig& coupling)
    : body_(checked(body, coupling), g),
      g_(g),
      coupling_(coupling),
      runner_(std::make_unique<TaskRunner>(coupling.threads)) {
  tanks_.reserve(tanks.size());
  for (const TankConfig& t : tanks) {
    tanks_.emplace_back(t, g);
    tanks_.back().setParallelAssembly(runner_->threads() > 1);  // rows on the stage's threads
  }
  setState(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0);
}

void CoupledSimulation::addLoad(const std::string& name, BodyLoad load) {
  loads_.emplace_back(name, std::move(load));
}

void CoupledSimulation::addAcceleratedLoad(const std::string& name, AcceleratedLoad* flow) {
  flows_.emplace_back(name, flow);
  flow->reset(t_);
}

void CoupledSimulation::setState(const Eigen::Vector3d& q, const Eigen::Vector3d& v, double t) {
  q_ = q;
  v_ = v;
  t_ = t;
  time_base_ = t;
  dt_base_ = 0.0;
  steps_since_base_ = 0;
  steps_ = 0;
  for (auto& f : flows_) f.second->reset(t);
  tank_states_.clear();
  fallback_.assign(tanks_.size(), TankFallback());
  for (TankFlow& tk : tanks_) {
    tank_states_.push_back(tk.calmState());
    tk.setReferenceVolume(tank_states_.back());
  }
}

Eigen::Vector3d CoupledSimulation::solveModeDecomposition(const PlanarMotion& m,
                                                          const Eigen::Vector3d& rhs,
                                                          std::vector<AffineLoad>* affine) {
  // (M − Σ D_k) a = rhs + Σ f0_k.
  Eigen::Matrix3d A = body_.massMatrix(m.q[2]);
  Eigen::Vector3d b = rhs;
  for (const AffineLoad& l : *affine) {
    A -= l.df_da;
    b += l.f0;
  }
  return A.partialPivLu().solve(b);
}

Eigen::Vector3d CoupledSimulation::solveIsitimfb(double t, const PlanarMotion& m,
                                                 const Eigen::Vector3d& rhs,
                                                 const Eigen::Vector3d& guess) {
  // Fixed point a = M⁻¹ (rhs + Σ f_k(a)), each f_k(a) from one Φ_t solve of tank k, with Aitken's
  // dynamic relaxation (Irons & Tuck 1969; Küttler & Wall 2008).
  const Eigen::PartialPivLU<Eigen::Matrix3d> M(body_.massMatrix(m.q[2]));
  Eigen::Vector3d a = guess, r_prev = Eigen::Vector3d::Zero();
  double omega = coupling_.initial_relaxation;
  const auto residualOf = [&](const Eigen::Vector3d& x) {
    PlanarMotion mm = m;
    mm.a = x;
    Eigen::Vector3d f = rhs;
    for (std::size_t k = 0; k < tanks_.size(); ++k)
      f += fallback_[k].active() ? reduced_affine_[k].at(x)
                             : tanks_[k].loadsAt(TankFrame(mm, tanks_[k].config().position_B));
    for (auto& fl : flows_) f += fl.second->loadAt(t, mm);
    return Eigen::Vector3d(M.solve(f) - x);
  };
  const bool coupled = !tanks_.empty() || !flows_.empty();
  for (int it = 1; it <= coupling_.max_iterations; ++it) {
    const Eigen::Vector3d r = residualOf(a);
    const double rel = r.norm() / (a.norm() + g_);
    if (rel <= coupling_.tolerance || !coupled) {
      a += r;  // the last evaluation's fixed-point update (exact if nothing depends on a)
      stats_.iterations += it;
      stats_.max_iterations = std::max(stats_.max_iterations, it);
      stats_.max_residual = std::max(stats_.max_residual, rel);
      if (!tanks_.empty()) residualOf(a);  // store the wall pressure at the accepted a
      return a;
    }
    if (it > 1) {
      const Eigen::Vector3d dr = r - r_prev;
      const double den = dr.squaredNorm();
      if (den > 0) omega = -omega * r_prev.dot(dr) / den;
    }
    a += omega * r;
    r_prev = r;
  }
  throw CouplingError("ISITIMFB did not converge at t = " + std::to_string(t_) + " s in " +
                      std::to_string(coupling_.max_iterations) +
                      " iterations (coupling.tolerance " + formatValue(coupling_.tolerance) + ")");
}

void CoupledSimulation::evaluate(double t, const Eigen::Vector3d& q, const Eigen::Vector3d& v,
                                 const std::vector<TankState>& states,
                                 const ReducedStates& reduced_x, Derivative* d,
                                 std::vector<Eigen::Vector3d>* tank_loads) {
  PlanarMotion m;
  m.q = q;
  m.v = v;
  d->tanks.resize(tanks_.size());
  d->reduced.resize(tanks_.size());
  reduced_affine_.resize(tanks_.size());
  const bool md = coupling_.method == CouplingMethod::kModeDecomposition || coupling_.cross_check;
  const bool it = coupling_.method == CouplingMethod::kIsitimfb || coupling_.cross_check;
  // Every tank and the sea (the acceleration-independent loads and, for mode decomposition, the
  // flows' affine loads) depend on the stage state alone: they are the runner's items (one
  // per tank, then the sea), each writing its own results, summed below in a fixed order.
  // Mode decomposition's affine loads: the tanks', then the flows' (the sea's item).
  const std::size_t nt = tanks_.size();
  Eigen::Vector3d rhs;
  std::vector<AffineLoad> affine(md ? nt + flows_.size() : 0);
  std::vector<char> tank_failed(nt, 0);  // one flag per item: no shared write
  const auto items = [&](std::size_t k) {
    if (k == nt) {
      rhs = body_.inertialAndWeightLoad(q[2], v[2]);
      for (const auto& l : loads_) rhs += l.second(t, m);
      if (md)
        for (std::size_t f = 0; f < flows_.size(); ++f)
          affine[nt + f] = flows_[f].second->affineLoad(t, m);
    } else if (fallback_[k].active()) {
      // On the reduced model: the surface markers stand still within the step (they are
      // rebuilt from the modes after it); the load is the model's.
      TankStateRate& r = d->tanks[k];  // zeroed in place (no allocation per stage)
      r.markers.setZero(2, states[k].markers.cols());
      r.phi.setZero(states[k].phi.size());
      r.absorbed_power = r.wall_power = 0.0;
      reduced_affine_[k] = fallback_[k].model().loads(reduced_x[k], m);
    } else {
      try {
        tanks_[k].evaluate(states[k], TankFrame(m, tanks_[k].config().position_B), &d->tanks[k]);
      } catch (...) {
        tank_failed[k] = 1;
        throw;
      }
    }
  };
  try {
    runner_->run(nt + 1, items);
  } catch (...) {
    // The runner rethrows the lowest item's exception: the first failed tank's, if any.
    const auto first = std::find(tank_failed.begin(), tank_failed.end(), 1);
    if (first != tank_failed.end()) failed_tank_ = static_cast<int>(first - tank_failed.begin());
    throw;
  }

  Eigen::Vector3d a_md = Eigen::Vector3d::Zero(), a_it = Eigen::Vector3d::Zero();
  if (md) {
    for (std::size_t k = 0; k < nt; ++k)
      affine[k] = fallback_[k].active()
                      ? reduced_affine_[k]
                      : tanks_[k].loads(TankFrame(m, tanks_[k].config().position_B));
    a_md = solveModeDecomposition(m, rhs, &affine);
  }
  // ISITIMFB starts from the previous stage's acceleration (never from the mode-decomposition
  // answer, so the cross-check is a real one).
  if (it) a_it = solveIsitimfb(t, m, rhs, a_);
  const Eigen::Vector3d a = coupling_.method == CouplingMethod::kIsitimfb ? a_it : a_md;
  if (md && it)
    stats_.max_cross_check_difference =
        std::max(stats_.max_cross_check_difference, (a_it - a_md).norm() / (a.norm() + g_));
  ++stats_.stages;
  PlanarMotion ma = m;
  ma.a = a;
  for (std::size_t k = 0; k < tanks_.size(); ++k) {
    const TankFrame frame(ma, tanks_[k].config().position_B);
    if (fallback_[k].active()) {
      d->reduced[k] = fallback_[k].model().rate(reduced_x[k], ma);
      if (tank_loads) tank_loads->push_back(reduced_affine_[k].at(a));
      continue;
    }
    if (coupling_.method == CouplingMethod::kModeDecomposition)
      tanks_[k].commitAcceleration(frame, a);  // wall pressure at the accepted a
    const Eigen::Vector3d f = md ? affine[k].at(a) : tanks_[k].loadsAt(frame);
    d->tanks[k].wall_power = tanks_[k].wallPower();  // at the accepted a
    attributeTo(&failed_tank_, k, [&] { tanks_[k].checkLiquidLoad(frame, a, f); });
    if (tank_loads) tank_loads->push_back(f);
  }
  if (tank_loads)
    for (std::size_t f = 0; f < flows_.size(); ++f)
      tank_loads->push_back(md ? affine[tanks_.size() + f].at(a) : flows_[f].second->loadAt(t, ma));
  a_ = a;
  d->dq = v;
  d->dv = a;
}

void CoupledSimulation::tryStep(double dt) {
  const double c[4] = {0.0, 0.5, 0.5, 1.0};
  std::vector<TankState> stage(tank_states_.size());
  for (std::size_t k = 0; k < tanks_.size(); ++k)
    if (!fallback_[k].active()) tanks_[k].setBreakingAbsorber(tank_states_[k], t_, dt);
  const ReducedStates x0 = reducedStates();
  ReducedStates xs = x0;
  for (int s = 0; s < 4; ++s) {
    Eigen::Vector3d q = q_, v = v_;
    const std::vector<TankState>* st = &tank_states_;
    if (s > 0) {
      q += c[s] * dt * k_[s - 1].dq;
      v += c[s] * dt * k_[s - 1].dv;
      for (std::size_t k = 0; k < stage.size(); ++k) {
        stage[k].markers = tank_states_[k].markers + c[s] * dt * k_[s - 1].tanks[k].markers;
        stage[k].phi = tank_states_[k].phi + c[s] * dt * k_[s - 1].tanks[k].phi;
        if (fallback_[k].active()) xs[k] = x0[k] + c[s] * dt * k_[s - 1].reduced[k];
      }
      st = &stage;
    }
    evaluate(t_ + c[s] * dt, q, v, *st, xs, &k_[s]);
  }
  for (std::size_t k = 0; k < fallback_.size(); ++k)
    if (fallback_[k].active())
      fallback_[k].state() += dt / 6.0 *
                       (k_[0].reduced[k] + 2 * k_[1].reduced[k] + 2 * k_[2].reduced[k] +
                        k_[3].reduced[k]);
  q_ += dt / 6.0 * (k_[0].dq + 2 * k_[1].dq + 2 * k_[2].dq + k_[3].dq);
  v_ += dt / 6.0 * (k_[0].dv + 2 * k_[1].dv + 2 * k_[2].dv + k_[3].dv);
  for (std::size_t k = 0; k < tank_states_.size(); ++k) {
    TankState& s = tank_states_[k];
    s.markers += dt / 6.0 *
                 (k_[0].tanks[k].markers + 2 * k_[1].tanks[k].markers + 2 * k_[2].tanks[k].markers +
                  k_[3].tanks[k].markers);
    s.phi +=
        dt / 6.0 *
        (k_[0].tanks[k].phi + 2 * k_[1].tanks[k].phi + 2 * k_[2].tanks[k].phi + k_[3].tanks[k].phi);
    tanks_[k].accountStageEnergies(dt, k_[0].tanks[k], k_[1].tanks[k], k_[2].tanks[k],
                                   k_[3].tanks[k]);
  }
  t_ += dt;
  ++steps_;
  for (std::size_t k = 0; k < tank_states_.size(); ++k) {
    if (fallback_[k].active()) continue;
    attributeTo(&failed_tank_, k, [&] { tanks_[k].enforceConstraints(&tank_states_[k], t_); });
    if (steps_ % tanks_[k].config().numerics.regrid_interval == 0)
      tanks_[k].regrid(&tank_states_[k]);
  }
}

PlanarMotion CoupledSimulation::motion() const {
  PlanarMotion m;
  m.q = q_;
  m.v = v_;
  m.a = a_;
  return m;
}

CoupledSimulation::ReducedStates CoupledSimulation::reducedStates() const {
  ReducedStates x(fallback_.size(), ReducedTankModel::State::Zero());
  for (std::size_t k = 0; k < fallback_.size(); ++k) x[k] = fallback_[k].state();
  return x;
}

void CoupledSimulation::step(double dt) {
  // The tank drivers' recovery policy (stepWithRecovery). A non-converged ISITIMFB stage is a
  // NonRecoverableStepError: reported at once, not smoothed away.
  const Eigen::Vector3d q0 = q_, v0 = v_;
  const std::vector<TankState> s0 = tank_states_;
  const double t0 = t_;
  const long n0 = steps_;
  std::function<void(bool)> recover;
  if (!tanks_.empty())
    recover = [&](bool dissipate) {
      for (std::size_t k = 0; k < tanks_.size(); ++k)
        if (!fallback_[k].active()) tanks_[k].recover(&tank_states_[k], t_, dissipate);
    };
  for (auto& f : flows_) f.second->beginStep(t0, dt);
  // Within every tank's explicit stability limit (apparent gravity from the last vertical
  // acceleration, roll neglected): equal sub-steps of the whole coupled step, and those split
  // again on a recovery.
  int base = 1;
  const double gravity_scale = 1.0 + std::abs(a_[1]) / g_;
  for (std::size_t k = 0; k < tanks_.size(); ++k)
    if (!fallback_[k].active())
      base = std::max(base, tanks_[k].stabilitySubsteps(dt, tank_states_[k], gravity_scale));
  const Eigen::Vector3d a0 = a_;
  std::vector<TankFlow::AttemptState> attempt0;  // put back before a redone attempt
  for (const TankFlow& tk : tanks_) attempt0.push_back(tk.attemptState());
  // "No dead ends": a tank whose BEM still fails after the recoveries continues on its
  // reduced model (TankFallback: from the start of the last accepted step), and the step is
  // redone (each tank switches at most once per step).
  for (;;) {
    // An attempt changes only the reduced tanks' modal states (switches and returns happen
    // between attempts and after the step).
    const ReducedStates x0 = reducedStates();
    failed_tank_ = -1;
    try {
      stepWithRecovery(
          dt, base, [&](double h) { tryStep(h); },
          [&] {
            q_ = q0;
            v_ = v0;
            a_ = a0;
            tank_states_ = s0;
            for (std::size_t k = 0; k < tanks_.size(); ++k)
              tanks_[k].restoreAttemptState(attempt0[k]);
            for (std::size_t k = 0; k < fallback_.size(); ++k) fallback_[k].state() = x0[k];
            t_ = t0;
            steps_ = n0;
          },
          recover, "vessel", t0);
      break;
    } catch (const NonRecoverableStepError&) {
      throw;
    } catch (const std::exception& e) {
      const int k = failed_tank_;
      if (k < 0) throw;
      const auto kk = static_cast<std::size_t>(k);
      if (fallback_[kk].active() || tanks_[kk].config().fallback == TankFallbackMode::kStop) throw;
      fallback_[kk].switchToReduced(&tanks_[kk], tank_states_[kk], motion(), t_, e.what());
    }
  }
  steps_ = n0 + 1;
  for (std::size_t k = 0; k < fallback_.size(); ++k) fallback_[k].acceptedStep(s0[k], dt);
  // The time is the last rebase plus a count of equal steps, not a running sum: summing 0.05 s
  // drifted 5e-8 s from n·dt in 13 074 s (a 24 h soak), past the outer flow's check of its
  // memory's time (steps·dt, to 1e-6 dt).
  if (dt != dt_base_) {
    time_base_ = t0;
    dt_base_ = dt;
    steps_since_base_ = 0;
  }
  t_ = time_base_ + static_cast<double>(++steps_since_base_) * dt_base_;
  for (TankFlow& tk : tanks_) tk.accountInflow(dt);  // once per accepted step
  // The reduced tanks' surfaces and returns, and the flows' memory, with the acceleration of
  // the last stage (at t0 + dt, from the RK4 stage state, O(dt³) from the final one).
  const PlanarMotion m = motion();
  for (std::size_t k = 0; k < fallback_.size(); ++k)
    fallback_[k].afterStep(&tanks_[k], m, dt, t_, &tank_states_[k]);
  for (auto& f : flows_) f.second->endStep(t_, m);
}

CoupledSimulation::Checkpoint CoupledSimulation::checkpoint() const {
  Checkpoint c;
  c.q = q_;
  c.v = v_;
  c.a = a_;
  c.t = t_;
  c.time_base = time_base_;
  c.dt_base = dt_base_;
  c.steps_since_base = steps_since_base_;
  c.steps = steps_;
  c.stats = stats_;
  c.tank_states = tank_states_;
  c.fallback = fallback_;
  for (const TankFlow& tk : tanks_) c.tanks.push_back(tk.checkpoint());
  return c;
}

void CoupledSimulation::restore(const Checkpoint& c) {
  if (c.tanks.size() != tanks_.size())
    throw std::invalid_argument("checkpoint of a simulation with " +
                                std::to_string(c.tanks.size()) + " tanks, this one has " +
                                std::to_string(tanks_.size()));
  q_ = c.q;
  v_ = c.v;
  a_ = c.a;
  t_ = c.t;
  time_base_ = c.time_base;
  dt_base_ = c.dt_base;
  steps_since_base_ = c.steps_since_base;
  steps_ = c.steps;
  stats_ = c.stats;
  tank_states_ = c.tank_states;
  fallback_ = c.fallback;
  for (std::size_t k = 0; k < tanks_.size(); ++k) tanks_[k].restore(c.tanks[k]);
}

std::vector<std::pair<std::string, Eigen::Vector3d>> CoupledSimulation::loadBreakdown() {
  std::vector<std::pair<std::string, Eigen::Vector3d>> out;
  Derivative d;
  std::vector<Eigen::Vector3d> tank_loads;
  // The stage changes nothing the run goes on from: the last acceleration (the next step's
  // ISITIMFB guess and sub-step count) and each tank's lagged wall pressure are put back, so
  // a run is the same whatever its output interval. The next step's first stage is at this
  // state, and each tank gives it this stage's solution again (TankFlow::evaluate).
  const Eigen::Vector3d a0 = a_;
  std::vector<TankFlow::AttemptState> attempt0;
  for (const TankFlow& tk : tanks_) attempt0.push_back(tk.attemptState());
  const auto putBack = [&] {
    a_ = a0;
    for (std::size_t k = 0; k < tanks_.size(); ++k) tanks_[k].restoreAttemptState(attempt0[k]);
  };
  try {
    evaluate(t_, q_, v_, tank_states_, reducedStates(), &d, &tank_loads);
  } catch (...) {
    putBack();
    throw;
  }
  putBack();
  PlanarMotion m;
  m.q = q_;
  m.v = v_;
  for (const auto& l : loads_) out.emplace_back(l.first, l.second(t_, m));
  for (std::size_t k = 0; k < tanks_.size(); ++k)
    out.emplace_back("tank." + tanks_[k].config().name, tank_loads[k]);
  for (std::size_t f = 0; f < flows_.size(); ++f)
    out.emplace_back(flows_[f].first, tank_loads[tanks_.size() + f]);
  out.emplace_back("weight", body_.inertialAndWeightLoad(q_[2], 0.0));
  return out;
}

}  // namespace svs
