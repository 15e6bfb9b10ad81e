// The Python module tau4d._core: the C++ library's guidance, scenarios, planners, checker,
// learner and a stepped episode for the environment (python/tau4d/env.py). Errors keep the CLI's
// messages: bad input raises ValueError ("FILE: FIELD: what is wrong").
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <optional>

#include "tau4d/core/version.hpp"
#include "tau4d/experiments/campaign.hpp"
#include "tau4d/experiments/training.hpp"
#include "tau4d/guidance/itaug_trajectory.hpp"
#include "tau4d/io/errors.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/io/scenario_io.hpp"
#include "tau4d/plan/plan_data.hpp"
#include "tau4d/planners/plan_request.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/planners/repair.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/problem/presets.hpp"
#include "tau4d/problem/swarm.hpp"
#include "tau4d/sim/stepped_simulation.hpp"

namespace py = pybind11;
using namespace tau4d;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

Vec3 vec3(const Array& a, const char* name) {
  if (a.size() != 3) throw std::invalid_argument(std::string(name) + ": must have 3 numbers");
  const Vec3 v(a.data()[0], a.data()[1], a.data()[2]);
  if (!v.allFinite()) throw std::invalid_argument(std::string(name) + ": must be finite");
  return v;
}

void require_finite(double v, const char* name) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(name) + ": must be finite");
}

/// The CLI's ranges (plan --k, --sample-dt; a configuration's decision_interval).
void require_k(double k) {
  if (!(k >= 0.01 && k <= 0.5)) throw std::invalid_argument("k: each must be in [0.01, 0.5]");
}
void require_sample_dt(double dt) {
  if (!(dt >= 0.005 && dt <= 1.0))
    throw std::invalid_argument("sample_dt: must be in [0.005, 1] s");
}
void require_decision_interval(double dt) {
  if (!(dt >= 1e-3 && dt <= 1e7))
    throw std::invalid_argument("decision_interval: must be in [0.001, 1e7] s");
}

/// The resource bound of one plan, before anything is allocated (the CLI's exit 2).
void require_mission_size(const Scenario& sc, const SimulationConfig& config) {
  if (const std::string problem = mission_size_problem(sc, config); !problem.empty())
    throw std::invalid_argument("scenario: " + problem);
}

/// Times to evaluate a closed form at: finite.
void require_finite_times(const Array& times) {
  for (py::ssize_t i = 0; i < times.size(); ++i) require_finite(times.data()[i], "times");
}

/// x, ẋ, ẍ of one I-tau-G axis at `times` (s since the plan start).
py::tuple itaug_axis(double x0, double v0, double x_goal, double v_goal, double duration, double k,
                     const Array& times) {
  for (const auto& [v, name] : {std::pair{x0, "x0"}, std::pair{v0, "v0"},
                                std::pair{x_goal, "x_goal"}, std::pair{v_goal, "v_goal"}})
    require_finite(v, name);
  if (!(duration > 0.0 && std::isfinite(duration)))
    throw std::invalid_argument("duration: must be finite and greater than 0");
  require_k(k);
  require_finite_times(times);
  const ItaugAxis axis(x0, v0, x_goal, v_goal, duration, k);
  Array x(times.size()), v(times.size()), a(times.size());
  for (py::ssize_t i = 0; i < times.size(); ++i) {
    const AxisSample s = axis.evaluate(times.data()[i]);
    x.mutable_data()[i] = s.position;
    v.mutable_data()[i] = s.velocity;
    a.mutable_data()[i] = s.acceleration;
  }
  return py::make_tuple(x, v, a, axis.k());
}

/// The 3-D trajectory at `times`: a dict of (n, 3) arrays and the executed k.
py::dict itaug_trajectory(const Array& p0, const Array& v0, const Array& p_goal,
                          const Array& v_goal, double duration, const Array& k,
                          const Array& times) {
  if (!(duration > 0.0 && std::isfinite(duration)))
    throw std::invalid_argument("duration: must be finite and greater than 0");
  require_finite_times(times);
  KinematicState start;
  start.position = vec3(p0, "start_position");
  start.velocity = vec3(v0, "start_velocity");
  const Waypoint goal{duration, vec3(p_goal, "goal_position"), vec3(v_goal, "goal_velocity")};
  const Vec3 kk = vec3(k, "k");
  for (int a = 0; a < 3; ++a) require_k(kk[a]);
  const ItaugTrajectory traj(start, goal, kk);
  const auto n = times.size();
  Array pos({n, py::ssize_t{3}}), vel({n, py::ssize_t{3}}), acc({n, py::ssize_t{3}});
  for (py::ssize_t i = 0; i < n; ++i) {
    const KinematicState s = traj.evaluate(times.data()[i]);
    for (int a = 0; a < 3; ++a) {
      pos.mutable_at(i, a) = s.position[a];
      vel.mutable_at(i, a) = s.velocity[a];
      acc.mutable_at(i, a) = s.acceleration[a];
    }
  }
  const Vec3 executed = traj.k();
  py::dict out;
  out["position"] = pos;
  out["velocity"] = vel;
  out["acceleration"] = acc;
  out["k"] = py::make_tuple(executed[0], executed[1], executed[2]);
  return out;
}

