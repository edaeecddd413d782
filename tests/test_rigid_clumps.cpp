// Rigid clumps (aggregates = "rigid"): mass properties of a union of spheres against closed
// forms, free flight (rigid distances, momentum), torque-free precession against an independent
// integration of Euler's equations, and contacts acting on the body.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/clump_mass.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

const double kRho = 2600.0;

double sphere_mass(double r) { return kRho * 4.0 / 3.0 * M_PI * r * r * r; }

// Spherical cap of height h on a sphere of radius R: volume and moment of inertia about its axis.
double cap_volume(double R, double h) { return M_PI * h * h * (3.0 * R - h) / 3.0; }
double cap_axial_inertia(double R, double h) {
  return kRho * M_PI * h * h * h * (20.0 * R * R - 15.0 * R * h + 3.0 * h * h) / 30.0;
}

// Six overlapping spheres with three distinct principal moments.
template <int D>
void asymmetric_clump(Simulation<D>& sim, std::int32_t clump, const typename Dim<D>::Vec& at) {
  using Vec = typename Dim<D>::Vec;
  std::vector<Eigen::Vector3d> offsets = {{0, 0, 0},       {1.8e-3, 0, 0}, {3.6e-3, 0, 0},
                                          {0, 1.7e-3, 0},  {1.2e-3, 2.9e-3, 0}, {0.6e-3, 0.4e-3, 1.5e-3}};
  std::vector<double> radii = {1.0e-3, 0.9e-3, 1.1e-3, 0.8e-3, 0.7e-3, 0.9e-3};
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    if (D == 2 && offsets[k].z() != 0.0) continue;
    Vec x = at;
    for (int d = 0; d < D; ++d) x[d] += offsets[k][d];
    const auto i = test::add_sphere(sim, x, radii[k]);
    sim.particles.clump[i] = clump;
  }
}

template <int D>
void rigid_material(Simulation<D>& sim) {
  test::single_material(sim, kRho, test::interface(1e9, 0.0, 0.0, 0.0, 0.0));
  sim.interfaces.set_clumps_rigid(true);
}

// Largest relative change of any member-to-member distance from the start.
template <int D>
double worst_distance_change(const Simulation<D>& sim, const std::vector<double>& d0) {
  const auto& x = sim.particles.position;
  double worst = 0.0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j, ++k)
      worst = std::max(worst, std::abs((x[j] - x[i]).norm() - d0[k]) / d0[k]);
  return worst;
}

template <int D>
std::vector<double> distances(const Simulation<D>& sim) {
  const auto& x = sim.particles.position;
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) d.push_back((x[j] - x[i]).norm());
  return d;
}

}  // namespace

TEST_CASE("union mass properties: spheres apart are exact, a lens is removed once", "[clumps]") {
  const double R = 1e-3;
  SECTION("two spheres apart: sum of spheres and parallel axes, to round-off") {
    const auto mp = union_mass_properties({{0, 0, 0}, {3e-3, 0, 0}}, {R, R}, kRho);
    const double m = sphere_mass(R);
    CHECK(mp.mass_kg == Approx(2 * m).epsilon(1e-14));
    CHECK(mp.centre_m.x() == Approx(1.5e-3).epsilon(1e-14));
    CHECK(mp.inertia_kg_m2(0, 0) == Approx(2 * 0.4 * m * R * R).epsilon(1e-14));
    CHECK(mp.inertia_kg_m2(1, 1) == Approx(2 * (0.4 * m * R * R + m * 1.5e-3 * 1.5e-3)).epsilon(1e-14));
    CHECK(mp.overlap_volume_m3 == 0.0);
  }
  SECTION("two equal spheres overlapping by 40 % of a radius: the lens of closed form") {
    const double d = 1.6e-3, h = R - 0.5 * d;  // each sphere's cap inside the other
    // Tilted axis, so the columns do not line up with it.
    const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 0.7, 0.4).normalized();
    const auto mp = union_mass_properties({Eigen::Vector3d::Zero(), d * axis}, {R, R}, kRho);
    const double lens = 2.0 * cap_volume(R, h);
    const double m = 2.0 * sphere_mass(R) - kRho * lens;
    // Tolerances: the column rule integrates the lens (4 % of the volume here) to 0.2 % of itself at
    // width R/24 (measured 0.17 %; 0.34 % at R/12, 0.06 % at R/48: it converges as h^1.5, the rim's
    // square-root edge), so 1e-4 of the mass (measured 4.9e-5) and 2e-4 of the inertia (8e-6).
    CHECK(mp.overlap_volume_m3 == Approx(lens).epsilon(2e-3));
    const auto fine = union_mass_properties({Eigen::Vector3d::Zero(), d * axis}, {R, R}, kRho, 1.0 / 48.0);
    CHECK(std::abs(fine.overlap_volume_m3 - lens) < 0.5 * std::abs(mp.overlap_volume_m3 - lens));
    CHECK(mp.mass_kg == Approx(m).epsilon(1e-4));
    // The centre sits on the midpoint by symmetry; the columns break it by their width (R/24) times
    // the lens's share of the mass, squared: measured 1.8e-5 R.
    CHECK((mp.centre_m - 0.5 * d * axis).norm() < 5e-5 * R);
    const double axial = 2.0 * 0.4 * sphere_mass(R) * R * R - 2.0 * cap_axial_inertia(R, h);
    CHECK(axis.dot(mp.inertia_kg_m2 * axis) == Approx(axial).epsilon(2e-4));
  }
}

