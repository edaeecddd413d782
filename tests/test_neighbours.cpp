// The pair list and the wall candidates stay complete between rebuilds (the rule in
// Simulation::update_neighbours: rebuild once a sphere may have moved half the skin, or a sphere and
// a wall together a whole skin): checked by brute force over every pair and every wall while a
// specimen fragments under a fast platen, and while a cloud of spheres drifts into a wall; and the
// order of a row that the 3D force stage relies on for speed (intact bonds first); and the in-place
// rewrite of a field into the new rows.
#include <catch2/catch.hpp>
#include <algorithm>
#include <memory>
#include <random>
#include <vector>
#include <sstream>

#include "engine/pair_remap.hpp"
#include "run/scene_run.hpp"
#include "support.hpp"

using namespace kolsky;

namespace {

// Every touching pair is in the pair list, and every sphere touching a wall is one of its candidates;
// returns the touching pairs and wall contacts found, or fails naming the first one missing.
template <int D>
std::size_t check_lists_complete(const Simulation<D>& sim) {
  const auto& x = sim.particles.position;
  const auto& r = sim.particles.radius;
  const auto& P = sim.pairs;
  std::size_t touching = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      if ((x[j] - x[i]).norm() >= r[i] + r[j]) continue;
      ++touching;
      const auto b = P.j.begin() + P.row_start[i], e = P.j.begin() + P.row_start[i + 1];
      if (std::find(b, e, static_cast<std::int32_t>(j)) == e) {
        std::ostringstream m;
        m << "spheres " << i << " and " << j << " touch at step " << sim.step << " but are not in the pair list ("
          << sim.rebuilds << " rebuilds)";
        FAIL(m.str());
      }
    }
  for (const auto& w : sim.walls)
    for (std::size_t i = 0; i < x.size(); ++i) {
      if ((x[i] - w.point).dot(w.normal) >= r[i]) continue;
      ++touching;
      if (std::find(w.candidates.begin(), w.candidates.end(), static_cast<int>(i)) == w.candidates.end()) {
        std::ostringstream m;
        m << "sphere " << i << " touches wall " << w.name << " at step " << sim.step << " but is not a candidate ("
          << sim.rebuilds << " rebuilds, wall moved " << w.displacement_m.norm() << " m, sphere at " << x[i].transpose() << ")";
        FAIL(m.str());
      }
    }
  return touching;
}

