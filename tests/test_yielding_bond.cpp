// A bond that yields in tension (docs/model.md section 2): one pair pulled, unloaded and pulled
// again against the bilinear closed form, its plastic work against the area the force path encloses,
// the 3D lanes handing a bond to the scalar law at its first yield and not before, and a 2D beam
// whose steel yields keeping its energy ledger.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/contact_batch.hpp"
#include "engine/contact_law.hpp"
#include "run/scene_run.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

// Steel-like: E_c 67.2 GPa, bonds yielding at 200 MPa R^2, hardening h = 0.05, breaking at 600 MPa R^2.
InterfaceParams steel() {
  InterfaceParams p = test::interface(67.2e9, 0.3, 18.0, 600e6, 600e6);
  p.T_yield_Pa = 200e6;
  p.hardening = 0.05;
  return p;
}

template <int D>
struct PulledBond {
  using Vec = typename Dim<D>::Vec;
  double ra = 0.2e-3, rb = 0.15e-3;
  double u0 = 1e-7, stretch = 0.0;  // a bond made with a small overlap
  bool bonded = true;
  typename Dim<D>::Shear fs = Dim<D>::zero_shear();
  Vec xa = Vec::Zero(), xb = Vec::Zero();
  PulledBond() { xb[0] = ra + rb - u0; }
  // Moves B to centre distance d and runs the law; returns F_n (positive in compression).
  double at(double d, const InterfaceParams& p, double& plastic_J) {
    xb[0] = d;
    const Vec zero = Vec::Zero();
    const auto w = Dim<D>::zero_ang();
    PairKinematics<D> k{xa, xb, zero, zero, w, w, ra, rb};
    PairForce<D> out{};
    PairEvents ev;
    const bool touching = contact_law<D, true, true>(k, p, bonded, u0, fs, 1e-8, out, ev, BondSlots{&u0, &stretch});
    plastic_J += ev.plastic_J;
    return touching ? out.on_b[0] : 0.0;  // the force on B along the normal A -> B (+x): F_n
  }
};

}  // namespace

TEMPLATE_TEST_CASE_SIG("a yielding bond follows the bilinear law: K_n to T_yield R^2, then h K_n, and unloads along K_n",
                       "[contact]", ((int D), D), 2, 3) {
  const InterfaceParams p = steel();
  PulledBond<D> b;
  const double kn = p.E_c_Pa * 2 * b.ra * b.rb / (b.ra + b.rb);
  const double r_min = std::min(b.ra, b.rb), f_y = p.T_yield_Pa * r_min * r_min;
  const double delta_y = f_y / kn, kt = p.hardening * kn;
  const double d0 = b.ra + b.rb - b.u0;  // the stress-free distance
  // The closed form: F(delta) = K_n delta below delta_y, f_y + K_t (delta - delta_y) above it (tension +).
  const auto tension = [&](double delta) { return delta < delta_y ? kn * delta : f_y + kt * (delta - delta_y); };
  const int n = 4000;
  const double delta_max = 5.0 * delta_y, step = delta_max / n;
  double plastic_J = 0.0, work_J = 0.0, previous = 0.0;
  double worst = 0.0;
  for (int s = 1; s <= n; ++s) {  // loading
    const double f = -b.at(d0 + s * step, p, plastic_J);
    worst = std::max(worst, std::abs(f - tension(s * step)));
    work_J += 0.5 * (previous + f) * step;  // the trapezoid of the force path
    previous = f;
  }
  REQUIRE(b.bonded);
  const double f_max = tension(delta_max);
  // Exact for any increment past the kink (the return to a linear hardening law is); round-off there.
  CHECK(worst <= 1e-9 * f_max);
  // The plastic stretch: what is left when the force is gone, delta_max - f_max / K_n.
  const double residual = delta_max - f_max / kn;
  CHECK(b.stretch == Approx(residual).epsilon(1e-9));
  CHECK(b.u0 == Approx(1e-7 - residual).epsilon(1e-9));  // U_0 moved by the plastic stretch
  // Unloading to zero force: along K_n, no more plastic work.
  const double plastic_loaded = plastic_J;
  const double f_half = -b.at(d0 + delta_max - 0.5 * f_max / kn, p, plastic_J);
  CHECK(f_half == Approx(0.5 * f_max).epsilon(1e-9));
  CHECK(plastic_J == plastic_loaded);
  // The work the pull did is what the spring holds plus what yielding dissipated, and the plastic
  // work is the area under the yield force, f_y p + H p^2 / 2 (H = h K_n / (1 - h)): both to what
  // the law books per step beyond that area, the trial spring's (K_n + H) dp^2 / 2 less the
  // trapezoid's, of order K_n dp^2 / 2 (dp = the plastic part of a step, 0.95 of it): dp / (2
  // delta_y) = 5 / (2 n) of f_y p here, measured 5.6e-4.
  const double stored = f_max * f_max / (2.0 * kn);
  CHECK(plastic_loaded == Approx(work_J - stored).epsilon(3.0 / n));
  const double H = p.hardening * kn / (1.0 - p.hardening);
  CHECK(plastic_loaded == Approx(f_y * residual + 0.5 * H * residual * residual).epsilon(3.0 / n));
  // Reloading: elastic back to f_max, then on the hardened line, until F_min^n = T R^2 breaks it.
  int s = 0;
  while (b.bonded && s < 100000) b.at(d0 + delta_max + (++s) * step, p, plastic_J);
  CHECK_FALSE(b.bonded);
  const double f_break = p.T_Pa * r_min * r_min;
  INFO("broke after " << s << " steps");
  CHECK(delta_max + s * step == Approx(delta_y + (f_break - f_y) / kt).epsilon(2.0 * step / (f_break / kt)));
}

