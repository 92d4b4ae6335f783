#include "sim_core/components/rotor_steady.h"

#include <span>
#include <vector>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

#include "sim_core/components/rotor_stand.h"
#include "sim_core/dynamics/rk4.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

using V3 = Eigen::Vector3d;

RotorInput input_for(const SteadyCondition& c) {
  RotorInput in;
  in.omega_radps = c.omega_radps;
  in.collective_rad = c.collective_rad;
  in.vel_hub_mps = c.vel_hub_mps;
  in.density_kgpm3 = c.density_kgpm3;
  in.speed_of_sound_mps = c.speed_of_sound_mps;
  return in;
}

// Mean of rotor outputs over equally spaced samples; coefficients are the means of
// the sampled coefficients, the flow that of the last sample (it is steady).
class MeanOutput {
 public:
  void add(const RotorOutput& o) {
    RotorOutput& s = sum_;
    s.force_hub_n += o.force_hub_n;
    s.moment_hub_nm += o.moment_hub_nm;
    s.thrust_n += o.thrust_n;
    s.torque_nm += o.torque_nm;
    s.power_w += o.power_w;
    s.loads.ct += o.loads.ct;
    s.loads.c1x += o.loads.c1x;
    s.loads.c1y += o.loads.c1y;
    s.ct += o.ct;
    s.cq += o.cq;
    area_sum_ += o.tip_loss_area_fraction;
    s.flow = o.flow;
    s.mu = o.mu;
    s.lambda = o.lambda;
    ++n_;
  }
  RotorOutput mean() const {
    RotorOutput m = sum_;
    const double k = 1.0 / std::max(n_, 1);
    m.force_hub_n *= k;
    m.moment_hub_nm *= k;
    m.thrust_n *= k;
    m.torque_nm *= k;
    m.power_w *= k;
    m.loads = {sum_.loads.ct * k, sum_.loads.c1x * k, sum_.loads.c1y * k};
    m.ct *= k;
    m.cq *= k;
    m.cp = m.cq;
    m.tip_loss_area_fraction = area_sum_ * k;
    return m;
  }

 private:
  RotorOutput sum_;
  double area_sum_ = 0.0;
  int n_ = 0;
};

struct Averager {
  const Rotor& rotor;
  const SteadyCondition& c;
  int n;
  std::vector<Vec3> ext;  // external velocity per azimuth sample and element, read once

  Averager(const Rotor& r, const SteadyCondition& cond, int samples) : rotor(r), c(cond), n(samples) {
    if (!c.external_velocity_hub) return;
    const double passage = 2.0 * kPi / rotor.params().blades;
    const int nb = rotor.params().blades, ne = rotor.element_count();
    ext.resize(static_cast<std::size_t>(n * nb * ne));
    for (int i = 0; i < n; ++i) {
      for (int b = 0; b < nb; ++b) {
        for (int e = 0; e < ne; ++e) {
          ext[static_cast<std::size_t>((i * nb + b) * ne + e)] =
              c.external_velocity_hub(rotor.element_position_hub(b, e, passage * i / n));
        }
      }
    }
  }

  // Mean loads at inflow state l; returns the Pitt-Peters steady map T(l).
  V3 map(const V3& l, RotorOutput* mean) const {
    RotorInput in = input_for(c);
    MeanOutput acc;
    const double passage = 2.0 * kPi / rotor.params().blades;
    const std::size_t per = static_cast<std::size_t>(rotor.params().blades * rotor.element_count());
    for (int i = 0; i < n; ++i) {
      const double x[Rotor::kRigidHubStateSize] = {passage * i / n, l[0], l[1], l[2]};
      if (!ext.empty()) in.vel_external_hub_mps = std::span<const Vec3>(ext.data() + static_cast<std::size_t>(i) * per, per);
      RotorOutput o;
      rotor.evaluate(in, x, o, nullptr);  // rigid hub only (see solve_steady)
      acc.add(o);
    }
    const RotorOutput m = acc.mean();
    if (mean) *mean = m;
    const InflowState s{l[0], l[1], l[2]};
    const InflowState t = PittPetersInflow::steady(s, m.flow, m.loads);
    return {t.l0, t.lx, t.ly};
  }
};

}  // namespace

