// Template implementations for pivot_dynamics.h (header-only so that Ceres Jets instantiate them).
#pragma once

#include <algorithm>

namespace baxter_pivoting {
namespace detail {

template <typename T>
T signOf(const T& x) {
  return x < T(0) ? T(-1) : T(1);
}

/// One classic RK4 step of the sliding dynamics with the friction direction fixed to `sign`
/// (friction is smooth while the direction does not change; a change is a stop event).
template <typename T>
PivotState<T> rk4Step(const PivotModel<T>& m, const PivotState<T>& s, double h, double d, double sign,
                      const T& external) {
  const T th(h);
  const T k1t = s.omega;
  const T k1w = m.slidingAcceleration(s.theta, s.omega, d, sign, external);
  const T k2t = s.omega + T(0.5) * th * k1w;
  const T k2w = m.slidingAcceleration(s.theta + T(0.5) * th * k1t, k2t, d, sign, external);
  const T k3t = s.omega + T(0.5) * th * k2w;
  const T k3w = m.slidingAcceleration(s.theta + T(0.5) * th * k2t, k3t, d, sign, external);
  const T k4t = s.omega + th * k3w;
  const T k4w = m.slidingAcceleration(s.theta + th * k3t, k4t, d, sign, external);
  PivotState<T> out;
  out.theta = s.theta + th / T(6) * (k1t + T(2) * k2t + T(2) * k3t + k4t);
  out.omega = s.omega + th / T(6) * (k1w + T(2) * k2w + T(2) * k3w + k4w);
  return out;
}

/// The RK4 step length for this model: at most max_step and a fraction of the viscous time
/// constant J / mu, so that a large mu (e.g. the paper's wrong initial guess) stays accurate.
template <typename T>
double stepLength(const PivotModel<T>& m, const IntegrationOptions& o) {
  double h = o.max_step;
  const double mu = value(m.friction.mu);
  if (mu > 0.0) h = std::min(h, o.relative_step * m.tool.pivotInertia() / mu);
  return h;
}

/// Locates the stop inside a step from `s0` (sliding in direction `sign`, sign * omega(0) > 0) to
/// `s1` = rk4Step(s0, h), which ends with sign * omega(h) <= 0. The crossing of omega through zero
/// is found on the RK4 step map itself, so the event is as exact as the integrator: a first guess
/// from the cubic Hermite interpolant of omega over the step (values and accelerations at both
/// ends, no extra RK4 step), then Newton's method on x -> omega(rk4(s0, x)) with the model's
/// acceleration as the derivative, kept inside the bracket (bisection when a Newton step leaves
/// it); all in double. Returns the state at the stop with omega = 0 and sets `*t_stop`, a scalar T
/// whose derivative part comes from one more Newton step in T (dt* = -omega / omega_dot).
template <typename T>
PivotState<T> locateStop(const PivotModel<T>& m, const PivotState<T>& s0, const PivotState<T>& s1, double h,
                         double d, double sign, const T& external, T* t_stop) {
  const double w0 = value(s0.omega), w1 = value(s1.omega);
  const double a0 = h * value(m.slidingAcceleration(s0.theta, s0.omega, d, sign, external));
  const double a1 = h * value(m.slidingAcceleration(s1.theta, s1.omega, d, sign, external));
  // Hermite cubic in u = x / h: w(u) = w0 H00 + a0 H10 + w1 H01 + a1 H11; Newton on it from the
  // linear guess, clamped to [0, 1].
  double u = (w0 == w1) ? 1.0 : w0 / (w0 - w1);
  for (int it = 0; it < 8; ++it) {
    const double u2 = u * u, u3 = u2 * u;
    const double w = w0 * (2 * u3 - 3 * u2 + 1) + a0 * (u3 - 2 * u2 + u) + w1 * (-2 * u3 + 3 * u2) + a1 * (u3 - u2);
    const double dw = w0 * (6 * u2 - 6 * u) + a0 * (3 * u2 - 4 * u + 1) + w1 * (-6 * u2 + 6 * u) + a1 * (3 * u2 - 2 * u);
    if (dw == 0.0) break;
    const double next = std::min(1.0, std::max(0.0, u - w / dw));
    if (std::abs(next - u) < 1e-14) break;
    u = next;
  }
  double a = 0.0, b = h;
  double x = u * h;
  const double tolerance = 1e-12 * std::max(1.0, std::abs(w0));
  for (int it = 0; it < 30; ++it) {
    const PivotState<T> sx = rk4Step(m, s0, x, d, sign, external);
    const double w = value(sx.omega);
    if (std::abs(w) < tolerance) break;
    if (sign * w > 0) a = x; else b = x;
    const double accel = value(m.slidingAcceleration(sx.theta, sx.omega, d, sign, external));
    double next = accel != 0.0 ? x - w / accel : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - x) < 1e-15) break;
    x = next;
  }
  PivotState<T> stop = rk4Step(m, s0, x, d, sign, external);
  const T accel = m.slidingAcceleration(stop.theta, stop.omega, d, sign, external);
  *t_stop = T(x);
  if (std::abs(value(accel)) > 0.0) *t_stop = T(x) - stop.omega / accel;
  stop.omega = T(0);
  return stop;
}