// Right after a rebuild, each row is in ascending j (2D), or (3D) its intact bonds in ascending j
// and then its other pairs in ascending j (pair_list.hpp), each j once; a bond that broke in the
// step since the rebuild counts as intact. Returns the rows that hold both bonds and other pairs
// (where the order is a choice), or fails naming the first row out of order.
template <int D>
std::size_t check_row_layout(const Simulation<D>& sim) {
  const auto& P = sim.pairs;
  const std::size_t n = sim.particles.size();
  std::size_t mixed = 0;
  auto bond_at_rebuild = [&](std::int32_t p) {
    const std::int32_t code = P.bond[p];
    if (code >= 0) return true;
    return code != PairList<D>::kNoBond && sim.bonds.step_broken[PairList<D>::broken_index(code)] == sim.step - 1;
  };
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t p = P.row_start[i];
    const std::int32_t end = P.row_start[i + 1];
    std::vector<std::int32_t> js;
    auto ascending_run = [&](bool bonds) {
      std::int32_t last = -1;
      for (; p < end && (!PairList<D>::kIntactBondsFirst || bond_at_rebuild(p) == bonds); ++p) {
        if (P.j[p] <= last || static_cast<std::size_t>(P.j[p]) <= i) return false;
        last = P.j[p];
        js.push_back(last);
      }
      return true;
    };
    bool ok = true, has_bond = false, has_other = false;
    for (auto q = p; q < end; ++q) (bond_at_rebuild(q) ? has_bond : has_other) = true;
    mixed += has_bond && has_other;
    if (PairList<D>::kIntactBondsFirst) ok = ascending_run(true);
    ok = ok && ascending_run(false) && p == end;
    std::sort(js.begin(), js.end());
    ok = ok && std::adjacent_find(js.begin(), js.end()) == js.end();
    if (!ok) {
      std::ostringstream m;
      m << "row " << i << " is out of order after the rebuild at step " << sim.step - 1 << ": j =";
      for (auto q = P.row_start[i]; q < end; ++q) m << " " << P.j[q] << (bond_at_rebuild(q) ? "(bond)" : "");
      FAIL(m.str());
    }
  }
  return mixed;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("no touching pair or wall contact is missing from the lists while a specimen fragments",
                       "[neighbours]", ((int D), D), 2, 3) {
  // Weak bonds (T = 0.5, C = 1 MPa) and 1000 1/s: the top platen drives a wave through the specimen,
  // bonds break and fragments fly, so spheres meet new neighbours all the time. A brute-force check
  // every 5 steps must find every touching pair listed.
  const auto path = test::write_scene(test::platen_scene(D, D == 2 ? 6.0 : 2.6, "", 0.5, 1.0, 1000.0, 0.2), "neighbours");
  auto run = std::make_unique<SceneRun<D>>(parse_scene(path));
  auto& sim = run->sim;
  INFO(run->header());
  REQUIRE(sim.particles.size() > 250);
  const std::int64_t rebuilds_at_start = sim.rebuilds;
  std::size_t contacts = 0;
  for (int k = 0; k < 3000; ++k) {
    sim.advance();
    if (k % 5 == 0) contacts += check_lists_complete(sim);
  }
  INFO("rebuilds " << sim.rebuilds - rebuilds_at_start << ", platen travel " << sim.walls[1].displacement_m.norm()
                   << " m, skin " << sim.skin_m << " m");
  CHECK(contacts > 0);
  CHECK(sim.rebuilds - rebuilds_at_start >= 3);  // the criterion was exercised
  std::int64_t broken = 0;
  for (auto b : sim.broken) broken += b;
  CHECK(broken > 10);  // and the specimen did break up
}

TEMPLATE_TEST_CASE_SIG("after every rebuild a row holds its pairs in the order the force stage expects",
                       "[neighbours]", ((int D), D), 2, 3) {
  // The seed's strengths at 1000 1/s to 1 % strain: the lists are rebuilt often while most bonds
  // hold and contacts form beside them, so rows mix bonds and other pairs.
  const auto path = test::write_scene(test::platen_scene(D, D == 2 ? 6.0 : 2.6, "", 24, 48, 1000.0, 0.01), "row-order");
  auto run = std::make_unique<SceneRun<D>>(parse_scene(path));
  auto& sim = run->sim;
  std::size_t rebuilds_checked = 0, mixed_rows = 0;
  for (int k = 0; k < 3000; ++k) {
    const auto rebuilds = sim.rebuilds;
    sim.advance();
    if (sim.rebuilds == rebuilds) continue;
    ++rebuilds_checked;
    mixed_rows += check_row_layout(sim);
  }
  INFO("rebuilds checked " << rebuilds_checked << ", rows mixing bonds and other pairs " << mixed_rows);
  CHECK(rebuilds_checked >= 3);
  CHECK(mixed_rows > 100);  // the order was put to the test
}