TEST_CASE("the 3D lanes hand a yielding bond to the scalar law at its first yield, and not before", "[contact]") {
  using Vec = Eigen::Vector3d;
  const InterfaceParams p = steel();
  const std::vector<InterfaceParams> table{p};
  const double ra = 0.2e-3, rb = 0.15e-3, u0 = 1e-7;
  const double kn = p.E_c_Pa * 2 * ra * rb / (ra + rb), f_y = p.T_yield_Pa * rb * rb;
  // Stretches of 0.5, 0.99, 1.01 and 2 times the yield stretch, along a skew direction.
  const std::vector<double> factors{0.5, 0.99, 1.01, 2.0};
  const Vec dir = Vec(1.0, 0.4, -0.3).normalized();
  std::vector<Vec> v(2 * factors.size(), Vec::Zero()), w(2 * factors.size(), Vec::Zero()), shear(factors.size(), Vec::Zero());
  TouchingPairQueue queue;
  for (std::size_t k = 0; k < factors.size(); ++k) {
    const double d = ra + rb - u0 + factors[k] * f_y / kn;
    const Vec dx = d * dir;
    queue.push(static_cast<std::int32_t>(k), 2 * k, 2 * k + 1, 0, dx.data(), dx.squaredNorm(), ra, rb, true, u0);
  }
  queue.compute<true>(v.data()->data(), w.data()->data(), shear.data()->data(), table.data(), 1e-8);
  for (int q = 0; q < queue.size(); ++q) {
    INFO("stretch " << factors[q] << " of the yield's");
    CHECK(queue.to_scalar(q) == (factors[q] > 1.0));
  }
}

TEST_CASE("a 2D reinforced beam whose steel yields keeps its ledger with the plastic work in it", "[energy]") {
  // A 30 x 8 mm beam with a ribbed 2 mm bar whose bonds yield at 20 MPa R^2 (hardening 0.1), struck
  // at midspan by a roller at 0.5 m/s for 0.1 ms.
  const auto parsed = parse_scene(test::write_scene(R"(dimension = 2
seed = 2
[materials.mortar]
density = "2100 kg/m^3"
[materials.steel]
density = "7850 kg/m^3"
[interfaces.mortar]
phases = ["mortar", "mortar"]
E_c = "11.2 GPa"
nu_c = 0.2
mu_c = "18 deg"
C = "24 MPa"
T = "24 MPa"
[interfaces.steel]
phases = ["steel", "steel"]
E_c = "67.2 GPa"
nu_c = 0.3
mu_c = "0 deg"
C = "3 GPa"
T = "3 GPa"
T_yield = "20 MPa"
hardening = 0.1
[interfaces.steel-itz]
phases = ["steel", "mortar"]
E_c = "7.84 GPa"
nu_c = 0.2
mu_c = "18 deg"
C = "16.8 MPa"
T = "16.8 MPa"
[particles]
source = "generate"
bond_range = 1.02
[particles.generate]
size = ["30 mm", "8 mm"]
r_min = "0.25 mm"
r_max = "0.4 mm"
phase = "mortar"
[reinforcement.bar]
diameter = "2 mm"
position = ["2 mm"]
rib_height = "0.3 mm"
rib_width = "0.5 mm"
rib_spacing = "2 mm"
r_min = "0.12 mm"
r_max = "0.15 mm"
[bending]
span = "26 mm"
roller_radius = "3 mm"
roller_E_c = "200 GPa"
speed = "0.5 m/s"
[damping]
alpha = 0.05
[stop]
time = "0.1 ms"
)", "yielding-beam"));
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  REQUIRE_FALSE(run.runner.run().aborted());
  const auto& stretch = run.sim.bonds.plastic_stretch_m;
  REQUIRE(stretch.size() == run.sim.bonds.size());
  const auto yielded = std::count_if(stretch.begin(), stretch.end(), [](double p) { return p > 0.0; });
  INFO(yielded << " bonds yielded, plastic work " << run.sim.ledger.plastic_J << " J");
  CHECK(yielded > 0);
  CHECK(run.sim.ledger.plastic_J > 0.0);
  // The engine's memory count holds the yielding state: the plastic stretch and the as-built U_0,
  // 8 bytes each a bond (released here to see what the count loses with them).
  const std::size_t counted = run.sim.memory_bytes();
  std::vector<double>().swap(run.sim.bonds.plastic_stretch_m);
  std::vector<double>().swap(run.sim.bonds.as_built_overlap_m);
  CHECK(counted - run.sim.memory_bytes() >= 16 * run.sim.bonds.size());
  // The ledger's error after the first tenth of the run (before it the energies are tiny): 2e-3.
  // Measured 5.8e-4, against 2.5e-4 for the same beam with elastic steel: what the plastic
  // return books beyond the area under the yield force (model.md), about 1 % of the plastic work
  // (2.8 % of the input) at this rate.
  const int c = run.recorder.column("energy_balance_error");
  const auto& rows = run.recorder.rows();
  double worst = 0.0;
  for (std::size_t k = rows.size() / 10; k < rows.size(); ++k) worst = std::max(worst, std::abs(rows[k][c]));
  CHECK(worst < 2e-3);
}
