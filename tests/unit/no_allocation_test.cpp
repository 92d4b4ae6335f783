// The step loop must not touch the heap (DESIGN.md performance budget). This
// binary replaces the global allocation functions with counting ones; a test
// arms the counter around the code under test.

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "sim_core/dynamics/rigid_body.h"
#include "sim_core/components/rotor_stand.h"
#include "sim_core/components/vortex_lattice.h"
#include "sim_core/dynamics/rk4.h"
#include "support/synthetic_rotor.h"

// The replacements pair malloc with free themselves; GCC cannot see that.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace evtol {
namespace {

struct AllocationCounter {
  AllocationCounter() {
    g_allocations = 0;
    g_armed = true;
  }
  ~AllocationCounter() { g_armed = false; }
  long count() const { return g_allocations.load(); }
};

TEST(NoAllocation, CounterSeesAllocations) {
  AllocationCounter c;
  std::vector<double>* volatile v = new std::vector<double>(10);
  delete v;
  EXPECT_GE(c.count(), 1);  // the counter works, so a zero below means something
}

TEST(NoAllocation, RotorEvaluationAndRk4StepDoNotAllocate) {
  const Rotor rotor(test::uniform_rotor(5, 1.5, 0.15, 0.23, 18, deg_to_rad(-30.0),
                                        test::linear_airfoil(6.0, 0.01), TipLossModel::kPrandtl));
  RotorInput in;
  in.omega_radps = 100.0;
  in.collective_rad = deg_to_rad(10.0);
  in.vel_hub_mps = Vec3(20.0, 1.0, -3.0);
  in.density_kgpm3 = 1.2;
  in.speed_of_sound_mps = 340.0;
  std::vector<Vec3> ext(static_cast<std::size_t>(5 * 18), Vec3(0.0, 0.0, 1.0));
  in.vel_external_hub_mps = ext;
  in.ground_inflow_factor = 0.05;
  RotorStand stand{rotor, in};
  StateVector x = StateVector::Zero(rotor.state_size());
  x[1] = 0.05;
  rotor.write_uniform_inflow({0.05, 0.0, 0.0}, x.data());
  rotor.write_uniform_inflow({0.05, 0.0, 0.0}, x.data());
  Rk4 rk4(rotor.state_size());

  RigidBodyParams bp;
  bp.mass_kg = 2000.0;
  bp.inertia_body_kgm2 = Vec3(4100.0, 7000.0, 10500.0).asDiagonal();
  const RigidBody body(bp);
  double xb[RigidBody::kStateSize] = {0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0.1, 0, 0};
  double xbd[RigidBody::kStateSize];

  AllocationCounter c;
  for (int i = 0; i < 200; ++i) {
    rk4.step(stand, i * 0.005, 0.005, x);
    body.derivative(xb, {}, Vec3(0, 0, 9.8), xbd);
  }
  EXPECT_EQ(c.count(), 0);
  EXPECT_TRUE(x.allFinite());
}

TEST(NoAllocation, VortexLatticeEvaluationDoesNotAllocate) {
  LiftingSurfaceParams s;
  s.name = "wing";
  s.span_m = 8.0;
  s.root_chord_m = 1.36;
  s.taper = 0.57;
  s.panels_spanwise = 20;
  s.panels_chordwise = 2;
  s.control_chord_fraction = 0.3;
  s.controls = {{"aileron_right", 0.6, 0.9, ControlSurfaceParams::Side::kRight},
                {"aileron_left", 0.6, 0.9, ControlSurfaceParams::Side::kLeft}};
  const VortexLattice vl({s});
  auto out = vl.make_output();
  auto ws = vl.make_workspace();
  const double defl[2] = {0.1, -0.1};
  const double zero[2] = {0.0, 0.0};
  VortexLatticeInput in;
  in.vel_air_body_mps = Vec3(-60.0, 0.0, -4.0);
  in.density_kgpm3 = 1.2;
  // With the ground image (ground_effect.h) fed back through the external hook, and a
  // turbulence gradient on two calls in three.
  std::vector<Vec3> image(static_cast<std::size_t>(vl.panel_count()), Vec3::Zero());
  Mat3 gradient;
  gradient << 0.0, 0.0, 0.0, -0.02, 0.0, 0.0, 0.05, 0.03, 0.0;
  AllocationCounter c;
  for (int i = 0; i < 20; ++i) {
    in.deflection_rad = (i % 2) ? std::span<const double>(defl) : std::span<const double>(zero);
    in.wind_gradient_body_per_s = (i % 3) ? gradient : Mat3::Zero();
    vl.evaluate(in, ws, out);
    vl.ground_image_velocities(out.gamma, Vec3(0.0, 0.0, 1.0), 2.0, 1.0, image);
    in.vel_external_body_mps = image;
  }
  EXPECT_EQ(c.count(), 0);
}

}  // namespace
}  // namespace evtol