template <typename T>
PivotOutcome holdOutcome(const PivotModel<T>& m, const T& theta, double d) {
  using std::abs;
  return abs(m.gravityTorque(theta)) <= m.holdingTorque(d) ? PivotOutcome::kHeld : PivotOutcome::kSlipsBack;
}

/// 2 (x - ln(1 + x)) / x^2 and ln(1 + x) / x, both -> 1 as x -> 0 (series below 1e-4).
template <typename T>
void closedFormFactors(const T& x, T* energy_factor, T* time_factor) {
  using std::log;
  if (value(x) < 1e-4) {
    *energy_factor = T(1) - T(2.0 / 3.0) * x + T(0.5) * x * x - T(0.4) * x * x * x;
    *time_factor = T(1) - T(0.5) * x + x * x / T(3) - T(0.25) * x * x * x;
  } else {
    const T l = log(T(1) + x);
    *energy_factor = T(2) * (x - l) / (x * x);
    *time_factor = l / x;
  }
}

}  // namespace detail

template <typename T>
RotationResult<T> closedFormPivot(const PivotModel<T>& model, const NonDeduced<T>& theta0, const NonDeduced<T>& omega0, double d) {
  using std::abs;
  RotationResult<T> r;
  const T c = model.coulombTorque(d);
  if (!(detail::value(c) > 0.0)) throw std::invalid_argument("closed form needs Coulomb friction: xi (d0 - d) must be > 0");
  const T w = abs(omega0);
  const T sign = detail::signOf(omega0);
  const T J(model.tool.pivotInertia());
  // x = mu w / c; theta_f - theta_0 = J w^2 / (2c) * E(x); t = J w / c * L(x).
  const T x = model.friction.mu * w / c;
  T energy_factor, time_factor;
  detail::closedFormFactors(x, &energy_factor, &time_factor);
  r.final_angle = theta0 + sign * J * w * w / (T(2) * c) * energy_factor;
  r.stop_time = J * w / c * time_factor;
  r.outcome = model.gravity.isZero() ? PivotOutcome::kHeld : detail::holdOutcome(model, r.final_angle, d);
  return r;
}