namespace {

// Hinged hubs: the hinge motions are part of the periodic solution, so march the
// whole rotor in time (RK4, 144 steps per revolution) from the rigid-hub inflow
// and average over whole revolutions until the revolution-mean thrust and inflow
// change by less than 1e-7 (relative) between revolutions.
SteadyResult march_periodic(const Rotor& rotor, const SteadyCondition& c, const InflowState& start) {
  const RotorStand stand{rotor, input_for(c)};
  StateVector x = StateVector::Zero(rotor.state_size());
  x[1] = start.l0;
  x[2] = start.lx;
  x[3] = start.ly;
  Rk4 rk4(rotor.state_size());
  constexpr int kSteps = 144;
  const double h = 2.0 * kPi / (std::max(c.omega_radps, 1e-6) * kSteps);
  SteadyResult res;
  double prev_thrust = 0.0, prev_l0 = 0.0;
  for (int rev = 1; rev <= 400; ++rev) {
    MeanOutput acc;
    for (int i = 0; i < kSteps; ++i) {
      RotorOutput o;
      rotor.evaluate(stand.input, x.data(), o, nullptr);
      acc.add(o);
      rk4.step(stand, 0.0, h, x);
    }
    res.mean = acc.mean();
    res.iterations = rev;
    res.inflow = {x[1], x[2], x[3]};
    const double scale = std::max(std::abs(res.mean.thrust_n), 1e-9);
    res.residual = std::max(std::abs(res.mean.thrust_n - prev_thrust) / scale, std::abs(x[1] - prev_l0));
    if (rev > 3 && res.residual < 1e-7) {
      res.converged = true;
      break;
    }
    prev_thrust = res.mean.thrust_n;
    prev_l0 = x[1];
  }
  return res;
}

// Relaxation (explicit pseudo-time steps of l' = L C - l, the inflow equations'
// own stable dynamics) until near the root, then Newton. Steps never cross
// lambda = mu_z + l0 = 0, the singular line between the two branches.
SteadyResult solve_from(const Averager& avg, V3 l, double mu_z) {
  SteadyResult res;
  auto residual = [&](const V3& x) { return V3(avg.map(x, nullptr) - x); };
  const double side = (mu_z + l[0]) >= 0.0 ? 1.0 : -1.0;
  auto limited = [&](const V3& from, V3 step) {
    const double gap = side * (mu_z + from[0]);  // distance to the singular line
    if (side * step[0] < -0.5 * gap) step *= 0.5 * gap / std::abs(step[0]);
    return V3(from + step);
  };
  V3 g = residual(l);
  for (int it = 0; it < 500 && g.cwiseAbs().maxCoeff() > 1e-5; ++it) {
    V3 step = 0.3 * g;
    if (step.norm() > 0.01) step *= 0.01 / step.norm();
    l = limited(l, step);
    g = residual(l);
  }
  for (int it = 1; it <= 60; ++it) {
    Eigen::Matrix3d J;
    for (int k = 0; k < 3; ++k) {
      V3 d = V3::Zero();
      d[k] = 1e-6;
      J.col(k) = (residual(l + d) - g) / 1e-6;
    }
    V3 step = -J.fullPivLu().solve(g);
    if (!step.allFinite()) step = 0.5 * g;  // fixed-point fallback
    // Backtracking: accept the first step that reduces the residual.
    double t = 1.0;
    V3 l_new = limited(l, step), g_new = residual(l_new);
    while (g_new.norm() > g.norm() && t > 1e-3) {
      t *= 0.5;
      l_new = limited(l, t * step);
      g_new = residual(l_new);
    }
    res.residual = (l_new - l).cwiseAbs().maxCoeff();
    l = l_new;
    g = g_new;
    res.iterations = it;
    if (g.cwiseAbs().maxCoeff() < 1e-10) {
      res.converged = true;
      break;
    }
  }
  res.inflow = {l[0], l[1], l[2]};
  return res;
}

}  // namespace