TEMPLATE_TEST_CASE_SIG("a rigid clump in free flight stays rigid and keeps its momentum", "[clumps]", ((int D), D), 2,
                       3) {
  using Vec = typename Dim<D>::Vec;
  using Ang = typename Dim<D>::Ang;
  Simulation<D> sim;
  rigid_material(sim);
  asymmetric_clump(sim, 0, Vec::Zero());
  sim.time_step.fixed_s = 2e-5;
  sim.time_step.enforce_limit = false;
  sim.initialise();
  REQUIRE(sim.has_rigid_clumps());
  REQUIRE(sim.pairs.j.empty());  // no pair inside one rigid body
  Vec v;
  Ang w;
  if constexpr (D == 2) {
    v = Vec(0.3, -0.2);
    w = 40.0;
  } else {
    v = Vec(0.3, -0.2, 0.1);
    w = Ang(20.0, -35.0, 15.0);
  }
  sim.clumps.set_motion(0, v, w, sim.particles);
  const auto d0 = distances(sim);
  const Vec p0 = sim.clumps.linear_momentum();
  const Ang L0 = sim.clumps.angular_momentum_about_origin();
  for (int k = 0; k < 20000; ++k) sim.advance();  // 0.4 s: 16 rad of rotation
  CHECK(worst_distance_change(sim, d0) < 1e-12);
  CHECK((sim.clumps.linear_momentum() - p0).norm() <= 1e-13 * p0.norm());
  // About the origin, L = L_spin + c x M v: relative to the size of its terms (c has moved 0.1 m,
  // 2e4 additions of dt v, each rounded).
  const auto& C = sim.clumps;
  const double scale = Dim<D>::abs_ang(L0) + C.mass_kg[0] * C.centre_m[0].norm() * v.norm();
  const double dL = Dim<D>::abs_ang(C.angular_momentum_about_origin() - L0) / scale;
  INFO("relative change of the angular momentum " << dL);
  CHECK(dL <= 1e-12);
  // The body moved as a whole: its centre went v t.
  CHECK(sim.clumps.velocity[0].isApprox(v, 1e-14));
}

