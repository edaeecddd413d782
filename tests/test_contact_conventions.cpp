// The [contacts] conventions (docs/conventions.md) on two spheres held in place, each against its
// closed form: new contacts between two materials by YADE's harmonic rule, the contact a broken bond
// leaves referred to its signed U_0, a tensile break that deletes the contact, and a wall's stiffness
// from the wall and the sphere in series; with the defaults, the interface's eq. 3 throughout.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/contact_conventions.hpp"
#include "engine/simulation.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

// Mortar and aggregate of different moduli, stiffness ratios and friction angles, and their ITZ.
const InterfaceParams kMortar = test::interface(11.2e9, 0.2, 18.0, 48e6, 24e6);
const InterfaceParams kAggregate = test::interface(56e9, 0.3, 30.0, 240e6, 120e6);
const InterfaceParams kItz = test::interface(7.84e9, 0.25, 24.0, 33.6e6, 1e6);
constexpr double kDt = 1e-9;

// Two spheres of the given phases (0 mortar, 1 aggregate) that never move unless moved by hand (no
// inverse mass), `gap_m` apart (negative: overlapping), sphere 1 along +x from sphere 0.
template <int D>
Simulation<D> two_spheres(int phase_0, int phase_1, double gap_m, const ContactConventions& c) {
  Simulation<D> sim;
  auto& t = sim.interfaces;
  const auto m = t.add_phase({"mortar", 2400.0}), a = t.add_phase({"aggregate", 2600.0});
  InterfaceParams mortar = kMortar, aggregate = kAggregate, itz = kItz;
  mortar.name = "mortar";
  aggregate.name = "aggregate";
  itz.name = "itz";
  t.set_rule(m, m, t.add_interface(mortar));
  t.set_rule(a, a, t.add_interface(aggregate));
  t.set_rule(m, a, t.add_interface(itz));
  t.set_conventions(c);
  using Vec = typename Dim<D>::Vec;
  const double r0 = 1e-3, r1 = 0.6e-3;
  test::add_sphere(sim, Vec::Zero(), r0);
  Vec x1 = Vec::Zero();
  x1[0] = r0 + r1 + gap_m;
  test::add_sphere(sim, x1, r1);
  sim.particles.phase = {static_cast<std::uint8_t>(phase_0), static_cast<std::uint8_t>(phase_1)};
  for (std::size_t i = 0; i < 2; ++i) sim.particles.inv_mass[i] = sim.particles.inv_inertia[i] = 0.0;
  sim.time_step.fixed_s = kDt;
  return sim;
}

// The forces of the last step as the force stages left them (the leapfrog clears them after use),
// and the normal of the pair they were computed on.
template <int D>
struct Forces {
  std::vector<typename Dim<D>::Vec> on;
  typename Dim<D>::Vec normal;
};

// Initialises the pipeline and keeps each step's forces in `f`.
template <int D>
void start(Simulation<D>& sim, Forces<D>& f) {
  sim.initialise();
  sim.pipeline.add({"keep_forces", "the test reads the forces", Hook::after_forces,
                    [&sim, &f](std::int64_t) {
                      f.on = sim.particles.force;
                      f.normal = (sim.particles.position[1] - sim.particles.position[0]).normalized();
                    }});
}

// The normal force on sphere 1 over one step, positive in compression.
template <int D>
double normal_force(Simulation<D>& sim, Forces<D>& f) {
  sim.advance();
  return f.on[1].dot(f.normal);
}

template <int D>
void place(Simulation<D>& sim, double d_m) {
  sim.particles.position[1].setZero();
  sim.particles.position[1][0] = d_m;
}

double harmonic(double a, double b) { return 2.0 * a * b / (a + b); }

}  // namespace

