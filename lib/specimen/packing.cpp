#include "packing.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "engine/cell_list.hpp"
#include "engine/thread_governor.hpp"

namespace kolsky {

namespace {
double sphere_measure(int dim, double r) { return dim == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r; }
}  // namespace

namespace {

// The generator's core, over populations: each its own radii, target fraction and phase (specs[p])
// in its own region (regions: lo(p), hi(p) bound the drops, contains(p, x) takes one, measure(p) sets
// the fraction, confine(p, x, r) the nearest centre allowed). All of them relax together, so spheres
// of two populations meet as one packing's do. The output holds the populations in order.
template <int D, class Regions>
PackingReport pack(const std::vector<PackingSpec>& specs, const Regions& regions, ParticleStore<D>& out) {
  using Vec = typename Dim<D>::Vec;
  const PackingSpec& spec = specs.front();  // its seed, tolerance and sweeps are the packing's
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  double box_measure = 0.0;

  // Radii until the solid measure reaches each population's target fraction.
  std::vector<double> radius;
  std::vector<std::uint8_t> population;
  double solid = 0.0;
  PackingReport rep;
  for (std::size_t q = 0; q < specs.size(); ++q) {
    const auto& ps = specs[q];
    const double phi = ps.packing_fraction > 0.0 ? ps.packing_fraction : (D == 2 ? 0.80 : 0.58);
    const double measure = regions.measure(q);
    box_measure += measure;
    double own = 0.0;
    const std::size_t before = radius.size();
    while (own < phi * measure) {
      const double r = ps.r_min_m + (ps.r_max_m - ps.r_min_m) * uni(rng);
      radius.push_back(r);
      population.push_back(static_cast<std::uint8_t>(q));
      own += sphere_measure(D, r);
    }
    solid += own;
    rep.per_population.push_back(radius.size() - before);
  }
  const std::size_t n = radius.size();
  // The drops, relaxed in place; the particle store is made only at the end, so that its fields
  // (velocities, forces, ...) do not sit beside the relaxation's arrays.
  std::vector<Vec> dropped(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto q = population[i];
    const Vec lo = regions.lo(q), hi = regions.hi_of(q);
    do {
      for (int k = 0; k < D; ++k) dropped[i][k] = lo[k] + uni(rng) * (hi[k] - lo[k]);
    } while (!regions.contains(q, dropped[i]));
  }
  double r_max = 0.0, r_min = INFINITY;
  for (const auto& ps : specs) {
    r_max = std::max(r_max, ps.r_max_m);
    r_min = std::min(r_min, ps.r_min_m);
  }

  int sweeps = 0, builds = 0;
  double worst = 1.0;
  {  // the relaxation: its arrays go when it ends
    // Growth from a loose state (half the target fraction) to full size.
    const double lambda0 = std::pow(0.5, 1.0 / D);
    const int stages = 40;
    const double skin = 0.6 * r_min;
    // The relaxation works on its own layout: the spheres cell after cell, re-sorted at every
    // neighbour build, so that a sweep reads its neighbours from nearby memory (the drops are random;
    // in drop order every neighbour is a cache miss once the packing outgrows the cache). orig[k] is
    // the drop of slot k. Every sum runs over the neighbours in the order the drop order gives them
    // (cells in a fixed order, a cell's spheres by drop), so the packing does not depend on the layout.
    std::vector<Vec> x = std::move(dropped);
    std::vector<double> rad = radius;
    std::vector<std::uint8_t> pop = population;
    std::vector<std::int32_t> orig(n), slot_of(n);
    std::iota(orig.begin(), orig.end(), 0);
    std::iota(slot_of.begin(), slot_of.end(), 0);
    CellList<D> cells;
    std::vector<Vec> shift(n), at_build(n), momentum(n, Vec::Zero());
    // Heavy-ball momentum on the Jacobi sweeps: 3-5x fewer sweeps than plain over-relaxation for the
    // same residual overlap, with the same coordination at a given bond range (measured, 2D and 3D).
    const double beta = 0.8;
    std::vector<double> weight(n);
    for (std::size_t i = 0; i < n; ++i) weight[i] = std::pow(rad[i], D);
    auto relayout = [&](const std::vector<std::int32_t>& order) {
      auto gather = [&](auto& v) {
        auto was = v;
        for (std::size_t k = 0; k < n; ++k) v[k] = was[static_cast<std::size_t>(order[k])];
      };
      gather(x);
      gather(rad);
      gather(pop);
      gather(weight);
      gather(momentum);
      gather(orig);
      for (std::size_t k = 0; k < n; ++k) slot_of[static_cast<std::size_t>(orig[k])] = static_cast<std::int32_t>(k);
    };
    // Candidate pairs within full radii + skin; rebuilt when a sphere moved more than skin / 2.
    std::vector<std::vector<std::int32_t>> block_rows;  // a thread's rows, its spheres one after another
    std::vector<std::uint32_t> row_begin(n), row_end(n);  // sphere i's row in its block
    std::vector<std::uint16_t> row_block(n);
    auto build = [&]() {
      const double cell = 2.0 * r_max + skin;
      cells.build(x, cell, slot_of);
      const std::vector<std::int32_t> order = cells.in_cell_order();
      relayout(order);
      cells.build(x, cell, slot_of);
      // One pass: each thread fills the rows of its own block of spheres into its own buffer, kept
      // from build to build (grown by a quarter when short), and the sweep reads each row where it
      // lies: no second copy of the rows. A candidate is written before it is tested and kept by
      // advancing past it: most are refused, at random, and a branch on the test would mispredict.
#pragma omp parallel
      {
        const auto t = static_cast<std::size_t>(omp_get_thread_num()), threads = static_cast<std::size_t>(omp_get_num_threads());
#pragma omp single
        block_rows.resize(std::max(block_rows.size(), threads));
        auto& rows = block_rows[t];
        std::uint32_t used = 0;
        const std::size_t first = n * t / threads, last = n * (t + 1) / threads;
        for (std::size_t i = first; i < last; ++i) {
          row_begin[i] = used;
          const Vec xi = x[i];
          const double ri = rad[i] + skin;
          cells.for_each_near(i, [&](std::int32_t j) {
            if (used == rows.size()) rows.resize(rows.size() + rows.size() / 4 + 256);
            const double reach = ri + rad[j];
            rows[used] = j;
            used += static_cast<std::uint32_t>((xi - x[j]).squaredNorm() < reach * reach) &
                    static_cast<std::uint32_t>(j != static_cast<std::int32_t>(i));
          });
          row_end[i] = used;
        }
        for (std::size_t i = first; i < last; ++i) row_block[i] = static_cast<std::uint16_t>(t);
      }
      at_build = x;
      ++builds;
    };
    build();
    ThreadGovernor governor(omp_get_max_threads());  // a busy core: one thread, if that is faster
    auto sweep = [&](double lambda) {
      double worst = 0.0, moved = 0.0;
#pragma omp parallel for reduction(max : worst) schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        Vec s = Vec::Zero();
        const Vec xi = x[i];
        const std::int32_t* row = block_rows[row_block[i]].data();
        for (auto k = row_begin[i]; k < row_end[i]; ++k) {
          const auto j = row[k];
          const Vec d = xi - x[j];
          const double rs = lambda * (rad[i] + rad[j]);
          const double d2 = d.squaredNorm();
          if (d2 >= rs * rs) continue;
          const double dist = std::sqrt(d2);
          const double overlap = rs - dist;
          worst = std::max(worst, overlap / (lambda * std::min(rad[i], rad[j])));
          // Larger spheres move less: share by the other sphere's volume.
          const Vec dir = dist > 0.0 ? Vec(d / dist) : Vec::Unit(0);
          s += (overlap * weight[j] / (weight[i] + weight[j])) * dir;
        }
        shift[i] = s;
      }
#pragma omp parallel for reduction(max : moved) schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        const double ri = lambda * rad[i];
        // Over-relaxed step plus momentum; the momentum keeps only the move actually made, so a
        // sphere held by a box face does not keep pushing into it.
        const Vec xn = regions.confine(pop[i], Vec(x[i] + beta * momentum[i] + 1.2 * shift[i]), ri);
        momentum[i] = xn - x[i];
        x[i] = xn;
        moved = std::max(moved, (xn - at_build[i]).squaredNorm());
      }
      if (4.0 * moved > skin * skin) build();
      ++sweeps;
      governor.after_step();
      return worst;
    };
    for (int s = 1; s <= stages; ++s) {
      const double lambda = lambda0 + (1.0 - lambda0) * s / stages;
      for (int it = 0; it < 10; ++it)
        if (sweep(lambda) < 0.05) break;
    }
    while (sweeps < spec.max_sweeps && worst > spec.overlap_tolerance) worst = sweep(1.0);
    governor.finish();
    dropped.resize(n);
    for (std::size_t k = 0; k < n; ++k) dropped[static_cast<std::size_t>(orig[k])] = x[k];
  }
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.position[i] = dropped[i];
    out.radius[i] = radius[i];
    out.phase[i] = specs[population[i]].phase;
    out.id[i] = static_cast<std::int32_t>(i);
  }
  rep.max_overlap_ratio = worst;
  rep.sweeps = sweeps;
  rep.neighbour_builds = builds;
  rep.particles = n;
  rep.solid_fraction = solid / box_measure;
  return rep;
}