void require_valid(const Scenario& sc) {
  const auto problems = validate(sc);
  if (!problems.empty())
    throw std::invalid_argument("scenario: " + problems.front().path + ": " +
                                problems.front().message);
}

Scenario generate(const std::string& preset, std::uint64_t seed, int index, int uavs, int obstacles,
                  std::optional<double> spacing, const std::string& transform,
                  std::optional<double> radius) {
  const auto sc = preset_case({preset, uavs, obstacles, spacing, transform, radius}, seed, index);
  if (!sc) throw std::invalid_argument("generate: no case found for these settings");
  return *sc;
}

/// Plans `sc` through the library's PlanRequest (as `tau4d plan`) and returns (plan JSON text,
/// status name). A refused request raises ValueError with its first problem.
py::tuple plan(const Scenario& sc, const std::string& planner, const Array& k,
               const MaqlModel* model, bool repair, bool smooth, std::optional<double> sample_dt,
               const std::string& decisions, bool assign) {
  PlanRequest request;
  request.scenario = sc;
  request.planner = planner;
  request.k = vec3(k, "k");
  request.model = model;
  request.options.repair = repair;
  request.options.smooth = smooth;
  request.options.sample_dt = sample_dt;
  request.options.decisions = decisions;
  request.options.assign = assign;
  RequestOutcome out;
  {
    py::gil_scoped_release release;
    out = request.plan();  // validates first: nothing is planned otherwise
  }
  if (!out.problems.empty()) throw std::invalid_argument(describe(out.problems.front()));
  return py::make_tuple(plan_to_json(out), std::string(to_string(out.verdict.status)));
}

/// The independent check of a plan's JSON text, against `scenario` or the facts it carries, by
/// the call `tau4d verify` makes.
std::string verify(const std::string& plan_text, const Scenario* scenario) {
  const PlanData data = parse_plan(plan_text, "<plan>");
  return violations_to_json(check_plan_file(data, "<plan>", scenario));
}

MaqlModel train(const std::vector<Scenario>& cases, int episodes, std::uint64_t seed) {
  if (cases.empty()) throw std::invalid_argument("cases: at least one scenario");
  if (episodes < 1) throw std::invalid_argument("episodes: must be at least 1");
  TrainOptions o;
  o.episodes = episodes;
  o.seed = seed;
  py::gil_scoped_release release;
  return train_maql(cases, o).model;
}

/// A campaign (like `tau4d campaign`, one process): one record per (case, planner), in order.
std::vector<py::dict> campaign(const std::string& preset, int count, std::uint64_t seed,
                               const std::vector<std::string>& planners, const MaqlModel* model,
                               bool repair, int threads) {
  if (const std::string problem = campaign_preset_problem(preset); !problem.empty())
    throw std::invalid_argument("preset: " + problem);
  if (count < 1) throw std::invalid_argument("count: must be at least 1");
  for (const std::string& p : planners) {
    if (!is_planner_name(p)) throw std::invalid_argument("planners: unknown planner '" + p + "'");
    if (needs_model(p) && !model)
      throw std::invalid_argument("model: " + p + " needs a trained model");
  }
  CampaignOptions o;
  o.preset = preset;
  o.count = count;
  o.seed = seed;
  o.planners = planners;
  o.model = model;
  o.repair = repair;
  o.threads = threads;
  const IndependentCheck check = [](const Scenario& sc, const std::string& planner,
                                    const SimulationConfig& sim, const PlanOutcome& outcome) {
    return check_written_plan(sc, planner, sim, outcome.result, outcome.verdict);
  };
  std::vector<CampaignRecord> records;
  {
    py::gil_scoped_release release;
    run_campaign(o, campaign_tasks(o, {}), check, [&](const std::vector<CampaignRecord>& chunk) {
      records.insert(records.end(), chunk.begin(), chunk.end());
    });
  }
  std::vector<py::dict> out;
  for (const CampaignRecord& r : records) {
    py::dict d;
    d["case"] = r.case_index;
    d["name"] = r.case_name;
    d["class"] = r.case_class;
    d["planner"] = r.planner;
    d["uavs"] = r.uavs;
    d["exit"] = r.exit;
    d["verified"] = r.verified;
    d["violations"] = r.violations;
    d["cost_mean"] = r.cost_mean;
    d["plan_seconds"] = r.plan_seconds;
    out.push_back(std::move(d));
  }
  return out;
}