TEMPLATE_TEST_CASE_SIG("a new contact between two materials takes the interface's K_n, or each sphere's own by the harmonic rule",
                       "[contact][conventions]", ((int D), D), 2, 3) {
  const double u = 1e-6, r0 = 1e-3, r1 = 0.6e-3;
  ContactConventions material;
  material.material_new_contacts = true;
  for (const auto& [p0, p1] : {std::pair{0, 1}, std::pair{1, 0}}) {
    INFO("sphere 0 of phase " << p0 << ", sphere 1 of phase " << p1);
    const InterfaceParams& m0 = p0 == 0 ? kMortar : kAggregate;
    const InterfaceParams& m1 = p1 == 0 ? kMortar : kAggregate;
    Forces<D> f;
    auto by_interface = two_spheres<D>(p0, p1, -u, {});
    start(by_interface, f);
    // 1e-12: the same formula in another order of operations (eq. 3 against the test's own).
    CHECK(normal_force(by_interface, f) == Approx(kItz.E_c_Pa * 2 * r0 * r1 / (r0 + r1) * u).epsilon(1e-12));
    auto by_material = two_spheres<D>(p0, p1, -u, material);
    start(by_material, f);
    const double kn = harmonic(m0.E_c_Pa * r0, m1.E_c_Pa * r1);
    CHECK(normal_force(by_material, f) == Approx(kn * u).epsilon(1e-12));
    // Shear: sphere 1 slides along y at v; one step later the spring holds K_s v dt, K_s the harmonic
    // rule of E nu_c R (below the Coulomb limit: 1e-12 m of slip against 1e-6 m of overlap).
    const double v = 1e-3;
    auto sliding = two_spheres<D>(p0, p1, -u, material);
    sliding.particles.velocity[1][1] = v;
    start(sliding, f);
    sliding.advance();
    const double ks = harmonic(m0.E_c_Pa * m0.nu_c * r0, m1.E_c_Pa * m1.nu_c * r1);
    CHECK(std::abs(f.on[1][1]) == Approx(ks * v * kDt).epsilon(1e-9));
    // Sliding on: the spring rides the cone of the smaller friction angle (18 degrees, the mortar's).
    sliding.particles.velocity[1][1] = 1.0;
    for (int k = 0; k < 4000; ++k) sliding.advance();  // 4 um of slip: the cone holds it after some 1,500 steps
    const auto n = f.normal;
    const auto f1 = f.on[1];
    const double fn = f1.dot(n), fs = (f1 - fn * n).norm();
    CHECK(fs / fn == Approx(kMortar.tan_mu).epsilon(1e-9));
  }
  // A bond between the two keeps its interface whatever the rule: the ITZ's eq. 3 on U - U_0.
  Forces<D> f;
  auto bonded = two_spheres<D>(0, 1, -u, material);
  bonded.bonds.add(0, 1, 2, 0.0);
  start(bonded, f);
  CHECK(normal_force(bonded, f) == Approx(kItz.E_c_Pa * 2 * r0 * r1 / (r0 + r1) * u).epsilon(1e-12));
}

TEMPLATE_TEST_CASE_SIG("the contact a gap bond leaves starts at touching, or at its signed U_0",
                       "[contact][conventions]", ((int D), D), 2, 3) {
  const double gap = 2e-6, r0 = 1e-3, r1 = 0.6e-3;
  const double kn = kMortar.E_c_Pa * 2 * r0 * r1 / (r0 + r1);
  for (const bool signed_reference : {false, true}) {
    INFO("signed: " << signed_reference);
    ContactConventions c;
    c.signed_broken_reference = signed_reference;
    auto sim = two_spheres<D>(0, 0, gap, c);
    sim.bonds.add(0, 1, 0, -gap);  // made across the gap: U_0 = -gap
    Forces<D> f;
    start(sim, f);
    CHECK(normal_force(sim, f) == Approx(0.0).margin(1e-9));  // stress-free as made
    // Pulled past its strength T R^2 (R = 0.6 mm: 8.64 N, K_n = 8.4e6 N/m: 1.03 um): it breaks.
    place(sim, r0 + r1 + gap + 2e-6);
    normal_force(sim, f);
    REQUIRE(sim.bonds.failure[0] == FailureMode::tensile);
    // Half the gap closed: clamped, the spheres do not touch; signed, the contact pushes with
    // K_n (U - U_0) = K_n gap / 2 across the remaining gap.
    place(sim, r0 + r1 + gap / 2);
    const double expected = signed_reference ? kn * gap / 2 : 0.0;
    CHECK(normal_force(sim, f) == Approx(expected).epsilon(1e-9).margin(1e-12));
    // Closed and pressed by 1 um: K_n (U - max(U_0, 0)) = K_n 1 um, or K_n (1 um + gap) signed.
    place(sim, r0 + r1 - 1e-6);
    CHECK(normal_force(sim, f) == Approx(kn * (1e-6 + (signed_reference ? gap : 0.0))).epsilon(1e-9));
  }
}

TEMPLATE_TEST_CASE_SIG("a bond broken in tension leaves a contact at U_0, or none: the pair starts over as a new contact",
                       "[contact][conventions]", ((int D), D), 2, 3) {
  const double u0 = 4e-6, r0 = 1e-3, r1 = 0.6e-3;
  const double kn_itz = kItz.E_c_Pa * 2 * r0 * r1 / (r0 + r1);
  for (const bool erase : {false, true}) {
    INFO("delete on tensile break: " << erase);
    ContactConventions c;
    c.delete_on_tensile_break = erase;
    c.material_new_contacts = erase;  // the new contact of a mortar and an aggregate sphere: their own materials
    auto sim = two_spheres<D>(0, 1, -u0, c);
    sim.bonds.add(0, 1, 2, u0);  // an ITZ bond made on overlapping spheres
    Forces<D> f;
    start(sim, f);
    // The ITZ's T = 1 MPa: T R^2 = 0.36 N, 0.07 um of stretch; stretched by 1 um it breaks, with the
    // spheres still overlapping by 3 um.
    const double stretch = 1e-6;
    place(sim, r0 + r1 - u0 + stretch);
    const double before = sim.ledger.bond_release_J;
    const double f_break = normal_force(sim, f);
    REQUIRE(sim.bonds.failure[0] == FailureMode::tensile);
    CHECK(f_break == 0.0);  // below U_0 the contact it leaves is slack; deleted, there is none
    CHECK(sim.ledger.bond_release_J - before == Approx(0.5 * kn_itz * stretch * stretch).epsilon(1e-9));
    CHECK(sim.broken[2 * 2 + 0] == 1);  // counted a tensile break of the ITZ (interface 2)
    // Pressed 1 um past U_0: the bond's contact pushes with K_n,ITZ 1 um; the new contact pushes
    // with the whole overlap on the harmonic K_n of mortar and aggregate.
    place(sim, r0 + r1 - u0 - 1e-6);
    const double kn_new = harmonic(kMortar.E_c_Pa * r0, kAggregate.E_c_Pa * r1);
    CHECK(normal_force(sim, f) == Approx(erase ? kn_new * (u0 + 1e-6) : kn_itz * 1e-6).epsilon(1e-9));
    CHECK(sim.pairs.bond[0] == (erase ? PairList<D>::kNoBond : PairList<D>::broken_code(0)));
  }
}

