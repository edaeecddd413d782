// The concrete preset and the shipped small specimen: the interface of every bond follows docs/model.md
// section 4 (mortar-mortar mortar, inside one aggregate aggregate, mortar-aggregate and two
// aggregates ITZ), Table 1's parameters follow from the aggregate factor, and a platen test is not
// stopped by its impact transient.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "run/scene_run.hpp"
#include "support.hpp"
#include "stress_strain.hpp"

using namespace kolsky;

namespace {

std::string small_case_text() {
  std::ifstream in(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string write(const std::string& text, const std::string& name) {
  const std::string path = "/tmp/kolsky-test-" + name + ".toml";
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("concrete preset: Table 1 parameters from the aggregate factor", "[concrete]") {
  std::string text = small_case_text();
  text.replace(text.find("aggregate_factor = 2"), 20, "aggregate_factor = 5");
  const auto parsed = parse_scene(write(text, "factor5"));
  const auto& t = parsed.engine.interfaces;
  const auto& mortar = t[static_cast<std::uint8_t>(t.interface_index("mortar"))];
  const auto& agg = t[static_cast<std::uint8_t>(t.interface_index("aggregate"))];
  const auto& itz = t[static_cast<std::uint8_t>(t.interface_index("itz"))];
  // Table 1 (docs/model.md section 4), column 5x: T 120, C 240 MPa, E_c 56 GPa; ITZ 0.7 x mortar.
  CHECK(mortar.E_c_Pa == Approx(11.2e9));
  CHECK(agg.E_c_Pa == Approx(56e9));
  CHECK(agg.T_Pa == Approx(120e6));
  CHECK(agg.C_Pa == Approx(240e6));
  CHECK(itz.E_c_Pa == Approx(7.84e9));
  CHECK(itz.T_Pa == Approx(16.8e6));
  CHECK(itz.C_Pa == Approx(33.6e6));
  for (const auto* p : {&mortar, &agg, &itz}) {
    CHECK(p->nu_c == Approx(0.2));
    CHECK(p->tan_mu == Approx(std::tan(18.0 * M_PI / 180.0)));
  }
}

TEST_CASE("every bond of the small concrete specimen has the interface of its two spheres", "[concrete]") {
  const auto parsed = parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml");
  SceneRun<2> run(parsed);
  const auto& sim = run.sim;
  const auto& t = sim.interfaces;
  const int mortar = t.phase_index("mortar");
  const int i_mortar = t.interface_index("mortar"), i_agg = t.interface_index("aggregate"), i_itz = t.interface_index("itz");
  std::size_t counts[3] = {0, 0, 0};
  std::size_t two_aggregates = 0;
  for (std::size_t b = 0; b < sim.bonds.size(); ++b) {
    const auto i = sim.bonds.i[b], j = sim.bonds.j[b];
    const auto& P = sim.particles;
    const bool mi = P.phase[i] == mortar, mj = P.phase[j] == mortar;
    // Aggregate spheres carry their clump, mortar spheres none.
    CHECK((P.clump[i] >= 0) == !mi);
    CHECK((P.clump[j] >= 0) == !mj);
    int expected = i_itz;
    if (mi && mj) expected = i_mortar;
    else if (!mi && !mj && P.clump[i] == P.clump[j]) expected = i_agg;
    if (!mi && !mj && P.clump[i] != P.clump[j]) ++two_aggregates;
    CHECK(sim.bonds.interface_type[b] == expected);
    ++counts[expected == i_mortar ? 0 : expected == i_agg ? 1 : 2];
  }
  CHECK(counts[0] > 0);
  CHECK(counts[1] > 0);
  CHECK(counts[2] > 0);
  // Spheres of two aggregates (0.6 mm apart, so rarely bonded) are ITZ, those of one aggregate not.
  const auto agg = static_cast<std::uint8_t>(t.phase_index("aggregate"));
  CHECK(t.resolve(agg, agg, 3, 4) == i_itz);
  CHECK(t.resolve(agg, agg, 3, 3) == i_agg);
  INFO(two_aggregates << " bonds join two aggregates");
  CHECK(run.specimen.has_mesostructure);
  CHECK(run.specimen.aggregate_fraction_placed == Approx(0.40).margin(0.01));
}

TEST_CASE("a platen starting at full speed is not stopped by its impact transient", "[concrete][platen]") {
  // At 10 1/s the top stress spikes and falls before the bottom feels the load; the post-peak stop
  // is armed only after the load has crossed the specimen and come back.
  const auto parsed = parse_scene(std::string(KOLSKY_SOURCE_DIR) + "/cases/compression/small-2d.toml");
  SceneRun<2> run(parsed);
  run.runner.progress = false;
  run.runner.run();
  REQUIRE(test::platen_of(run).arrival_time_s());
  const auto m = stress_strain_metrics(test::platen_of(run).curve_strain(), test::platen_of(run).curve_stress_Pa());
  // A concrete-like curve: the peak after several transits and at a strain far beyond the transient
  // (about 1e-5 when the transient stopped it), with a positive secant modulus.
  CHECK(test::platen_of(run).inertia().transits_before_peak > 2.0);
  CHECK(m.strain_at_f_c > 5e-4);
  REQUIRE(m.E_Pa);
  CHECK(*m.E_Pa > 0.0);
  CHECK(m.f_c_Pa == Approx(test::platen_of(run).peak().stress_Pa).epsilon(0.05));
}

TEST_CASE("stress-strain metrics of a curve with known answers", "[analysis]") {
  // Linear to f_c = 40 MPa at E = 30 GPa, then linear softening: E and the peak are exact.
  std::vector<double> eps, sig;
  const double E = 30e9, fc = 40e6, e_peak = fc / E;
  for (int k = 0; k <= 400; ++k) {
    const double e = 2.0 * e_peak * k / 400.0;
    eps.push_back(e);
    sig.push_back(e <= e_peak ? E * e : fc - 0.5 * E * (e - e_peak));
  }
  const auto m = stress_strain_metrics(eps, sig);
  CHECK(m.f_c_Pa == Approx(fc));
  CHECK(m.strain_at_f_c == Approx(e_peak));
  REQUIRE(m.E_Pa);
  CHECK(*m.E_Pa == Approx(E).epsilon(1e-9));
  // Softening at -E/2 reaches 0.7 f_c at e_peak + 0.6 f_c / E: the secant is exactly -E/2; from the
  // peak to the end (2 e_peak, stress f_c / 2) the area is a trapezoid, 0.75 f_c e_peak.
  REQUIRE(m.softening_slope_Pa);
  CHECK(*m.softening_slope_Pa == Approx(-0.5 * E).epsilon(1e-9));
  CHECK(m.post_peak_energy_J_m3 == Approx(0.75 * fc * e_peak).epsilon(1e-9));
  // A curve that never rises from below 10 % has no secant modulus, and one that never softens below
  // 70 % of f_c no softening slope.
  CHECK_FALSE(stress_strain_metrics({0.0, 1e-3, 2e-3}, {0.0, fc, 0.8 * fc}).softening_slope_Pa);
  const auto flat = stress_strain_metrics({0.0, 1e-3}, {fc, fc});
  CHECK_FALSE(flat.E_Pa);
}

TEST_CASE("rigid aggregates: the breakable network without the bonds inside aggregates", "[concrete][clumps]") {
  std::string text = small_case_text();
  const auto breakable = parse_scene(write(text, "breakable"));
  text.replace(text.find("aggregate_factor = 2"), 20, "aggregate_factor = 2\naggregates = \"rigid\"");
  const auto rigid = parse_scene(write(text, "rigid"));
  SceneRun<2> a(breakable), b(rigid);
  const auto& ta = a.sim.interfaces;
  const auto i_agg = static_cast<std::uint8_t>(ta.interface_index("aggregate"));
  // Same packing and mesostructure (same seed): every bond of the rigid specimen is a breakable bond
  // that is not inside an aggregate, and all of those are there.
  std::vector<std::pair<int, int>> expected, got;
  for (std::size_t k = 0; k < a.sim.bonds.size(); ++k)
    if (a.sim.bonds.interface_type[k] != i_agg) expected.emplace_back(a.sim.bonds.i[k], a.sim.bonds.j[k]);
  for (std::size_t k = 0; k < b.sim.bonds.size(); ++k) got.emplace_back(b.sim.bonds.i[k], b.sim.bonds.j[k]);
  CHECK(got == expected);
  CHECK(b.specimen.bonds_inside_rigid_clumps == a.specimen.bonds_per_interface[i_agg]);
  CHECK(b.specimen.bonds_per_interface[i_agg] == 0);
  // Every aggregate sphere belongs to a body, one body per aggregate; no pair inside a body.
  const auto& P = b.sim.particles;
  CHECK(b.sim.clumps.size() == b.specimen.aggregates);
  CHECK(b.sim.clumps.member_count() == b.specimen.per_phase[ta.phase_index("aggregate")]);
  for (std::size_t i = 0; i < P.size(); ++i)
    for (auto p = b.sim.pairs.row_start[i]; p < b.sim.pairs.row_start[i + 1]; ++p)
      CHECK_FALSE((P.clump[i] >= 0 && P.clump[i] == P.clump[b.sim.pairs.j[p]]));
  CHECK(b.sim.pipeline.has("rigid_clump_integrate"));
  CHECK_FALSE(a.sim.pipeline.has("rigid_clump_integrate"));
  // Loaded for a while, the aggregates stay rigid: member distances inside a body do not change.
  std::vector<double> d0;
  const auto& C = b.sim.clumps;
  auto member_distances = [&] {
    std::vector<double> d;
    for (std::size_t c = 0; c < C.size(); ++c)
      for (auto k = C.member_start[c] + 1; k < C.member_start[c + 1]; ++k)
        d.push_back((P.position[C.member_slot[k]] - P.position[C.member_slot[C.member_start[c]]]).norm());
    return d;
  };
  d0 = member_distances();
  for (int k = 0; k < 3000; ++k) b.sim.advance();
  const auto d1 = member_distances();
  double worst = 0.0;
  for (std::size_t k = 0; k < d0.size(); ++k) worst = std::max(worst, std::abs(d1[k] - d0[k]) / d0[k]);
  CHECK(worst < 1e-12);
  CHECK(b.sim.broken[i_agg * 2] + b.sim.broken[i_agg * 2 + 1] == 0);
}

TEST_CASE("a 3D cylinder specimen: carved from the packing, aggregates inside, stress over pi R^2", "[concrete][packing]") {
  const std::string text =
      "dimension = 3\nseed = 4\n[concrete]\naggregate_factor = 2\n[particles]\nsource = \"generate\"\ncoordination = 6\n"
      "[particles.generate]\nsize = [\"12 mm\", \"12 mm\", \"10 mm\"]\nshape = \"cylinder\"\nr_min = \"0.3 mm\"\n"
      "r_max = \"0.45 mm\"\nphase = \"mortar\"\npacking_fraction = 0.55\n[mesostructure]\naggregate_fraction = 0.2\n"
      "shape = \"polyhedron\"\nmin_gap = \"0.3 mm\"\n[mesostructure.grading]\nkind = \"fuller\"\nd_min = \"2 mm\"\n"
      "d_max = \"4 mm\"\n[platen]\nstrain_rate = 10\n[stop]\nstrain = 1e-4\n";
  const auto parsed = parse_scene(write(text, "cylinder"));
  SceneRun<3> run(parsed);
  const auto& P = run.sim.particles;
  const auto& rep = run.specimen;
  REQUIRE(rep.shape == "cylinder");
  CHECK(rep.carved > 0);
  double r_reach = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double rho = std::hypot(P.position[i].x() - 6e-3, P.position[i].y() - 6e-3);
    CHECK(rho + P.radius[i] <= 6e-3 * (1 + 1e-12));  // wholly inside
    r_reach = std::max(r_reach, rho + P.radius[i]);
  }
  CHECK(rep.cylinder_radius_m == Approx(r_reach));
  CHECK(test::platen_of(run).area_m2() == Approx(M_PI * r_reach * r_reach));
  // Aggregates were placed inside the cylinder: their fraction is of its volume, and the aggregate
  // spheres' share of the sphere volume follows it.
  CHECK(rep.aggregates > 0);
  CHECK(rep.aggregate_fraction_placed > 0.1);
  CHECK(rep.aggregate_sphere_fraction == Approx(rep.aggregate_fraction_placed).margin(0.08));
  // Porosity is of the cylinder: a dense 3D packing, 40-50 %.
  CHECK(rep.porosity > 0.35);
  CHECK(rep.porosity < 0.55);
  // A 2D scene cannot be a cylinder.
  std::string flat = small_case_text();
  flat.replace(flat.find("phase = \"mortar\""), 16, "phase = \"mortar\"\nshape = \"cylinder\"");
  CHECK_THROWS_AS(parse_scene(write(flat, "flatcyl")), InputError);
}