// The box from the origin (the spheres kept off its faces): one population.
template <int D>
struct BoxOnly {
  using Vec = typename Dim<D>::Vec;
  Vec hi;
  double box_measure = 1.0;
  explicit BoxOnly(const std::vector<double>& box_m) {
    for (int a = 0; a < D; ++a) {
      hi[a] = box_m[a];
      box_measure *= box_m[a];
    }
  }
  double measure(std::size_t) const { return box_measure; }
  Vec lo(std::size_t) const { return Vec::Zero(); }
  Vec hi_of(std::size_t) const { return hi; }
  bool contains(std::size_t, const Vec&) const { return true; }
  Vec confine(std::size_t, Vec x, double r) const {
    for (int k = 0; k < D; ++k) x[k] = std::clamp(x[k], r, hi[k] - r);
    return x;
  }
};

// The box less the inclusions (population 0), and each inclusion (populations 1, 2, ...).
template <int D>
struct BoxAndInclusions {
  using Vec = typename Dim<D>::Vec;
  const BoxOnly<D> box;
  const KeepOut<D>& keep_out;
  const std::vector<PackedRegion<D>>& inside;
  double measure(std::size_t q) const { return q == 0 ? box.box_measure - keep_out.measure : inside[q - 1].region.measure; }
  Vec lo(std::size_t q) const { return q == 0 ? Vec::Zero() : inside[q - 1].region.lo; }
  Vec hi_of(std::size_t q) const { return q == 0 ? box.hi : inside[q - 1].region.hi; }
  bool contains(std::size_t q, const Vec& x) const { return q == 0 ? !keep_out.contains(x) : inside[q - 1].region.contains(x); }
  Vec confine(std::size_t q, const Vec& x, double r) const {
    if (q > 0) return inside[q - 1].region.confine(x, r);
    return box.confine(0, keep_out.push_out(x, r), r);
  }
};

}  // namespace