/// Decides with the k the environment was given; keeps each UAV's Eq. 13 cost since its last
/// report.
class ActionPolicy final : public DecisionPolicy {
 public:
  explicit ActionPolicy(std::size_t n)
      : k_(n, CouplingCoefficients::Constant(0.3)), cost_(n, 0.0) {}
  void decide(const SimulationView&, std::span<const std::size_t> deciding,
              std::span<Decision> out) override {
    for (std::size_t d = 0; d < deciding.size(); ++d) out[d].k = k_[deciding[d]];
  }
  void observe(std::size_t uav, double step_cost, bool) override { cost_[uav] += step_cost; }
  std::vector<CouplingCoefficients> k_;
  std::vector<double> cost_;
};

/// One episode of the environment: the stepped simulation with its action policy.
class Episode {
 public:
  Episode(const Scenario& sc, double decision_interval, double sample_dt)
      : policy_(sc.uavs.size()) {
    require_valid(sc);
    if (sc.uavs.empty()) throw std::invalid_argument("scenario: no UAVs");
    require_decision_interval(decision_interval);
    require_sample_dt(sample_dt);
    config_.decision_interval = decision_interval;
    config_.sample_dt = sample_dt;
    require_mission_size(sc, config_);
    sim_ = std::make_unique<SteppedSimulation>(sc, config_, policy_);
    deciding_ = sim_->run_to_decision();
  }
  /// Ids of the UAVs that decide now (empty at the end).
  std::vector<std::string> deciding() const {
    std::vector<std::string> ids;
    for (const std::size_t i : deciding_) ids.push_back(sim_->scenario().uavs[i].id);
    return ids;
  }
  /// The state vector of docs/ALGORITHMS.md §5.4 of UAV `index` now.
  Array observation(std::size_t index) const {
    const Eigen::VectorXd s = maql_state(sim_->view(), index, maql_);
    Array out(s.size());
    for (Eigen::Index i = 0; i < s.size(); ++i) out.mutable_data()[i] = s[i];
    return out;
  }
  /// Applies k to the deciding UAVs (index → k) and runs to the next decision.
  void step(const std::map<std::size_t, std::array<double, 3>>& k) {
    for (const auto& [i, kk] : k) {
      if (i >= policy_.k_.size()) throw std::invalid_argument("unknown agent index");
      for (double v : kk) require_k(v);
      policy_.k_[i] = Vec3(kk[0], kk[1], kk[2]);
    }
    sim_->step();
    deciding_ = sim_->run_to_decision();
  }
  /// The Eq. 13 cost each UAV accrued since the last call (and resets it).
  std::vector<double> take_costs() {
    std::vector<double> c = policy_.cost_;
    std::fill(policy_.cost_.begin(), policy_.cost_.end(), 0.0);
    return c;
  }
  bool active(std::size_t i) const { return sim_->view().uavs[i].active; }
  /// Every UAV's state now: an (N, 9) array of position, velocity and acceleration (ENU).
  py::array_t<double> states() const {
    const SimulationView v = sim_->view();
    py::array_t<double> out({static_cast<py::ssize_t>(v.uavs.size()), py::ssize_t{9}});
    auto a = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < v.uavs.size(); ++i) {
      const KinematicState& k = v.uavs[i].state;
      for (int c = 0; c < 3; ++c) {
        a(static_cast<py::ssize_t>(i), c) = k.position[c];
        a(static_cast<py::ssize_t>(i), 3 + c) = k.velocity[c];
        a(static_cast<py::ssize_t>(i), 6 + c) = k.acceleration[c];
      }
    }
    return out;
  }
  bool done() const { return sim_->done(); }
  double time() const { return sim_->view().time; }
  py::dict metrics() const {
    const SimulationResult& r = sim_->result();
    py::dict m;
    m["cost_mean"] = r.metrics.cost_mean;
    m["uav_conflicts"] = r.metrics.uav_conflicts;
    m["obstacle_conflicts"] = r.metrics.obstacle_conflicts;
    m["arrival_position_error_max"] = r.metrics.arrival_position_error_max;
    std::vector<double> costs;
    for (const UavResult& u : r.uavs) costs.push_back(u.metrics.cost);
    m["cost"] = costs;
    return m;
  }

 private:
  ActionPolicy policy_;
  SimulationConfig config_;
  MaqlConfig maql_;
  std::unique_ptr<SteppedSimulation> sim_;
  std::vector<std::size_t> deciding_;
};

}  // namespace

