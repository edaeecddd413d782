// The 3D force stage runs touching pairs through the law a SIMD register at a time (contact_batch.hpp). The
// lanes must be the scalar law of contact_law.hpp — which test_contact_law.cpp checks against
// docs/model.md — for every branch they take: intact bonds within their strength, frictional contacts
// sticking and sliding (with the energy that sliding dissipates), and a bond that breaks, which the
// lanes only flag. Random pairs of each kind are run through both, with a count that is not a
// multiple of the lane width.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "engine/contact_batch.hpp"
#include "engine/contact_law.hpp"
#include "support.hpp"

using namespace kolsky;
using Vec = Eigen::Vector3d;

namespace {

enum class Kind { bond, bond_tension_break, bond_shear_break, sticking, sliding };

struct RandomPair {
  Vec xa, xb, va, vb, wa, wb, fs;
  double ra, rb, u0;
  bool bonded;
};

RandomPair make_pair(Kind kind, std::mt19937_64& rng, const ContactParams& ip) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), radius(0.125e-3, 0.25e-3);
  auto unit = [&] {
    Vec a(u(rng), u(rng), u(rng));
    return Vec(a.normalized());
  };
  RandomPair p;
  p.ra = radius(rng);
  p.rb = radius(rng);
  const double r_min = std::min(p.ra, p.rb);
  const double kn = ip.E_c_Pa * 2.0 * p.ra * p.rb / (p.ra + p.rb);
  const Vec n = unit();
  p.bonded = kind == Kind::bond || kind == Kind::bond_tension_break || kind == Kind::bond_shear_break;
  p.u0 = 0.02 * r_min * u(rng);  // bonds made on overlapping and on slightly separated spheres
  // Normal force: a fraction of the tensile strength for a bond, beyond it to break; compression for a
  // contact. Overlap beyond the reference follows from F_n = K_n (U - U_ref).
  const double tension_limit = ip.T_Pa * r_min * r_min;
  double fn = 0.0;
  if (kind == Kind::bond || kind == Kind::bond_shear_break) fn = 0.6 * tension_limit * u(rng);
  else if (kind == Kind::bond_tension_break) fn = -(1.05 + 0.5 * (1.0 + u(rng))) * tension_limit;
  else fn = (0.2 + 0.5 * (1.0 + u(rng))) * tension_limit;
  const double reference = p.bonded ? p.u0 : std::max(p.u0, 0.0);
  const double overlap = fn / kn + reference;
  p.xa = 1e-3 * Vec(u(rng), u(rng), u(rng));
  p.xb = p.xa + (p.ra + p.rb - overlap) * n;
  p.va = 0.1 * Vec(u(rng), u(rng), u(rng));  // m/s: the slip of one step stays under 10 % of a limit
  p.vb = 0.1 * Vec(u(rng), u(rng), u(rng));
  p.wa = 1e3 * Vec(u(rng), u(rng), u(rng));
  p.wb = 1e3 * Vec(u(rng), u(rng), u(rng));
  // A spring in (about) the tangent plane, sized for the branch wanted: well inside the strength or
  // the Coulomb limit, or well beyond it; the slip of one step (K_s dt |v| ~ 1e-3 of it) is small.
  const double strength = p.bonded ? ip.C_Pa * r_min * r_min + fn * ip.tan_mu : fn * ip.tan_mu;
  double size = 0.5 * strength;
  if (kind == Kind::bond_shear_break || kind == Kind::sliding) size = 1.6 * strength;
  const Vec t = (unit().cross(n)).normalized();
  p.fs = size * t + 1e-3 * size * n;  // slightly off the plane: the rotation must take it back
  return p;
}