template <int D>
PackingReport generate_packing(const PackingSpec& spec, ParticleStore<D>& out) {
  return pack<D>({spec}, BoxOnly<D>(spec.box_m), out);
}

template <int D>
PackingReport generate_packing_with(const PackingSpec& spec, const KeepOut<D>& keep_out,
                                    const std::vector<PackedRegion<D>>& inside, ParticleStore<D>& out) {
  std::vector<PackingSpec> specs{spec};
  for (const auto& r : inside) {
    specs.push_back(r.spec);
  }
  return pack<D>(specs, BoxAndInclusions<D>{BoxOnly<D>(spec.box_m), keep_out, inside}, out);
}

template <int D>
std::vector<std::int32_t> sort_spatially(ParticleStore<D>& p) {
  const std::size_t n = p.size();
  std::vector<std::int32_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  if (n == 0) return perm;
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  CellList<D> cells;
  cells.build(p.position, 2.0 * r_max);
  std::vector<std::int64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = cells.cell_index(p.position[i]);
  std::stable_sort(perm.begin(), perm.end(), [&](int a, int b) { return key[a] < key[b]; });
  p.take(perm);
  return perm;
}

template <int D>
BondReport make_bonds(const ParticleStore<D>& p, const InterfaceTable& table, double range, BondTable& bonds) {
  const std::size_t n = p.size();
  BondReport rep;
  rep.per_interface.assign(InterfaceTable::kMaxInterfaces, 0);
  if (n == 0) return rep;
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  CellList<D> cells;
  cells.build(p.position, 2.0 * r_max * range);
  // Serial and in particle order: bond numbering is part of the output and must be reproducible.
  std::vector<std::int32_t> near;
  for (std::size_t i = 0; i < n; ++i) {
    near.clear();
    cells.for_each_near(i, [&](std::int32_t j) {
      if (static_cast<std::size_t>(j) > i) near.push_back(j);
    });
    std::sort(near.begin(), near.end());
    for (auto j : near) {
      const double rs = p.radius[i] + p.radius[j];
      const double d = (p.position[j] - p.position[i]).norm();
      if (d >= range * rs) continue;
      rep.equivalent_range = std::max(rep.equivalent_range, d / rs);
      const auto iface = table.resolve(p.phase[i], p.phase[j], p.clump[i], p.clump[j]);
      if (iface == InterfaceTable::kNone) continue;
      bonds.add(static_cast<std::int32_t>(i), j, iface, rs - d);
      ++rep.per_interface[iface];
    }
  }
  rep.bonds = bonds.size();
  rep.coordination = 2.0 * static_cast<double>(rep.bonds) / static_cast<double>(n);
  return rep;
}

