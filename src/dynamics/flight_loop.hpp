#pragma once
/// The flight loop both vehicles share: from the reference's first sample to its last, the
/// controller at its rate (zero-order hold between updates), fixed-step RK4 of at most `dt`
/// that lands on every sample time, and the flown state recorded there.
#include <algorithm>
#include <boost/numeric/odeint.hpp>

#include "tau4d/dynamics/reference.hpp"

namespace tau4d {

/// `Vehicle` provides: `State` (an Odeint state type), `void control(double t, const State&)`,
/// `void before_step(double h)` (disturbances), `void derivative(const State&, State&)`,
/// `void after_step(State&)` (renormalise, clamp) and `void record(double t, const State&)`.
/// A `control_dt` of 0 updates the controller before every step.
template <typename Vehicle>
void fly_reference(const SampledReference& reference, Vehicle& vehicle, typename Vehicle::State& x,
                   double dt, double control_dt) {
  using State = typename Vehicle::State;
  boost::numeric::odeint::runge_kutta4<State> stepper;
  const auto system = [&](const State& s, State& ds, double /*t*/) { vehicle.derivative(s, ds); };
  double t = reference.samples().front().time, next_control = t;
  vehicle.record(t, x);
  for (std::size_t k = 1; k < reference.samples().size(); ++k) {
    const double target = reference.samples()[k].time;
    while (t < target - 1e-12) {
      if (control_dt <= 0.0 || t >= next_control - 1e-12) {
        vehicle.control(t, x);
        next_control += control_dt;
      }
      const double h = std::min(dt, target - t);
      vehicle.before_step(h);
      stepper.do_step(system, x, t, h);
      vehicle.after_step(x);
      t += h;
    }
    t = target;
    vehicle.record(t, x);
  }
}

}  // namespace tau4d