// Every branch of the law on random pairs, through the lanes and through the scalar law. With
// `own_params`, each pair has values of its own (a bond list's: bond_table.hpp), E_c, nu_c, tan mu_c,
// C and T each scaled by a random factor in [0.5, 2], which the lanes read through the pair's pointer.
void check_batched_law(bool own_params) {
  const InterfaceParams ip = test::interface(11.2e9, 0.2, 18.0, 48e6, 24e6);
  const double dt = 2e-8;
  std::mt19937_64 rng(2026);
  const Kind kinds[] = {Kind::bond, Kind::bond_tension_break, Kind::bond_shear_break, Kind::sticking, Kind::sliding};
  constexpr int per_kind = 13;  // 65 pairs: over one queue (64) and not a multiple of the lanes
  std::vector<RandomPair> pairs;
  std::vector<Kind> kind_of;
  std::vector<ContactParams> params;
  std::uniform_real_distribution<double> factor(0.5, 2.0);
  for (int k = 0; k < per_kind; ++k)
    for (Kind kind : kinds) {
      ContactParams own = ip;
      if (own_params) {
        own.E_c_Pa *= factor(rng);
        own.nu_c *= factor(rng);
        own.tan_mu *= factor(rng);
        own.C_Pa *= factor(rng);
        own.T_Pa *= factor(rng);
      }
      params.push_back(own);
      pairs.push_back(make_pair(kind, rng, own));
      kind_of.push_back(kind);
    }
  const int n = static_cast<int>(pairs.size());
  // Particle 2k is A and 2k + 1 is B of pair k; springs are indexed by pair.
  std::vector<Vec> v(2 * n), w(2 * n), shear(n);
  for (int k = 0; k < n; ++k) {
    v[2 * k] = pairs[k].va;
    v[2 * k + 1] = pairs[k].vb;
    w[2 * k] = pairs[k].wa;
    w[2 * k + 1] = pairs[k].wb;
    shear[k] = pairs[k].fs;
  }
  const std::vector<InterfaceParams> table{ip};

  int checked = 0, breaks = 0, slides = 0;
  TouchingPairQueue queue;
  for (int start = 0; start < n; start += TouchingPairQueue::kCapacity) {
    queue.clear();
    const int end = std::min(n, start + TouchingPairQueue::kCapacity);
    for (int k = start; k < end; ++k) {
      const auto& p = pairs[k];
      const Vec dx = p.xb - p.xa;
      queue.push(k, 2 * k, 2 * k + 1, 0, dx.data(), dx.squaredNorm(), p.ra, p.rb, p.bonded,
                 p.bonded ? p.u0 : std::max(p.u0, 0.0));
      if (own_params) queue.set_last_params(&params[k]);
    }
    if (own_params) queue.compute<true, false, true>(v.data()->data(), w.data()->data(), shear.data()->data(), table.data(), dt);
    else queue.compute<true>(v.data()->data(), w.data()->data(), shear.data()->data(), table.data(), dt);
    for (int q = 0; q < queue.size(); ++q) {
      const int k = queue.pair(q);
      REQUIRE(k == start + q);
      const auto& p = pairs[k];
      bool bonded = p.bonded;
      Vec fs = p.fs;
      PairForce<3> out{Vec::Zero(), Vec::Zero(), Vec::Zero()};
      PairEvents ev;
      const PairKinematics<3> kin{p.xa, p.xb, p.va, p.vb, p.wa, p.wb, p.ra, p.rb};
      const bool touching = contact_law<3, true, true>(kin, params[k], bonded, p.u0, fs, dt, out, ev);
      const bool broke = ev.broke != FailureMode::intact;
      INFO("pair " << k << " kind " << static_cast<int>(kind_of[k]));
      REQUIRE(queue.to_scalar(q) == broke);
      const bool wants_break = kind_of[k] == Kind::bond_tension_break || kind_of[k] == Kind::bond_shear_break;
      REQUIRE(broke == wants_break);  // the generator made the branch it meant to
      if (broke) {
        ++breaks;
        continue;  // the engine hands this pair to the scalar law
      }
      REQUIRE(touching);
      if (ev.friction_J > 0.0) ++slides;
      // Round-off of ~100 double operations is 1e-14 of the magnitudes; the tangential projection
      // cancels a few digits, so 1e-10 of each quantity's scale.
      const double f_scale = out.on_b.norm();
      const double t_scale = out.torque_a.norm() + out.torque_b.norm() + 1e-30;
      CHECK((queue.force_on_j(q) - out.on_b).norm() <= 1e-10 * f_scale);
      CHECK((queue.torque_i(q) - out.torque_a).norm() <= 1e-10 * t_scale);
      CHECK((queue.torque_j(q) - out.torque_b).norm() <= 1e-10 * t_scale);
      CHECK((queue.shear_spring(q) - fs).norm() <= 1e-10 * (fs.norm() + 1e-30));
      CHECK(std::abs(queue.friction_J(q) - ev.friction_J) <= 1e-10 * std::abs(ev.friction_J) + 1e-300);
      ++checked;
    }
  }
  CHECK(checked == 3 * per_kind);
  CHECK(breaks == 2 * per_kind);
  CHECK(slides == per_kind);  // every sliding contact dissipated, no other did
}

}  // namespace

TEST_CASE("the batched 3D law gives the scalar law's forces, torques, springs and friction on every branch",
          "[contact]") {
  check_batched_law(false);
}

TEST_CASE("the batched 3D law reads each pair's own values as the scalar law does", "[contact][import]") {
  check_batched_law(true);
}