template <int D>
BondReport make_bonds_to_coordination(const ParticleStore<D>& p, const InterfaceTable& table, double coordination,
                                      BondTable& bonds) {
  const std::size_t n = p.size();
  BondReport rep;
  rep.per_interface.assign(InterfaceTable::kMaxInterfaces, 0);
  if (n == 0) return rep;
  const double reach = 1.5;  // candidates up to 1.5 (R_A + R_B)
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  CellList<D> cells;
  cells.build(p.position, 2.0 * r_max * reach);
  struct Candidate {
    double ratio;
    std::int32_t i, j;
  };
  std::vector<Candidate> cand;
  for (std::size_t i = 0; i < n; ++i)
    cells.for_each_near(i, [&](std::int32_t j) {
      if (static_cast<std::size_t>(j) <= i) return;
      const double rs = p.radius[i] + p.radius[j];
      const double ratio = (p.position[j] - p.position[i]).norm() / rs;
      if (ratio < reach && table.resolve(p.phase[i], p.phase[j], p.clump[i], p.clump[j]) != InterfaceTable::kNone)
        cand.push_back({ratio, static_cast<std::int32_t>(i), j});
    });
  std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) {
    return a.ratio != b.ratio ? a.ratio < b.ratio : (a.i != b.i ? a.i < b.i : a.j < b.j);
  });
  const std::size_t want = std::min(cand.size(), static_cast<std::size_t>(std::llround(coordination * n / 2.0)));
  for (std::size_t k = want; k < cand.size(); ++k) rep.unbonded_overlaps += cand[k].ratio < 1.0;
  std::sort(cand.begin(), cand.begin() + static_cast<long>(want),
            [](const Candidate& a, const Candidate& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  for (std::size_t k = 0; k < want; ++k) {
    const auto& c = cand[k];
    const double rs = p.radius[c.i] + p.radius[c.j];
    const auto iface = table.resolve(p.phase[c.i], p.phase[c.j], p.clump[c.i], p.clump[c.j]);
    bonds.add(c.i, c.j, iface, rs - c.ratio * rs);
    ++rep.per_interface[iface];
    rep.equivalent_range = std::max(rep.equivalent_range, c.ratio);
  }
  rep.bonds = bonds.size();
  rep.coordination = 2.0 * static_cast<double>(rep.bonds) / static_cast<double>(n);
  return rep;
}

template PackingReport generate_packing<2>(const PackingSpec&, ParticleStore<2>&);
template PackingReport generate_packing<3>(const PackingSpec&, ParticleStore<3>&);
template PackingReport generate_packing_with<2>(const PackingSpec&, const KeepOut<2>&, const std::vector<PackedRegion<2>>&,
                                                ParticleStore<2>&);
template PackingReport generate_packing_with<3>(const PackingSpec&, const KeepOut<3>&, const std::vector<PackedRegion<3>>&,
                                                ParticleStore<3>&);
template std::vector<std::int32_t> sort_spatially<2>(ParticleStore<2>&);
template std::vector<std::int32_t> sort_spatially<3>(ParticleStore<3>&);
template BondReport make_bonds<2>(const ParticleStore<2>&, const InterfaceTable&, double, BondTable&);
template BondReport make_bonds_to_coordination<2>(const ParticleStore<2>&, const InterfaceTable&, double, BondTable&);
template BondReport make_bonds_to_coordination<3>(const ParticleStore<3>&, const InterfaceTable&, double, BondTable&);
template BondReport make_bonds<3>(const ParticleStore<3>&, const InterfaceTable&, double, BondTable&);

}  // namespace kolsky