namespace {

// Independent reference: Euler's equations in the body frame and the quaternion kinematics
// q' = 1/2 q (0, w_body), classical RK4 at a step much smaller than the simulation's.
struct EulerState {
  Eigen::Quaterniond q;
  Eigen::Vector3d w_body;
};

EulerState euler_rates(const EulerState& s, const Eigen::Vector3d& I) {
  const auto& w = s.w_body;
  EulerState r;
  r.w_body = Eigen::Vector3d((I.y() - I.z()) * w.y() * w.z() / I.x(), (I.z() - I.x()) * w.z() * w.x() / I.y(),
                             (I.x() - I.y()) * w.x() * w.y() / I.z());
  const Eigen::Quaterniond dq = s.q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  r.q.coeffs() = 0.5 * dq.coeffs();
  return r;
}

EulerState rk4_euler(EulerState s, const Eigen::Vector3d& I, double t_end, int steps) {
  const double h = t_end / steps;
  auto axpy = [](const EulerState& a, const EulerState& k, double c) {
    EulerState o;
    o.q.coeffs() = a.q.coeffs() + c * k.q.coeffs();
    o.w_body = a.w_body + c * k.w_body;
    return o;
  };
  for (int n = 0; n < steps; ++n) {
    const auto k1 = euler_rates(s, I), k2 = euler_rates(axpy(s, k1, 0.5 * h), I);
    const auto k3 = euler_rates(axpy(s, k2, 0.5 * h), I), k4 = euler_rates(axpy(s, k3, h), I);
    s.q.coeffs() += h / 6.0 * (k1.q.coeffs() + 2.0 * k2.q.coeffs() + 2.0 * k3.q.coeffs() + k4.q.coeffs());
    s.w_body += h / 6.0 * (k1.w_body + 2.0 * k2.w_body + 2.0 * k3.w_body + k4.w_body);
    s.q.normalize();
  }
  return s;
}

// Runs the torque-free clump to t_end at step dt; returns the largest difference of the rotation
// matrix from the reference's (radians, roughly) and writes the energy drift.
double precession_error(double dt, double t_end, double& energy_drift) {
  Simulation<3> sim;
  rigid_material(sim);
  asymmetric_clump(sim, 0, Eigen::Vector3d::Zero());
  sim.time_step.fixed_s = dt;
  sim.time_step.enforce_limit = false;
  sim.initialise();
  auto& C = sim.clumps;
  // Spin mostly about the major axis, tipped towards the others: the axis precesses and nutates.
  const Eigen::Matrix3d R0 = C.orientation[0].toRotationMatrix();
  const Eigen::Vector3d w_body0(8.0, 6.0, 40.0);
  C.set_motion(0, Eigen::Vector3d::Zero(), R0 * w_body0, sim.particles);
  const Eigen::Vector3d I = C.inertia[0];
  const double e0 = 0.5 * w_body0.dot(I.cwiseProduct(w_body0));
  const auto steps = static_cast<int>(std::llround(t_end / dt));
  for (int k = 0; k < steps; ++k) sim.advance();
  EulerState start{Eigen::Quaterniond(R0), w_body0};
  const EulerState end = rk4_euler(start, I, t_end, 200000);
  const Eigen::Matrix3d R_sim = C.orientation[0].toRotationMatrix(), R_ref = end.q.toRotationMatrix();
  const Eigen::Vector3d w_body = R_sim.transpose() * C.angular_velocity[0];
  energy_drift = std::abs(0.5 * w_body.dot(I.cwiseProduct(w_body)) - e0) / e0;
  return (R_sim - R_ref).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("a torque-free rigid clump precesses as Euler's equations say", "[clumps]") {
  // 1 s at |w| = 41 rad/s: 6.5 turns. The integrator is second order: the orientation error is
  // O((w dt)^2) per unit of rotation, so it must fall about 4x when dt halves (measured 6.4e-6 at
  // w dt = 4e-3, 1.6e-6 at half that; the RK4 reference is 1e-12 off at its step).
  double drift_coarse = 0.0, drift_fine = 0.0;
  const double coarse = precession_error(1e-4, 1.0, drift_coarse);
  const double fine = precession_error(5e-5, 1.0, drift_fine);
  INFO("orientation error " << coarse << " at dt 1e-4, " << fine << " at 5e-5; energy drift " << drift_coarse);
  CHECK(coarse < 2e-5);
  CHECK(fine < 5e-6);
  CHECK(coarse / fine > 3.0);
  CHECK(coarse / fine < 5.0);
  // Angular momentum is exact (torque-free leapfrog); the energy oscillates with the orientation error.
  CHECK(drift_fine < 1e-6);
}

namespace {

struct CollisionResult {
  double worst_residual = 0.0, final_residual = 0.0, momentum_error = 0.0, angular_momentum_error = 0.0;
  double spin = 0.0, rigid_error = 0.0;
  bool touched = false, apart = false;
};

// Frictionless normal contacts between the members of two clumps; off-centre, so the bodies spin.
template <int D>
CollisionResult collide_two_clumps(double safety) {
  using Vec = typename Dim<D>::Vec;
  Simulation<D> sim;
  rigid_material(sim);
  asymmetric_clump(sim, 0, Vec::Zero());
  Vec at = Vec::Zero();
  at[0] = 7.0e-3;
  at[1] = 1.5e-3;
  asymmetric_clump(sim, 1, at);
  sim.time_step.safety_factor = safety;
  sim.sample_every = 1;
  sim.initialise();
  REQUIRE(sim.clumps.size() == 2);
  Vec v = Vec::Zero();
  v[0] = 0.5;
  sim.clumps.set_motion(0, v, Dim<D>::zero_ang(), sim.particles);
  sim.clumps.set_motion(1, Vec(-v), Dim<D>::zero_ang(), sim.particles);
  const Vec p0 = sim.clumps.linear_momentum();
  const auto L0 = sim.clumps.angular_momentum_about_origin();
  const auto d0 = distances(sim);
  CollisionResult r;
  const double t_end = 0.01;  // contact near 2-4 ms
  while (sim.time_s < t_end) {
    sim.advance();
    r.touched = r.touched || sim.ledger.elastic_normal_J > 0.0;
    r.worst_residual = std::max(r.worst_residual, std::abs(sim.ledger.residual_J()) / sim.ledger.input_J());
  }
  r.final_residual = std::abs(sim.ledger.residual_J()) / sim.ledger.input_J();
  r.apart = sim.ledger.elastic_normal_J == 0.0;
  r.momentum_error = (sim.clumps.linear_momentum() - p0).norm() / (sim.clumps.mass_kg[0] * v.norm());
  r.angular_momentum_error =
      Dim<D>::abs_ang(sim.clumps.angular_momentum_about_origin() - L0) / (sim.clumps.mass_kg[0] * v.norm() * 7e-3);
  r.spin = Dim<D>::abs_ang(sim.clumps.angular_velocity[0]);
  // Distances inside each clump unchanged.
  const auto d1 = distances(sim);
  const std::size_t n0 = D == 2 ? 5 : 6;
  std::size_t k = 0;
  for (std::size_t i = 0; i < 2 * n0; ++i)
    for (std::size_t j = i + 1; j < 2 * n0; ++j, ++k)
      if ((i < n0) == (j < n0)) r.rigid_error = std::max(r.rigid_error, std::abs(d1[k] - d0[k]) / d0[k]);
  return r;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("two rigid clumps collide off-centre: contacts act on the bodies", "[clumps]", ((int D), D), 2,
                       3) {
  const auto coarse = collide_two_clumps<D>(0.2), fine = collide_two_clumps<D>(0.1);
  for (const auto& r : {coarse, fine}) {
    REQUIRE(r.touched);
    CHECK(r.apart);
    CHECK(r.momentum_error < 1e-12);
    CHECK(r.angular_momentum_error < 1e-10);
    CHECK(r.spin > 1.0);  // the off-centre contact spun the body
    CHECK(r.rigid_error < 1e-12);
  }
  // Elastic and undamped. During contact the ledger is off by the leapfrog's O(dt^2) (the bodies turn:
  // a nonlinear system), so halving the step must cut it about 4x (measured 3.6x in 2D, 6.9x in 3D).
  // The onset and the end of the contact (kinks in the force) each leave a jump of that order whose
  // sum depends on where the steps fall: after contact 4.0e-4 / 3.7e-4 (2D), 2.7e-4 / 1.6e-4 (3D).
  INFO("worst ledger residual " << coarse.worst_residual << " / " << fine.worst_residual << ", after contact "
                                << coarse.final_residual << " / " << fine.final_residual);
  CHECK(coarse.worst_residual < 5e-3);
  CHECK(coarse.worst_residual / fine.worst_residual > 3.0);
  CHECK(fine.final_residual < 5e-4);
}