template <typename T>
bool advance(const PivotModel<T>& model, PivotState<T>& state, double dt, double d, const NonDeduced<T>& external,
             const IntegrationOptions& options) {
  using std::abs;
  const bool contact = model.squeeze(d) > 0.0;
  const double h_max = detail::stepLength(model, options);
  double remaining = dt;
  // Each pass either sticks for the rest of dt, takes one RK4 step, or stops inside one (the
  // stop is an event; the step's remainder continues from rest). The cap only guards a bug.
  for (int pass = 0; remaining > 1e-15 && pass < 1000000; ++pass) {
    double sign;
    if (abs(detail::value(state.omega)) <= options.karnopp_epsilon) {
      const T torque = model.gravityTorque(state.theta) + external;
      if (contact && abs(torque) <= model.holdingTorque(d)) {
        state.omega = T(0);
        return true;  // static friction holds: nothing moves for the rest of dt
      }
      if (detail::value(torque) == 0.0) {
        state.omega = T(0);
        return true;  // free and untouched: stays at rest
      }
      sign = detail::value(torque) < 0 ? -1.0 : 1.0;
      // Kinetic friction larger than the torque that broke static friction (gamma < xi): the tool
      // cannot start sliding in that direction either; it stays.
      if (contact && sign * detail::value(torque) <= detail::value(model.coulombTorque(d))) {
        state.omega = T(0);
        return true;
      }
      state.omega = T(0);
    } else {
      sign = detail::value(state.omega) < 0 ? -1.0 : 1.0;
    }
    const double h = std::min(remaining, h_max);
    PivotState<T> next = detail::rk4Step(model, state, h, d, sign, external);
    if (contact && sign * detail::value(next.omega) <= 0.0 && sign * detail::value(state.omega) > 0.0) {
      T t_stop;
      state = detail::locateStop(model, state, next, h, d, sign, external, &t_stop);
      remaining -= std::max(detail::value(t_stop), 1e-12);
      continue;
    }
    state = next;
    remaining -= h;
  }
  return abs(detail::value(state.omega)) <= options.karnopp_epsilon;
}

template <typename T>
RotationResult<T> simulate(const PivotModel<T>& model, const NonDeduced<T>& theta0, const NonDeduced<T>& omega0, double d,
                        const IntegrationOptions& options) {
  using std::abs;
  validatePivotInputs(detail::value(theta0), detail::value(omega0), d);
  model.validate();
  RotationResult<T> result;
  if (model.squeeze(d) <= 0.0) {
    result.outcome = PivotOutcome::kNotHeld;
    result.final_angle = T(std::numeric_limits<double>::quiet_NaN());
    return result;
  }
  if (abs(detail::value(omega0)) <= options.karnopp_epsilon) {
    result.final_angle = theta0;
    result.outcome = detail::holdOutcome(model, theta0, d);
    return result;
  }
  if (options.use_closed_form && model.gravity.isZero() && !options.record_trajectory &&
      detail::value(model.coulombTorque(d)) > 0.0) {
    return closedFormPivot(model, theta0, omega0, d);
  }
  const double sign = detail::value(omega0) < 0 ? -1.0 : 1.0;
  const double h = detail::stepLength(model, options);
  const T zero(0);
  PivotState<T> s{theta0, omega0};
  double t = 0.0;
  if (options.record_trajectory) result.trajectory.push_back({0.0, detail::value(s.theta), detail::value(s.omega)});
  while (true) {
    PivotState<T> next = detail::rk4Step(model, s, h, d, sign, zero);
    if (sign * detail::value(next.omega) <= 0.0) {
      T dt_stop;
      s = detail::locateStop(model, s, next, h, d, sign, zero, &dt_stop);
      result.final_angle = s.theta;
      result.stop_time = T(t) + dt_stop;
      result.outcome = detail::holdOutcome(model, s.theta, d);
      if (options.record_trajectory)
        result.trajectory.push_back({detail::value(result.stop_time), detail::value(s.theta), 0.0});
      return result;
    }
    s = next;
    t += h;
    if (options.record_trajectory) result.trajectory.push_back({t, detail::value(s.theta), detail::value(s.omega)});
    if (t >= options.max_time) {
      result.final_angle = s.theta;
      result.stop_time = T(t);
      result.outcome = PivotOutcome::kTimeout;
      return result;
    }
  }
}

}  // namespace baxter_pivoting