SteadyResult solve_steady(const Rotor& rotor, const SteadyCondition& c, int azimuth_samples) {
  if (rotor.state_size() > Rotor::kRigidHubStateSize) {
    RotorParams rigid = rotor.params();
    rigid.hinges = BladeHinges{};
    const SteadyResult start = solve_steady(Rotor(rigid), c, azimuth_samples);
    return march_periodic(rotor, c, start.inflow);
  }
  const Averager avg(rotor, c, std::max(1, azimuth_samples));
  RotorOutput o;
  avg.map(V3::Zero(), &o);
  const double mu_z = o.flow.mu_z, ct = std::abs(o.loads.ct);
  // Starting points from axial momentum theory for the thrust at zero induced
  // velocity: the normal (helicopter) branch l0 = -mu_z/2 + sqrt(mu_z^2/4 + CT/2),
  // flow through the disc in the thrust-producing sense, and the windmill branch
  // l0 = -mu_z/2 - sqrt(mu_z^2/4 - CT/2), which exists in descent faster than
  // 2 v_h. The Pitt-Peters equations admit both there; momentum theory says the
  // windmill brake state is the physical one, so it is tried first when it
  // exists. Between 0 and 2 v_h of descent (vortex-ring state, where momentum
  // theory has no valid solution) the model follows the normal branch: finite and
  // continuous, but without the empirical vortex-ring corrections (Young 1978,
  // Johnson 2005) that a later issue may add. A time-domain run chooses its branch
  // by continuity.
  const double sign = o.ct < 0.0 ? -1.0 : 1.0;
  const double normal = -0.5 * mu_z + sign * std::sqrt(0.25 * mu_z * mu_z + ct / 2.0);
  const double disc = 0.25 * mu_z * mu_z - ct / 2.0;
  const double windmill = -0.5 * mu_z - sign * std::sqrt(std::max(disc, 0.0));
  // In descent the windmill root, if any, is looked for first (its thrust is lower
  // than the zero-inflow estimate, so `disc` alone cannot tell whether it exists).
  const bool windmill_exists = sign * mu_z < 0.0;
  SteadyResult res = solve_from(avg, V3(windmill_exists ? windmill : normal, 0.0, 0.0), mu_z);
  if (windmill_exists && res.converged && sign * (mu_z + res.inflow.l0) > 0.0) res.converged = false;
  if (!res.converged) {
    const SteadyResult alt = solve_from(avg, V3(windmill_exists ? normal : windmill, 0.0, 0.0), mu_z);
    if (alt.converged) res = alt;
  }
  avg.map(V3(res.inflow.l0, res.inflow.lx, res.inflow.ly), &res.mean);
  return res;
}

SteadyResult trim_thrust(const Rotor& rotor, SteadyCondition c, double thrust_n,
                         double* collective_rad_out, int azimuth_samples) {
  auto thrust_at = [&](double coll, SteadyResult* r) {
    c.collective_rad = coll;
    *r = solve_steady(rotor, c, azimuth_samples);
    return r->mean.thrust_n - thrust_n;
  };
  SteadyResult r0, r1;
  double x0 = deg_to_rad(0.0), x1 = deg_to_rad(10.0);
  double f0 = thrust_at(x0, &r0), f1 = thrust_at(x1, &r1);
  for (int it = 0; it < 50; ++it) {
    if (std::abs(f1) < 1e-9 * std::max(1.0, std::abs(thrust_n)) && r1.converged) {
      if (collective_rad_out) *collective_rad_out = x1;
      return r1;
    }
    double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
    if (!std::isfinite(x2)) x2 = 0.5 * (x0 + x1);
    x2 = std::clamp(x2, deg_to_rad(-30.0), deg_to_rad(45.0));
    x0 = x1;
    f0 = f1;
    x1 = x2;
    f1 = thrust_at(x1, &r1);
  }
  throw std::runtime_error("trim_thrust: rotor '" + rotor.params().name + "' cannot reach " +
                           std::to_string(thrust_n) + " N for collective in [-30, 45] deg");
}

}  // namespace evtol