TEMPLATE_TEST_CASE_SIG("spheres that drift into a wall find it among their candidates", "[neighbours]", ((int D), D), 2,
                       3) {
  // A loose grid of spheres (no contacts, no forces) moving as one at 1 m/s towards a fixed wall
  // 10 skins away: the lists must be rebuilt on the way (the wall's candidates were only the spheres
  // within a skin of it), and every sphere that reaches the wall must find it among its candidates.
  using Vec = typename Dim<D>::Vec;
  Simulation<D> sim;
  test::single_material(sim, 2500.0, test::interface(1e9, 0.0, 0.0, 0.0, 0.0));
  const double r = 1e-4, pitch = 3e-4, speed = 1.0;
  const int side = D == 2 ? 8 : 4;
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < side; ++b)
      for (int c = 0; c < (D == 3 ? side : 1); ++c) {
        Vec p = Vec::Zero();
        p[0] = a * pitch;
        p[1] = b * pitch;
        if constexpr (D == 3) p[2] = c * pitch;
        test::add_sphere(sim, p, r, Vec(-speed * Vec::Unit(1)));
      }
  sim.skin_m = 0.3 * r;
  Wall<D> floor;
  floor.name = "floor";
  floor.normal = Vec::Unit(1);
  floor.point = Vec(-(r + 10 * sim.skin_m) * Vec::Unit(1));
  floor.E_c_Pa = 1e9;
  sim.walls.push_back(floor);
  sim.initialise();
  const std::int64_t start = sim.rebuilds;
  REQUIRE(sim.walls[0].candidates.empty());
  std::size_t wall_contacts = 0;
  // Until the bottom row has touched the wall and 20 steps more (it bounces back within ~6 steps).
  int after_contact = 0;
  for (int k = 0; k < 100000 && after_contact < 20; ++k) {
    sim.advance();
    wall_contacts += check_lists_complete(sim);
    after_contact += wall_contacts > 0;
  }
  INFO("rebuilds " << sim.rebuilds - start << " over a travel of " << sim.time_s * speed / sim.skin_m << " skins");
  CHECK(wall_contacts >= static_cast<std::size_t>(D == 2 ? side : side * side));  // the whole bottom row
  CHECK(sim.rebuilds - start >= 10);  // at least one per skin of travel
}

TEST_CASE("a field rewritten into new rows in place equals the copy through the origins", "[neighbours]") {
  // Random rows that lose pairs, gain fresh ones and reorder what stays within a row (a 3D row's
  // bonds that broke move behind its intact ones), split into 1 to 5 segments whose rows grow or
  // shrink: the in-place rewrite must give exactly what a second list filled from the origins gives.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + rng() % 60;
    const int segment_count = 1 + static_cast<int>(rng() % 5);
    const int growth = static_cast<int>(rng() % 3);  // fresh pairs per row: fewer, about as many, more
    std::vector<std::int32_t> old_start(n + 1, 0), new_start(n + 1, 0), source;
    std::vector<double> field;
    for (std::size_t i = 0; i < n; ++i) {
      const int old_len = static_cast<int>(rng() % 7);
      old_start[i + 1] = old_start[i] + old_len;
      for (int q = 0; q < old_len; ++q) field.push_back(1000.0 * i + q);
      std::vector<std::int32_t> row;
      for (int q = 0; q < old_len; ++q)
        if (rng() % 3) row.push_back(old_start[i] + q);  // stays
      const int fresh = static_cast<int>(rng() % (2 * growth + 1));
      for (int q = 0; q < fresh; ++q) row.push_back(-1);
      std::shuffle(row.begin(), row.end(), rng);
      source.insert(source.end(), row.begin(), row.end());
      new_start[i + 1] = new_start[i] + static_cast<std::int32_t>(row.size());
    }
    auto fresh_value = [](std::size_t i, std::size_t p) { return -1.0 * i - 1e-3 * p; };
    std::vector<double> expected(new_start[n]);
    for (std::size_t i = 0; i < n; ++i)
      for (auto p = new_start[i]; p < new_start[i + 1]; ++p)
        expected[p] = source[p] >= 0 ? field[source[p]] : fresh_value(i, p);
    std::vector<RowSegment> segments(segment_count);
    for (int s = 0; s < segment_count; ++s) {
      segments[s].row_begin = n * s / segment_count;
      segments[s].row_end = n * (s + 1) / segment_count;
      segments[s].source = source.data() + new_start[segments[s].row_begin];
    }
    remap_rows_in_place(field, std::span<const std::int32_t>(old_start), std::span<const std::int32_t>(new_start),
                        std::span<const RowSegment>(segments), fresh_value);
    INFO("trial " << trial << ": " << n << " rows, " << segment_count << " segments, " << old_start[n] << " -> "
                  << new_start[n] << " pairs");
    REQUIRE(field == expected);
  }
}
