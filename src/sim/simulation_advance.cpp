#include <algorithm>
#include <cmath>

#include "tau4d/core/parallel.hpp"
#include "tau4d/guidance/feedback_law.hpp"
#include "tau4d/guidance/terminal_polynomial.hpp"
#include "tau4d/sim/command_limit.hpp"
#include "tau4d/sim/simulation_stages.hpp"

namespace tau4d {

namespace {

constexpr std::size_t kGrain = 64;

/// Whether the terminal plan from UAV i's state (§1.8) keeps the vehicle's limits to the waypoint
/// at the sample steps of h s: then the hold flies it and lands exactly; otherwise the UAV goes on
/// flying the law within its limits, and the arrival misses by what the limits cost.
bool lands_within_limits(const SimulationState& st, std::size_t i, double h) {
  const Scenario& sc = st.scenario;
  const UavView& u = st.views[i];
  const TerminalPolynomial landing(u.state, u.goal);
  if (sc.j_max && landing.jerk_bound() > *sc.j_max) return false;
  if (!sc.a_max) return true;
  for (double t = u.state.time + h; t < u.goal.time + h; t += h) {
    if (landing.evaluate(t).acceleration.norm() > *sc.a_max) return false;
  }
  return true;
}

/// Whether UAV i flies its closed form over the step: near its waypoint (held open-loop), with
/// the repulsion off, or with nothing (UAV, obstacle, geofence wall) close enough to push it.
bool flies_free(const SimulationState& st, std::size_t i, double t, double h) {
  const SimulationConfig& cfg = st.config;
  const UavView& u = st.views[i];
  const UavRuntime& rt = st.runtime[i];
  const double leg = u.goal.time - u.leg_start_time;
  const bool hold = u.goal.time - t <= hold_window(leg, cfg) + kInstantTolerance;
  if (rt.terminal && hold) return rt.plan_fresh || lands_within_limits(st, i, h);
  if (rt.onset.active(t + kInstantTolerance)) return false;  // catching up with the law (§1.8)
  if (cfg.repulsion != RepulsionMode::kAcceleration || hold) return true;
  const Scenario& sc = st.scenario;
  const double vi = u.state.velocity.norm();
  for (const std::size_t j : rt.nearby) {
    const double margin = 1.5 * h * (vi + st.views[j].state.velocity.norm()) + 0.1;
    if ((st.views[j].state.position - u.state.position).norm() < sc.r_avoid + margin) return false;
  }
  for (const std::size_t o : rt.nearby_obstacles) {
    if (clearance(u.state.position, sc.obstacles[o]) < sc.r_avoid + 1.5 * h * vi + 0.1)
      return false;
  }
  if (cfg.apf.wall_range > 0.0) {
    const Vec3 to_faces =
        (u.state.position - sc.space.min).cwiseMin(sc.space.max - u.state.position);
    if (to_faces.minCoeff() < cfg.apf.wall_range + 1.5 * h * vi + 0.1) return false;
  }
  return true;
}

/// The share of F_rep that UAV i flies at t: 1, except with smooth onsets in the terminal phase,
/// where it fades out smoothly towards the open-loop hold (§1.8), so that the switch to the
/// closed form does not step the acceleration.
double repulsion_share(const SimulationState& st, std::size_t i, double t) {
  if (!st.smooth) return 1.0;
  const UavView& u = st.views[i];
  const double leg = u.goal.time - u.leg_start_time, t_go = u.goal.time - t;
  const double hold = hold_window(leg, st.config);
  const double terminal = terminal_phase(leg, st.config.smoothing);
  if (t_go >= terminal) return 1.0;
  if (t_go <= hold || terminal <= hold) return 0.0;
  const double x = (t_go - hold) / (terminal - hold);
  return x * x * (3.0 - 2.0 * x);
}

struct Stage {
  Vec3 p, v;
};

/// Where UAV j is predicted at t + tau from its broadcast state at t: constant acceleration
/// (the information model of docs/ALGORITHMS.md §5.9, the same in a fleet of processes).
Vec3 predicted_position(const KinematicState& s, double tau) {
  return s.position + tau * s.velocity + 0.5 * tau * tau * s.acceleration;
}

/// The RK4 rule over [t, t1] for UAV i alone: the feedback law (Eq. 6) plus the governed
/// repulsion of its step's candidates, predicted from their states at t. In the terminal phase the
/// law is the terminal polynomial from the state at t with the repulsion's share taken out of its
/// acceleration (§1.8): the law flies what the vehicle does, the repulsion comes on top.
class Rk4Step {
 public:
  Rk4Step(const SimulationState& st, std::size_t i, double t)
      : st_(st), i_(i), t_(t), u_(st.views[i]), rt_(st.runtime[i]) {
    for (const std::size_t j : rt_.nearby) {
      if (st.views[j].active) neighbours_.push_back(j);
    }
    others_.resize(neighbours_.size());
    if (rt_.terminal) {
      KinematicState start = u_.state;
      start.acceleration -= push(t, {start.position, start.velocity});
      terminal_law_ = TerminalPolynomial(start, u_.goal);
    }
  }

