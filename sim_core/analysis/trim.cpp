#include "sim_core/analysis/trim.h"

#include <cmath>

#include <Eigen/LU>

#include "sim_core/analysis/averaged_dynamics.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

struct Evaluation {
  Eigen::Vector3d residual;  // du/dt, dw/dt, dq/dt (last scaled by 1 m)
  AircraftLoads loads;
  StateVector x;
  AircraftControls controls;
};

class TrimProblem {
 public:
  TrimProblem(const Aircraft& a, const TrimRequest& r) : a_(a), r_(r), ws_(a.make_workspace()) {
    // Which control surfaces are pitch effectors (by name).
    for (const auto& surf : a_.params().surfaces) {
      for (const auto& c : surf.controls) {
        tail_.push_back(c.name.find("ruddervator") != std::string::npos ||
                        c.name.find("elevator") != std::string::npos);
      }
    }
  }

  Evaluation evaluate(const Eigen::Vector3d& z) {
    const double theta = z[0], coll = z[1], p = z[2];
    Evaluation e;
    e.controls = a_.make_controls();
    for (int i = 0; i < a_.rotor_count(); ++i) {
      const double x_hub = a_.params().rotors[static_cast<std::size_t>(i)].rotor.hub_pos_body_m.x();
      e.controls.rotor_speed_radps[static_cast<std::size_t>(i)] = r_.rotor_speed_radps;
      e.controls.rotor_collective_rad[static_cast<std::size_t>(i)] = coll + (x_hub > 0.0 ? p : -p) * std::cos(r_.tilt_rad);
      e.controls.tilt_cmd_rad[static_cast<std::size_t>(i)] = r_.tilt_rad;
    }
    for (std::size_t k = 0; k < tail_.size(); ++k) e.controls.deflection_rad[k] = tail_[k] ? -p : 0.0;

    RigidBodyState s;
    s.pos_ned_m = Vec3(0.0, 0.0, -r_.altitude_m);
    s.q_ned_body = quat_from_euler({0.0, theta, 0.0});
    s.vel_body_mps = s.q_ned_body.conjugate() * Vec3(r_.airspeed_mps, 0.0, 0.0);
    const AveragedDynamics d = averaged_dynamics(a_, e.controls, s, ws_);
    e.residual = Eigen::Vector3d(d.accel[0], d.accel[2], d.accel[4]);
    e.loads = d.loads;
    e.x = d.x;
    return e;
  }

 private:
  const Aircraft& a_;
  TrimRequest r_;
  Aircraft::Workspace ws_;
  std::vector<bool> tail_;
};

TrimResult solve_from(const Aircraft& aircraft, const TrimRequest& request) {
  TrimProblem prob(aircraft, request);
  Eigen::Vector3d z(request.pitch_guess_rad, request.collective_guess_rad, 0.0);
  Evaluation e = prob.evaluate(z);
  TrimResult res;
  for (int it = 1; it <= 40; ++it) {
    Eigen::Matrix3d J;
    const double h = 1e-5;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d dz = Eigen::Vector3d::Zero();
      dz[k] = h;
      J.col(k) = (prob.evaluate(z + dz).residual - e.residual) / h;
    }
    Eigen::Vector3d step = -J.fullPivLu().solve(e.residual);
    // Limit steps to 5 deg in any unknown, then backtrack on the residual norm.
    const double big = step.cwiseAbs().maxCoeff();
    if (big > deg_to_rad(5.0)) step *= deg_to_rad(5.0) / big;
    double t = 1.0;
    Evaluation next = prob.evaluate(z + step);
    while (next.residual.norm() > e.residual.norm() && t > 1e-3) {
      t *= 0.5;
      next = prob.evaluate(z + t * step);
    }
    if (next.residual.norm() > e.residual.norm()) break;  // no descent: report, do not wander
    z += t * step;
    e = next;
    res.iterations = it;
    if (e.residual.cwiseAbs().maxCoeff() < 1e-6) {
      res.converged = true;
      break;
    }
  }
  res.residual_mps2 = e.residual.cwiseAbs().maxCoeff();
  res.pitch_rad = z[0];
  res.collective_rad = z[1];
  res.pitch_control_rad = z[2];
  res.elevator_rad = -z[2];
  res.controls = e.controls;
  res.state = e.x;
  res.loads = e.loads;
  return res;
}

}  // namespace

TrimResult trim_level_flight(const Aircraft& aircraft, const TrimRequest& request) {
  TrimResult best = solve_from(aircraft, request);
  for (double guess_deg : {5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0}) {
    if (best.converged) break;
    TrimRequest r = request;
    r.collective_guess_rad = deg_to_rad(guess_deg);
    TrimResult t = solve_from(aircraft, r);
    if (t.converged || t.residual_mps2 < best.residual_mps2) best = std::move(t);
  }
  return best;
}

}  // namespace evtol