namespace {

/// The Scenario class: its facts, JSON and problems.
void bind_scenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", "A validated scenario (tau4d.scenario/1)")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("uav_ids",
                             [](const Scenario& s) {
                               std::vector<std::string> ids;
                               for (const UavSpec& u : s.uavs) ids.push_back(u.id);
                               return ids;
                             })
      .def_property_readonly("r_safe", [](const Scenario& s) { return s.r_safe; })
      .def_property_readonly("v_max", [](const Scenario& s) { return s.v_max; })
      .def_property_readonly("a_max", [](const Scenario& s) { return s.a_max; })
      .def_property_readonly("j_max", [](const Scenario& s) { return s.j_max; })
      .def_property_readonly(
          "obstacles",
          [](const Scenario& s) {
            std::vector<std::array<double, 4>> out;  // x, y, z, radius
            for (const Sphere& o : s.obstacles)
              out.push_back({o.center.x(), o.center.y(), o.center.z(), o.radius});
            return out;
          })
      .def(
          "to_json", [](const Scenario& s) { return scenario_to_json(s); },
          "The scenario as tau4d.scenario/1 JSON text.")
      .def(
          "problems",
          [](const Scenario& s) {
            std::vector<std::string> out;
            for (const auto& p : validate(s)) out.push_back(p.path + ": " + p.message);
            return out;
          },
          "What makes the scenario invalid (empty when it is valid).");
}

/// The environment's episode (tau4d.ParallelEnv wraps it).
void bind_episode(py::module_& m) {
  py::class_<Episode>(m, "Episode")
      .def(py::init<const Scenario&, double, double>())
      .def("deciding", &Episode::deciding)
      .def("observation", &Episode::observation)
      .def("step", &Episode::step)
      .def("take_costs", &Episode::take_costs)
      .def("active", &Episode::active)
      .def("states", &Episode::states)
      .def("done", &Episode::done)
      .def("time", &Episode::time)
      .def("metrics", &Episode::metrics);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "tau4d's C++ core (use the tau4d package, which wraps it)";
  m.attr("__version__") = std::string(version());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  bind_scenario(m);
  py::class_<MaqlModel>(m, "Model", "A trained tau-MAQL model (tau4d.model/1)")
      .def("to_json", [](const MaqlModel& mm) { return model_to_json(mm); });
  m.def("load_scenario", &read_scenario_file, py::arg("path"));
  m.def("parse_scenario", &parse_scenario, py::arg("text"), py::arg("name") = "<string>");
  m.def("generate", &generate, py::arg("preset"), py::arg("seed"), py::arg("index"),
        py::arg("uavs"), py::arg("obstacles"), py::arg("spacing") = std::nullopt,
        py::arg("transform") = "", py::arg("radius") = std::nullopt);
  m.def(
      "campaign_case",
      [](const std::string& preset, std::uint64_t seed, int index) {
        if (const std::string problem = campaign_preset_problem(preset); !problem.empty())
          throw std::invalid_argument("preset: " + problem);
        if (index < 0) throw std::invalid_argument("index: must be at least 0");
        return campaign_case(preset, seed, index);
      },
      py::arg("preset"), py::arg("seed"), py::arg("index"));
  m.def("load_model", &read_model_file, py::arg("path"));
  m.def("parse_model", &parse_model, py::arg("text"), py::arg("name") = "<string>");
  m.def("itaug_axis", &itaug_axis);
  m.def("itaug_trajectory", &itaug_trajectory);
  m.def("plan", &plan);
  m.def("verify", &verify);
  m.def("train", &train);
  m.def("campaign", &campaign);
  bind_episode(m);
}