TEMPLATE_TEST_CASE_SIG("a wall's K_n is 2 E_w R, or the wall and the sphere's material in series",
                       "[contact][conventions]", ((int D), D), 2, 3) {
  const double u = 1e-6, r = 1e-3, e_wall = 200e9;
  for (const bool material : {false, true}) {
    for (const int phase : {0, 1}) {
      INFO("material walls: " << material << ", phase " << phase);
      ContactConventions c;
      c.material_walls = material;
      auto sim = two_spheres<D>(phase, phase, 1.0, c);  // sphere 1 far away
      Wall<D> w;
      w.name = "floor";
      w.normal = Dim<D>::Vec::Unit(1);
      w.point = Dim<D>::Vec::Zero();
      w.point[1] = -(r - u);
      w.E_c_Pa = e_wall;
      sim.walls.push_back(w);
      Forces<D> f;
      start(sim, f);
      sim.advance();
      const double e_s = (phase == 0 ? kMortar : kAggregate).E_c_Pa;
      const double e = material ? e_wall * e_s / (e_wall + e_s) : e_wall;
      CHECK(f.on[0][1] == Approx(2 * e * r * u).epsilon(1e-12));
    }
  }
}

TEST_CASE("a wall far stiffer than the spheres, in series with them, leaves the stable step the spheres' own",
          "[contact][conventions]") {
  // YADE's platens are made far stiffer than the spheres; in series with a sphere such a wall gives
  // K_n = 2 R E_s (nearly), so the step a sphere that touches nothing is bounded by (an equal sphere
  // of the stiffest material) must not take the wall's nominal modulus.
  auto step_with = [](bool material, bool wall) {
    ContactConventions c;
    c.material_walls = material;
    auto sim = two_spheres<3>(0, 1, 1.0, c);
    for (std::size_t i = 0; i < 2; ++i) sim.particles.set_sphere_mass(i, 2400.0);  // free spheres
    sim.time_step.fixed_s.reset();
    if (wall) {
      Wall<3> w;
      w.name = "far";
      w.normal = Dim<3>::Vec::Unit(1);
      w.point = Dim<3>::Vec::Constant(-1.0);
      w.E_c_Pa = 1e13;
      sim.walls.push_back(w);
    }
    sim.initialise();
    return sim.critical_dt();
  };
  CHECK(step_with(true, true) == step_with(true, false));
  CHECK(step_with(false, true) < 0.1 * step_with(false, false));  // the wall's own modulus, 1e13 Pa
}

TEST_CASE("the YADE preset sets all four conventions, and each is named in the contact stage", "[conventions]") {
  const auto y = ContactConventions::yade();
  CHECK(y.material_new_contacts);
  CHECK(y.signed_broken_reference);
  CHECK(y.delete_on_tensile_break);
  CHECK(y.material_walls);
  const ContactConventions kolsky;
  CHECK_FALSE((kolsky.material_new_contacts || kolsky.signed_broken_reference || kolsky.delete_on_tensile_break ||
               kolsky.material_walls));
  auto sim = two_spheres<2>(0, 1, -1e-6, y);
  sim.initialise();
  const auto text = sim.pipeline.explain();
  CHECK_THAT(text, Catch::Contains("new_contact_stiffness = material") && Catch::Contains("broken_bond_reference = signed") &&
                       Catch::Contains("delete_on_tensile_break = true") && Catch::Contains("wall_stiffness = material"));
  // The table lists the scene's three interfaces; the two material pairs it added are the pairs'.
  CHECK(sim.interfaces.interfaces().size() == 3);
  CHECK(sim.interfaces.resolve_new_contact(0, 1, -1, -1) == 3);
  CHECK(sim.interfaces.resolve_new_contact(1, 0, -1, -1) == 4);
  CHECK(sim.interfaces.resolve_new_contact(1, 1, 0, 1) == 1);  // two aggregates: the aggregate's own
}
