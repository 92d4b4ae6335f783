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

RotorInput input_for(const SteadyCondition& c) {
  RotorInput in;
  in.omega_radps = c.omega_radps;
  in.collective_rad = c.collective_rad;
  in.vel_hub_mps = c.vel_hub_mps;
  in.density_kgpm3 = c.density_kgpm3;
  in.speed_of_sound_mps = c.speed_of_sound_mps;
  in.viscosity_pas = c.viscosity_pas;
  in.ground_inflow_factor = c.ground_inflow_factor;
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

// The unknowns of the steady solve: Pitt-Peters [l0, lx, ly]; annular inflow
// [lambda_0 .. lambda_n-1, sigma_0 .. sigma_n-1, lx, ly] (l0 is the lambdas' mean, set
// from them).
class InflowUnknowns {
 public:
  explicit InflowUnknowns(const Rotor& r) : rotor_(r), n_ann_(r.annulus_count()) {}
  int size() const { return n_ann_ > 0 ? 2 * n_ann_ + 2 : 3; }
  // Indices into the rotor's state slice of the unknowns, in order (the swirl states
  // follow the annuli's).
  int index(int k) const {
    if (n_ann_ == 0) return 1 + k;
    return k < 2 * n_ann_ ? rotor_.annulus_offset() + k : 2 + (k - 2 * n_ann_);
  }
  // Rotor state (azimuth 0, hinges 0) holding the unknowns u.
  void to_state(const Eigen::VectorXd& u, std::vector<double>& x) const {
    x.assign(static_cast<std::size_t>(rotor_.state_size()), 0.0);
    for (int k = 0; k < size(); ++k) x[static_cast<std::size_t>(index(k))] = u[k];
    if (n_ann_ > 0) {
      double mean = 0.0;
      for (int j = 0; j < n_ann_; ++j) mean += rotor_.annulus_weights()[static_cast<std::size_t>(j)] * u[j];
      x[1] = mean;
    }
  }
  // Uniform start: every annulus (or l0) at l0, harmonics zero.
  Eigen::VectorXd uniform(double l0) const {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(size());
    for (int k = 0; k < (n_ann_ > 0 ? n_ann_ : 1); ++k) u[k] = l0;
    return u;
  }
  // How many leading unknowns are mean inflows (one per annulus, or l0).
  int mean_count() const { return n_ann_ > 0 ? n_ann_ : 1; }

 private:
  const Rotor& rotor_;
  int n_ann_;
};

struct Averager {
  const Rotor& rotor;
  const SteadyCondition& c;
  int n;
  InflowUnknowns unknowns;
  std::vector<Vec3> ext;  // external velocity per azimuth sample and element, read once

  Averager(const Rotor& r, const SteadyCondition& cond, int samples)
      : rotor(r), c(cond), n(samples), unknowns(r) {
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

  // Mean over one blade passage of the inflow equations' d/dtau at the unknowns u
  // (zero at the steady state: the equations are linear in the loads, so the mean
  // of the rates is the rate of the mean loads); the mean loads into `mean`.
  Eigen::VectorXd residual(const Eigen::VectorXd& u, RotorOutput* mean) const {
    RotorInput in = input_for(c);
    MeanOutput acc;
    const double passage = 2.0 * kPi / rotor.params().blades;
    const std::size_t per = static_cast<std::size_t>(rotor.params().blades * rotor.element_count());
    std::vector<double> x, xdot(static_cast<std::size_t>(rotor.state_size()));
    unknowns.to_state(u, x);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(u.size());
    const double R = rotor.params().radius_m;
    const double rate = std::abs(c.omega_radps) * R >= Rotor::kMinTipSpeed_mps ? std::abs(c.omega_radps)
                                                                               : Rotor::kMinTipSpeed_mps / R;
    for (int i = 0; i < n; ++i) {
      x[0] = passage * i / n;
      if (!ext.empty()) in.vel_external_hub_mps = std::span<const Vec3>(ext.data() + static_cast<std::size_t>(i) * per, per);
      RotorOutput o;
      rotor.evaluate(in, x.data(), o, xdot.data());  // rigid hub only (see solve_steady)
      acc.add(o);
      for (int k = 0; k < u.size(); ++k) g[k] += xdot[static_cast<std::size_t>(unknowns.index(k))] / (rate * n);
    }
    if (mean) *mean = acc.mean();
    return g;
  }
};

}  // namespace

namespace {

// Hinged hubs: the hinge motions are part of the periodic solution, so march the
// whole rotor in time (RK4, 144 steps per revolution) from the rigid-hub inflow
// and average over whole revolutions until the revolution-mean thrust and inflow
// change by less than 1e-7 (relative) between revolutions.
SteadyResult march_periodic(const Rotor& rotor, const SteadyCondition& c, const SteadyResult& start) {
  const RotorStand stand{rotor, input_for(c)};
  StateVector x = StateVector::Zero(rotor.state_size());
  // The rigid rotor's inflow states, moved to where the hinged rotor keeps them.
  x[1] = start.inflow.l0;
  x[2] = start.inflow.lx;
  x[3] = start.inflow.ly;
  for (int j = 0; j < 2 * rotor.annulus_count(); ++j) {
    x[rotor.annulus_offset() + j] = start.state[static_cast<std::size_t>(Rotor::kRigidHubStateSize + j)];
  }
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
  res.state.assign(x.data(), x.data() + x.size());
  res.state[0] = 0.0;
  return res;
}

// Relaxation (explicit pseudo-time steps of the inflow equations' own stable
// dynamics) until near the root, then Newton. Steps never cross lambda = mu_z + l0 = 0
// (for each annulus: mu_z + lambda_j = 0), the singular line between the two branches.
SteadyResult solve_from(const Averager& avg, Eigen::VectorXd l, double mu_z, double mu) {
  SteadyResult res;
  const int nu = static_cast<int>(l.size()), nm = avg.unknowns.mean_count();
  auto residual = [&](const Eigen::VectorXd& x) { return avg.residual(x, nullptr); };
  // The mean inflow of unknowns u (l0, or the annuli's weighted mean).
  auto mean_of = [&](const Eigen::VectorXd& u) {
    if (nm == 1) return u[0];
    double m = 0.0;
    for (int k = 0; k < nm; ++k) m += avg.rotor.annulus_weights()[static_cast<std::size_t>(k)] * u[k];
    return m;
  };
  const double side = (mu_z + mean_of(l)) >= 0.0 ? 1.0 : -1.0;
  // The branch is the disc's: single annuli may cross (an inboard annulus of a
  // twisted blade can carry negative load in hover). In edgewise flow (mu above the
  // inflow's scale) the mass flow never vanishes and there is no line to keep off.
  const bool axial_branch = mu < 0.05;
  auto limited = [&](const Eigen::VectorXd& from, Eigen::VectorXd step) {
    if (!axial_branch) return Eigen::VectorXd(from + step);
    const double gap = side * (mu_z + mean_of(from));  // distance to the singular line
    const double ds = mean_of(step);
    if (side * ds < -0.5 * gap) step *= 0.5 * gap / std::abs(ds);
    return Eigen::VectorXd(from + step);
  };
  Eigen::VectorXd g = residual(l);
  // The annular inflow's swirl near the tip relaxes slowly (its rate carries F), so its
  // relaxation only brings the start near the root; Newton does the rest.
  const double relax_tol = nm > 1 ? 1e-3 : 1e-5;
  const int relax_steps = nm > 1 ? 100 : 500;
  for (int it = 0; it < relax_steps && g.cwiseAbs().maxCoeff() > relax_tol; ++it) {
    Eigen::VectorXd step = 0.5 * g;
    if (step.cwiseAbs().maxCoeff() > 0.01) step *= 0.01 / step.cwiseAbs().maxCoeff();
    l = limited(l, step);
    g = residual(l);
  }
  // Jacobian by forward differences. The annular inflow's annuli couple to one another
  // only weakly (through the harmonics and the mean's skew), so its first pass perturbs
  // all annuli's inflow at once and all their swirl at once and keeps each annulus's own
  // 2 x 2 block (and the harmonic columns whole): 4 residuals per Newton step instead of
  // 2 n + 2, an inexact Newton whose line search guards it. If that pass does not
  // converge, the full Jacobian follows.
  const double h = 1e-6;
  Eigen::MatrixXd J(nu, nu);
  auto full_jacobian = [&] {
    for (int k = 0; k < nu; ++k) {
      Eigen::VectorXd d = Eigen::VectorXd::Zero(nu);
      d[k] = h;
      J.col(k) = (residual(l + d) - g) / h;
    }
  };
  auto grouped_jacobian = [&] {
    J.setZero();
    for (int group = 0; group < 2; ++group) {
      Eigen::VectorXd d = Eigen::VectorXd::Zero(nu);
      d.segment(group * nm, nm).setConstant(h);
      const Eigen::VectorXd r = (residual(l + d) - g) / h;
      for (int j = 0; j < nm; ++j) {
        J(j, group * nm + j) = r[j];
        J(nm + j, group * nm + j) = r[nm + j];
      }
    }
    for (int k = 2 * nm; k < nu; ++k) {
      Eigen::VectorXd d = Eigen::VectorXd::Zero(nu);
      d[k] = h;
      J.col(k) = (residual(l + d) - g) / h;
    }
  };
  const Eigen::VectorXd l_start = l, g_start = g;
  for (int pass = nm > 1 ? 0 : 1; pass < 2 && !res.converged; ++pass) {
    if (pass == 1 && nm > 1) {
      l = l_start;
      g = g_start;
    }
    for (int it = 1; it <= 60; ++it) {
      if (pass == 0) {
        grouped_jacobian();
      } else {
        full_jacobian();
      }
      Eigen::VectorXd step = -J.fullPivLu().solve(g);
      if (!step.allFinite()) step = 0.5 * g;  // pseudo-time fallback
      // Backtracking: accept the first step that reduces the residual.
      double t = 1.0;
      Eigen::VectorXd l_new = limited(l, step), g_new = residual(l_new);
      while (g_new.norm() > g.norm() && t > 1e-3) {
        t *= 0.5;
        l_new = limited(l, t * step);
        g_new = residual(l_new);
      }
      res.residual = (l_new - l).cwiseAbs().maxCoeff();
      const bool stalled = res.residual == 0.0;
      l = l_new;
      g = g_new;
      res.iterations = it;
      if (g.cwiseAbs().maxCoeff() < 1e-10) {
        res.converged = true;
        break;
      }
      if (stalled) break;  // no step moves (the branch limit): this start has failed
    }
  }
  avg.unknowns.to_state(l, res.state);
  res.inflow = {res.state[1], res.state[2], res.state[3]};
  return res;
}

}  // namespace

SteadyResult solve_steady(const Rotor& rotor, const SteadyCondition& c, int azimuth_samples) {
  if (rotor.params().hinges.states_per_blade() > 0) {
    RotorParams rigid = rotor.params();
    rigid.hinges = BladeHinges{};
    const SteadyResult start = solve_steady(Rotor(rigid), c, azimuth_samples);
    return march_periodic(rotor, c, start);
  }
  const Averager avg(rotor, c, std::max(1, azimuth_samples));
  RotorOutput o;
  avg.residual(avg.unknowns.uniform(0.0), &o);
  const double mu_z = o.flow.mu_z, ct = std::abs(o.loads.ct);
  // Starting points from axial momentum theory for the thrust at zero induced
  // velocity: the normal (helicopter) branch l0 = -mu_z/2 + sqrt(mu_z^2/4 + CT/2),
  // flow through the disc in the thrust-producing sense, and the windmill branch
  // l0 = -mu_z/2 - sqrt(mu_z^2/4 - CT/2), which exists in descent faster than
  // 2 v_h. The inflow equations admit both there; momentum theory says the
  // windmill brake state is the physical one, so it is tried first when it
  // exists. Between 0 and 2 v_h of descent (vortex-ring state, where momentum
  // theory has no valid solution) the model follows the normal branch: finite and
  // continuous, but without the empirical vortex-ring corrections (Young 1978,
  // Johnson 2005) that a later issue may add. A time-domain run chooses its branch
  // by continuity. The annular inflow starts uniform at the same value.
  const double sign = o.ct < 0.0 ? -1.0 : 1.0;
  const double normal = -0.5 * mu_z + sign * std::sqrt(0.25 * mu_z * mu_z + ct / 2.0);
  const double disc = 0.25 * mu_z * mu_z - ct / 2.0;
  const double windmill = -0.5 * mu_z - sign * std::sqrt(std::max(disc, 0.0));
  // In descent the windmill root, if any, is looked for first (its thrust is lower
  // than the zero-inflow estimate, so `disc` alone cannot tell whether it exists).
  const bool windmill_exists = sign * mu_z < 0.0;
  SteadyResult res = solve_from(avg, avg.unknowns.uniform(windmill_exists ? windmill : normal), mu_z, o.flow.mu);
  if (windmill_exists && res.converged && sign * (mu_z + res.inflow.l0) > 0.0) res.converged = false;
  if (!res.converged) {
    const SteadyResult alt =
        solve_from(avg, avg.unknowns.uniform(windmill_exists ? normal : windmill), mu_z, o.flow.mu);
    if (alt.converged) res = alt;
  }
  // Neither start converged (the annuli of a rotor in the vortex-ring state can sit on
  // different branches): march the rotor's own inflow dynamics in time instead, from
  // the normal branch, and take its periodic state if it settles.
  if (!res.converged && rotor.annulus_count() > 0) {
    SteadyResult start;
    avg.unknowns.to_state(avg.unknowns.uniform(normal), start.state);
    start.inflow = {start.state[1], start.state[2], start.state[3]};
    const SteadyResult marched = march_periodic(rotor, c, start);
    if (marched.converged) return marched;
  }
  Eigen::VectorXd u(avg.unknowns.size());
  for (int k = 0; k < u.size(); ++k) u[k] = res.state[static_cast<std::size_t>(avg.unknowns.index(k))];
  avg.residual(u, &res.mean);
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
