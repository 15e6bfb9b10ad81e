#include <algorithm>
#include <cmath>

#include "tau4d/core/parallel.hpp"
#include "tau4d/guidance/feedback_law.hpp"
#include "tau4d/world/command_limit.hpp"
#include "tau4d/world/simulation_stages.hpp"

namespace tau4d {

namespace {

constexpr std::size_t kGrain = 64;

/// Whether UAV i flies its closed form over the step: near its waypoint (held open-loop), with
/// the repulsion off, or with nothing (UAV, obstacle, geofence wall) close enough to push it.
bool flies_free(const SimulationState& st, std::size_t i, double t, double h) {
  const SimulationConfig& cfg = st.config;
  const UavView& u = st.views[i];
  const UavRuntime& rt = st.runtime[i];
  const double leg = u.goal.time - u.leg_start_time;
  if (rt.blend.active(t + kInstantTolerance)) return false;  // the law is blended in (§1.8)
  const bool hold = u.goal.time - t <= hold_window(leg, cfg) + kInstantTolerance;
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

/// The RK4 rule over [t, t1] for the UAVs in `moving`: the feedback law (Eq. 6) plus the governed
/// repulsion, with the other UAVs on their plans (or integrated alongside) at every stage.
class Rk4Step {
 public:
  Rk4Step(SimulationState& st, const std::vector<std::size_t>& moving) : st_(st), moving_(moving) {
    const std::size_t n = st.views.size();
    stage_pos_.assign(n, Vec3::Zero());
    slot_.assign(n, kNone);
    for (std::size_t m = 0; m < moving.size(); ++m) slot_[moving[m]] = m;
    for (auto* v : {&y_, &k1_, &k2_, &k3_, &k4_, &tmp_}) v->resize(moving.size());
  }

  void run(double t, double h) {
    // The feedback law's gains grow like 1/(k·T_go): keep k·T_go/hs ≥ 4 for RK4's stability.
    double stiffest = kInfinity;
    for (const std::size_t i : moving_)
      stiffest = std::min(stiffest, st_.views[i].k.minCoeff() * (st_.views[i].goal.time - t));
    const int substeps = std::clamp(static_cast<int>(std::ceil(4.0 * h / stiffest)),
                                    std::max(1, st_.config.integration_substeps), 256);
    const double hs = h / substeps;
    for (std::size_t m = 0; m < moving_.size(); ++m)
      y_[m] = {st_.views[moving_[m]].state.position, st_.views[moving_[m]].state.velocity};
    for (int sub = 0; sub < substeps; ++sub) {
      const double ts = t + sub * hs;
      derivative(ts, y_, k1_);
      axpy(k1_, 0.5 * hs);
      derivative(ts + 0.5 * hs, tmp_, k2_);
      axpy(k2_, 0.5 * hs);
      derivative(ts + 0.5 * hs, tmp_, k3_);
      axpy(k3_, hs);
      derivative(ts + hs, tmp_, k4_);
      for (std::size_t m = 0; m < moving_.size(); ++m) {
        y_[m].p += hs / 6.0 * (k1_[m].p + 2.0 * k2_[m].p + 2.0 * k3_[m].p + k4_[m].p);
        y_[m].v += hs / 6.0 * (k1_[m].v + 2.0 * k2_[m].v + 2.0 * k3_[m].v + k4_[m].v);
      }
    }
  }

  [[nodiscard]] const Stage& result(std::size_t m) const { return y_[m]; }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  void axpy(const std::vector<Stage>& k, double f) {
    for (std::size_t m = 0; m < moving_.size(); ++m)
      tmp_[m] = {y_[m].p + f * k[m].p, y_[m].v + f * k[m].v};
  }

  void derivative(double ts, const std::vector<Stage>& s, std::vector<Stage>& out) {
    const std::size_t n = st_.views.size();
    parallel_for(n, 4 * kGrain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t j = begin; j < end; ++j) {
        if (!st_.views[j].active) continue;
        stage_pos_[j] = slot_[j] != kNone ? s[slot_[j]].p : st_.views[j].plan.position(ts);
      }
    });
    const Scenario& sc = st_.scenario;
    const SimulationConfig& cfg = st_.config;
    parallel_for(moving_.size(), kGrain / 4, [&](std::size_t begin, std::size_t end) {
      for (std::size_t m = begin; m < end; ++m) {
        const std::size_t i = moving_[m];
        const UavView& u = st_.views[i];
        const UavRuntime& rt = st_.runtime[i];
        const Vec3 push = repulsion_share(st_, i, ts) *
                          governed_repulsion(repulsion_on(st_, i, s[m].p, stage_pos_, rt.nearby,
                                                          rt.nearby_obstacles),
                                             s[m].v, sc.v_max, cfg.apf);
        const Vec3 law =
            feedback_acceleration(s[m].p, s[m].v, u.goal, u.goal.time - ts, u.k, cfg.guard);
        const Vec3 acc = limit_command(rt.blend.apply(ts, law + push), rt.previous.acceleration,
                                       ts - rt.previous.time, sc.a_max, sc.j_max);
        out[m] = {s[m].v, acc};
      }
    });
  }