  Stage run(double h) {
    // The feedback law's gains grow like 1/(k·T_go): keep k·T_go/hs ≥ 4 for RK4's stability.
    const double stiffness = u_.k.minCoeff() * (u_.goal.time - t_);
    const int substeps = std::clamp(static_cast<int>(std::ceil(4.0 * h / stiffness)),
                                    std::max(1, st_.config.integration_substeps), 256);
    const double hs = h / substeps;
    Stage y{u_.state.position, u_.state.velocity};
    for (int sub = 0; sub < substeps; ++sub) {
      const double ts = t_ + sub * hs;
      const Stage k1 = derivative(ts, y);
      const Stage k2 = derivative(ts + 0.5 * hs, {y.p + 0.5 * hs * k1.p, y.v + 0.5 * hs * k1.v});
      const Stage k3 = derivative(ts + 0.5 * hs, {y.p + 0.5 * hs * k2.p, y.v + 0.5 * hs * k2.v});
      const Stage k4 = derivative(ts + hs, {y.p + hs * k3.p, y.v + hs * k3.v});
      y.p += hs / 6.0 * (k1.p + 2.0 * k2.p + 2.0 * k3.p + k4.p);
      y.v += hs / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
    }
    return y;
  }

  /// The commanded acceleration at ts in state s: the law plus the governed repulsion, limited.
  Vec3 command(double ts, const Stage& s) {
    const Scenario& sc = st_.scenario;
    // In an onset window the command catches up at the onset's jerk (j_max, or onset_jerk).
    const std::optional<double> jerk =
        rt_.onset.active(ts) ? std::optional<double>(st_.onset_jerk) : sc.j_max;
    const std::optional<double> v_max =
        sc.a_max || sc.j_max ? std::optional<double>(sc.v_max) : std::nullopt;
    return limit_command(law(ts, s) + push(ts, s), s.v, rt_.previous.acceleration,
                         ts - rt_.previous.time, {v_max, sc.a_max, jerk});
  }

 private:
  Stage derivative(double ts, const Stage& s) { return {s.v, command(ts, s)}; }

  /// The governed repulsion at ts in state s, at the share the UAV flies then.
  Vec3 push(double ts, const Stage& s) {
    if (st_.config.repulsion != RepulsionMode::kAcceleration) return Vec3::Zero();  // option A
    for (std::size_t a = 0; a < neighbours_.size(); ++a)
      others_[a] = predicted_position(st_.views[neighbours_[a]].state, ts - t_);
    return repulsion_share(st_, i_, ts) *
           governed_repulsion(repulsion_from(st_, s.p, others_, rt_.nearby_obstacles), s.v,
                              st_.scenario.v_max, st_.config.apf);
  }

  /// The law's acceleration at ts in state s: I-tau-G in feedback form (Eq. 6), or the terminal
  /// phase's polynomial made at the step's start.
  [[nodiscard]] Vec3 law(double ts, const Stage& s) const {
    if (rt_.terminal) return terminal_law_.evaluate(ts).acceleration;
    const double tgo = u_.goal.time - ts;
    if (tgo <= kInstantTolerance) return Vec3::Zero();
    return feedback_acceleration(s.p, s.v, u_.goal, tgo, u_.k, st_.config.guard);
  }

  const SimulationState& st_;
  std::size_t i_;
  double t_;
  const UavView& u_;
  const UavRuntime& rt_;
  std::vector<std::size_t> neighbours_;
  std::vector<Vec3> others_;
  TerminalPolynomial terminal_law_;
};

}  // namespace

void advance(SimulationState& st, double t, double t1) {
  const double h = t1 - t;
  std::vector<std::size_t> moving;
  for (const std::size_t i : st.flown) {
    UavRuntime& rt = st.runtime[i];
    rt.previous = st.views[i].state;
    rt.integrated = st.views[i].active && !flies_free(st, i, t, h);
    if (rt.integrated) {
      moving.push_back(i);
    } else if (st.views[i].active && !rt.plan_fresh) {  // back on a plan after repulsion acted
      UavView& u = st.views[i];
      replan(st, i, u.k);
      rt.plan_fresh = true;
    }
  }
  // Every integrated UAV reads the others' states at t only, so each is integrated alone.
  std::vector<KinematicState> integrated_end(moving.size());
  parallel_for(moving.size(), kGrain / 4, [&](std::size_t begin, std::size_t end) {
    for (std::size_t m = begin; m < end; ++m) {
      Rk4Step rk4(st, moving[m], t);
      const Stage y = rk4.run(h);
      integrated_end[m] = {t1, y.p, y.v, rk4.command(t1, y)};
    }
  });
  std::size_t next = 0;
  for (const std::size_t i : st.flown) {
    UavView& u = st.views[i];
    UavRuntime& rt = st.runtime[i];
    if (!u.active) continue;
    if (rt.integrated) {
      u.state = integrated_end[next++];
      rt.plan_fresh = false;
    } else {
      u.state = rt.terminal ? rt.terminal_plan.evaluate(t1) : u.plan.evaluate(t1);
    }
  }
}

}  // namespace tau4d