  SimulationState& st_;
  const std::vector<std::size_t>& moving_;
  std::vector<Vec3> stage_pos_;
  std::vector<std::size_t> slot_;
  std::vector<Stage> y_, k1_, k2_, k3_, k4_, tmp_;
};

}  // namespace

void advance(SimulationState& st, double t, double t1) {
  const std::size_t n = st.views.size();
  const double h = t1 - t;
  std::vector<std::size_t> moving;
  for (std::size_t i = 0; i < n; ++i) {
    UavRuntime& rt = st.runtime[i];
    rt.previous = st.views[i].state;
    rt.integrated = st.views[i].active && !flies_free(st, i, t, h);
    if (rt.integrated) {
      moving.push_back(i);
    } else if (st.views[i].active && !rt.plan_fresh) {  // back on a plan after repulsion acted
      UavView& u = st.views[i];
      u.plan = ItaugTrajectory(u.state, u.goal, u.k, st.config.guard);
      rt.plan_fresh = true;
    }
  }
  std::vector<Stage> integrated_end;
  if (!moving.empty()) {
    Rk4Step rk4(st, moving);
    rk4.run(t, h);
    for (std::size_t m = 0; m < moving.size(); ++m) integrated_end.push_back(rk4.result(m));
  }
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    UavView& u = st.views[i];
    UavRuntime& rt = st.runtime[i];
    if (!u.active) continue;
    if (rt.integrated) {
      u.state.time = t1;
      u.state.position = integrated_end[next].p;
      u.state.velocity = integrated_end[next].v;
      ++next;
      rt.plan_fresh = false;
    } else {
      u.state = u.plan.evaluate(t1);
    }
  }
  for (std::size_t i = 0; i < n; ++i) st.positions[i] = st.views[i].state.position;
  const Scenario& sc = st.scenario;
  const SimulationConfig& cfg = st.config;
  parallel_for(moving.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t m = begin; m < end; ++m) {
      const std::size_t i = moving[m];
      UavView& u = st.views[i];
      const UavRuntime& rt = st.runtime[i];
      const double tgo = u.goal.time - t1;
      const Vec3 law = tgo > kInstantTolerance
                           ? feedback_acceleration(u.state.position, u.state.velocity, u.goal, tgo,
                                                   u.k, cfg.guard)
                           : Vec3::Zero().eval();
      const Vec3 push = repulsion_share(st, i, t1) *
                        governed_repulsion(repulsion_on(st, i, u.state.position, st.positions,
                                                        rt.nearby, rt.nearby_obstacles),
                                           u.state.velocity, sc.v_max, cfg.apf);
      u.state.acceleration = limit_command(rt.blend.apply(t1, law + push), rt.previous.acceleration,
                                           t1 - rt.previous.time, sc.a_max, sc.j_max);
    }
  });
}

}  // namespace tau4d
