#include "specimen.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>

#include "bond_csv.hpp"
#include "io/input_error.hpp"
#include "lammps_data.hpp"
#include "run_file_specimen.hpp"
#include "mesostructure.hpp"
#include "packing.hpp"
#include "reinforcement.hpp"
#include "sphere_csv.hpp"
#include "yade_text.hpp"

namespace kolsky {

double SpecimenReport::cross_section_m2(int axis) const {
  if (cylinder_axis >= 0 && axis == cylinder_axis) return M_PI * cylinder_radius_m * cylinder_radius_m;
  // A dog-bone pulled along its height: the neck's section (its width for the box's across x).
  const bool neck = neck_width_m > 0.0 && axis == static_cast<int>(box_min.size()) - 1;
  double a = depth_m > 0.0 ? depth_m : 1.0;
  for (std::size_t k = 0; k < box_min.size(); ++k)
    if (static_cast<int>(k) != axis) a *= neck && k == 0 ? neck_width_m : box_max[k] - box_min[k];
  return a;
}

double SpecimenReport::volume_m3(int axis) const {
  if (neck_width_m > 0.0) return dog_bone_measure * (depth_m > 0.0 ? depth_m : 1.0);
  return cross_section_m2(axis) * (box_max[static_cast<std::size_t>(axis)] - box_min[static_cast<std::size_t>(axis)]);
}

std::string SpecimenReport::text(const InterfaceTable& table) const {
  std::ostringstream o;
  o << "specimen: " << particles << " spheres (";
  for (std::size_t k = 0; k < per_phase.size(); ++k) o << (k ? ", " : "") << per_phase[k] << " " << table.phases()[k].name;
  o << "), " << bonds << " bonds (";
  for (std::size_t k = 0; k < table.interfaces().size(); ++k)
    o << (k ? ", " : "") << bonds_per_interface[k] << " " << table.interfaces()[k].name;
  o << ")\n  coordination " << coordination << " (" << (bonds_source.empty() ? "" : "bonds from " + bonds_source + ", ")
    << "bonded up to d = " << bond_range << " (R_A + R_B)), porosity "
    << 100.0 * porosity << " %, mean diameter " << mean_diameter_m * 1e3 << " mm";
  if (depth_m > 0) o << ", depth " << depth_m * 1e3 << " mm";
  if (shape == "cylinder")
    o << "\n  cylinder of radius " << cylinder_radius_m * 1e3 << " mm along " << static_cast<char>('x' + cylinder_axis)
      << ", carved from the box packing (" << carved << " spheres outside it removed)";
  if (neck_width_m > 0.0)
    o << "\n  dog-bone: a neck " << neck_width_m * 1e3 << " mm wide and " << neck_length_m * 1e3 << " mm long, fillets of radius "
      << fillet_radius_m * 1e3 << " mm to the full width, carved from the box packing (" << carved << " spheres outside it removed)";
  if (flat_face != 0)
    o << "\n  " << shape << " of radius " << cylinder_radius_m * 1e3 << " mm" << (shape == "half cylinder" ? std::string(" along ") + static_cast<char>('x' + cylinder_axis) : std::string())
      << ", its flat face on the " << (flat_face > 0 ? "top" : "bottom") << ", carved from the box packing (" << carved
      << " spheres outside it removed)";
  if (shape == "disc")
    o << "\n  disc of radius " << cylinder_radius_m * 1e3 << " mm"
      << (flat_half_angle_rad > 0.0 ? " with flats of 2 alpha = " + num(2.0 * flat_half_angle_rad * 180.0 / M_PI) + " deg"
                                    : std::string())
      << ", carved from the box packing (" << carved << " spheres outside it removed)";
  if (notch.present)
    o << "\n  single edge notch from the " << (notch.direction > 0 ? "bottom" : "top") << " face: a = " << notch.depth_m * 1e3
      << " mm (a/W = " << notch.relative_depth() << " of W = " << notch.height_m * 1e3 << " mm) at x = " << notch.plane_m * 1e3 << " mm, "
      << (notch.width_m > 0.0 ? "width " + num(notch.width_m * 1e3) + " mm (" + std::to_string(notch.spheres_removed) +
                                    " spheres removed), "
                              : std::string("zero width (a cut), "))
      << notch.bonds_cut << " bonds across it cut (contacts without tension)";
  for (const auto& b : bars) {
    const auto& ph = table.phases()[b.phase].name;
    o << "\n  bar '" << b.name << "': " << ph << ", " << b.diameter_m * 1e3 << " mm along " << static_cast<char>('x' + b.axis)
      << " from " << b.start_m * 1e3 << " to " << b.end_m * 1e3 << " mm, axis at";
    for (std::size_t k = 0, m = 0; k < box_min.size(); ++k)
      if (static_cast<int>(k) != b.axis) o << " " << static_cast<char>('x' + k) << " = " << b.position_m[m++] * 1e3 << " mm";
    if (b.ribs > 0) o << ", " << b.ribs << " ribs " << b.rib_height_m * 1e3 << " mm high every " << b.rib_spacing_m * 1e3 << " mm";
    o << "; " << b.spheres << " spheres of r " << b.r_min_m * 1e3 << "-" << b.r_max_m * 1e3 << " mm fill "
      << 100.0 * b.sphere_measure / b.profile_measure << " % of its profile; its axial force every "
      << b.station_spacing_m * 1e3 << " mm";
  }
  if (bonds_to_removed_spheres > 0)
    o << "\n  " << bonds_to_removed_spheres << " bonds of the list join spheres the notch removed: left out";
  if (bonds_with_own_values > 0)
    o << "\n  " << bonds_with_own_values << " bonds of the list carry values of their own (k_n, k_s or strengths not their interface's)";
  if (rigid)
    o << "\n  rigid clumps: " << rigid_clumps << " bodies of " << rigid_members << " spheres; "
      << bonds_inside_rigid_clumps << " bonds inside them dropped (coordination counts the bonds left)";
  if (unbonded_overlaps > 0)
    o << "\n  note: " << unbonded_overlaps
      << " overlapping pairs are left without a bond by the coordination target; they start with a repulsive"
         " force (raise particles.coordination or use particles.bond_range to bond them)";
  if (has_mesostructure && !image_source.empty()) {
    o << "\n  mesostructure from " << image_source << ": " << aggregates << " aggregates, "
      << 100.0 * aggregate_fraction_placed << " % of the pixels; aggregate spheres " << 100.0 * aggregate_sphere_fraction
      << " % of the sphere volume; pores " << 100.0 * pore_fraction_placed << " % of the pixels, " << removed_in_pores
      << " spheres removed from them";
    if (!sieve_m.empty()) {
      o << "\n  aggregate sizes (equivalent diameter; sieve mm: passing %):";
      for (std::size_t k = 0; k < sieve_m.size(); ++k) o << " " << sieve_m[k] * 1e3 << ": " << std::lround(100.0 * passing_placed[k]);
    }
    if (aggregates_without_spheres > 0)
      o << "\n  note: " << aggregates_without_spheres
        << " labelled aggregates hold no sphere centre (smaller than the spheres) and are mortar in effect";
  } else if (has_mesostructure) {
    o << "\n  mesostructure: " << aggregates << " aggregates, " << 100.0 * aggregate_fraction_placed << " % of the specimen (asked "
      << 100.0 * aggregate_fraction_requested << " %); aggregate spheres " << 100.0 * aggregate_sphere_fraction
      << " % of the sphere volume; " << pores << " macropores, " << 100.0 * pore_fraction_placed << " % (asked "
      << 100.0 * pore_fraction_requested << " %), " << removed_in_pores << " spheres removed from them";
    if (!sieve_m.empty()) {
      o << "\n  grading (sieve mm: passing placed / asked %):";
      for (std::size_t k = 0; k < sieve_m.size(); ++k)
        o << " " << sieve_m[k] * 1e3 << ": " << std::lround(100.0 * passing_placed[k]) << "/"
          << std::lround(100.0 * passing_requested[k]);
    }
    if (aggregates_given_up + pores_given_up > 0)
      o << "\n  note: " << aggregates_given_up << " aggregates and " << pores_given_up
        << " pores found no free place and were left out (lower mesostructure.aggregate_fraction or min_gap,"
           " or raise attempts)";
    if (aggregates_without_spheres > 0)
      o << "\n  note: " << aggregates_without_spheres
        << " aggregates hold no sphere centre (smaller than the spheres) and are mortar in effect";
  }
  if (generator_sweeps > 0) {
    o << "\n  generated in " << build_seconds << " s (" << generator_sweeps << " relaxation sweeps, largest residual overlap "
      << generator_max_overlap << " of a radius)";
    if (!generator_converged)
      o << "\n  note: the packing did not relax below the overlap tolerance: the target fraction is too dense for this box"
           " (the layer along the walls packs looser); lower particles.generate.packing_fraction" +
           std::string(bars.empty() ? "" : " or a bar's reinforcement.NAME.packing_fraction (its faces are walls too)");
  }
  return o.str();
}

namespace {

// The spheres of `more` after those of `into` (ids as they are).
template <int D>
void append(ParticleStore<D>& into, const ParticleStore<D>& more) {
  ParticleStore<D> joined;
  joined.resize(into.size() + more.size());
  auto copy = [&](const ParticleStore<D>& from, std::size_t at) {
    for (std::size_t s = 0; s < from.size(); ++s) {
      joined.position[at + s] = from.position[s];
      joined.velocity[at + s] = from.velocity[s];
      joined.angular_velocity[at + s] = from.angular_velocity[s];
      joined.radius[at + s] = from.radius[s];
      joined.mass[at + s] = from.mass[s];
      joined.inv_mass[at + s] = from.inv_mass[s];
      joined.inv_inertia[at + s] = from.inv_inertia[s];
      joined.phase[at + s] = from.phase[s];
      joined.clump[at + s] = from.clump[s];
      joined.id[at + s] = from.id[s];
    }
  };
  copy(into, 0);
  copy(more, into.size());
  into = std::move(joined);
}

// Aggregate spheres' share of the sphere area (2D) or volume (3D).
template <int D>
double aggregate_sphere_share(const ParticleStore<D>& P) {
  double solid_all = 0.0, solid_agg = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double r = P.radius[i];
    const double m = D == 2 ? r * r : r * r * r;
    solid_all += m;
    if (P.clump[i] >= 0) solid_agg += m;
  }
  return solid_all > 0.0 ? solid_agg / solid_all : 0.0;
}

// Places aggregates and pores, assigns the spheres to them and fills the mesostructure part of the
// report, with the grading of what was placed next to the requested curve.
template <int D>
void apply_mesostructure(const MesostructureSpec& spec, const InterfaceTable& table, ParticleStore<D>& P,
                         SpecimenReport& rep, const TakenRegion<D>& taken) {
  const auto meso = place_mesostructure<D>(spec, taken);
  const auto assigned =
      assign_mesostructure<D>(meso, static_cast<std::uint8_t>(table.phase_index("aggregate")), P);
  double box = 1.0;
  for (double s : spec.box_m) box *= s;
  if (!spec.outline.box_m.empty()) box = spec.outline.measure();  // fractions are of the specimen
  rep.has_mesostructure = true;
  rep.aggregates = meso.aggregates.size();
  rep.aggregates_given_up = meso.aggregates_given_up;
  rep.pores = meso.pores.size();
  rep.pores_given_up = meso.pores_given_up;
  rep.removed_in_pores = assigned.removed_in_pores;
  rep.aggregate_fraction_requested = meso.aggregate_measure_requested / box;
  rep.aggregate_fraction_placed = meso.aggregate_measure_placed / box;
  rep.pore_fraction_requested = meso.pore_measure_requested / box;
  rep.pore_fraction_placed = meso.pore_measure_placed / box;
  for (auto c : assigned.spheres_per_aggregate) rep.aggregates_without_spheres += c == 0;
  rep.aggregate_sphere_fraction = aggregate_sphere_share(P);
  if (spec.grading && meso.aggregate_measure_placed > 0.0) {
    rep.sieve_m = spec.grading->sizes_m();
    for (double d : rep.sieve_m) {
      rep.passing_requested.push_back(spec.grading->passing(d));
      double below = 0.0;
      for (const auto& a : meso.aggregates)
        if (a.diameter_m <= d) below += equivalent_measure(D, a.diameter_m);
      rep.passing_placed.push_back(below / meso.aggregate_measure_placed);
    }
  }
}

// The mesostructure of a labelled image: report what it holds, in the terms of the generated one.
template <int D>
void apply_image_mesostructure(const ImageMesostructureSpec& spec, const InterfaceTable& table, ParticleStore<D>& P,
                               SpecimenReport& rep) {
  const auto a = assign_from_image<D>(spec, static_cast<std::uint8_t>(table.phase_index("aggregate")), P);
  const auto& img = *spec.image;
  rep.has_mesostructure = true;
  rep.image_source = img.path + " (" + std::to_string(img.nx) + " x " + std::to_string(img.ny) +
                     (D == 3 ? " x " + std::to_string(img.nz) : "") + " pixels of " + num(spec.pixel_m * 1e3) + " mm)";
  rep.aggregates = a.aggregates;
  rep.aggregate_fraction_placed = a.aggregate_fraction;
  rep.pore_fraction_placed = a.pore_fraction;
  rep.removed_in_pores = a.removed_in_pores;
  for (auto c : a.spheres_per_aggregate) rep.aggregates_without_spheres += c == 0;
  rep.aggregate_sphere_fraction = aggregate_sphere_share(P);
  if (!a.aggregate_diameter_m.empty()) {
    // Sieves at powers of two mm (0.125 ... ), from below the smallest to the largest aggregate.
    const double d_min = *std::min_element(a.aggregate_diameter_m.begin(), a.aggregate_diameter_m.end());
    const double d_max = *std::max_element(a.aggregate_diameter_m.begin(), a.aggregate_diameter_m.end());
    double total = 0.0;
    for (double d : a.aggregate_diameter_m) total += equivalent_measure(D, d);
    for (double sieve = 0.125e-3; sieve < 2.0 * d_max; sieve *= 2.0) {
      if (sieve * 2.0 < d_min) continue;
      double below = 0.0;
      for (double d : a.aggregate_diameter_m)
        if (d <= sieve) below += equivalent_measure(D, d);
      rep.sieve_m.push_back(sieve);
      rep.passing_placed.push_back(below / total);
    }
  }
}

}  // namespace

template <int D>
SpecimenReport build_specimen(const SpecimenScene& scene, Simulation<D>& sim) {
  using Vec = typename Dim<D>::Vec;
  const auto t0 = std::chrono::steady_clock::now();
  SpecimenReport rep;
  std::vector<RibbedBar<D>> bars;
  ParticleStore<D> bar_spheres;  // every bar's, in bar order
  sim.interfaces = scene.interfaces;
  const auto& src = scene.particles;
  auto& P = sim.particles;
  double box_measure = 0.0;
  std::optional<std::vector<ImportedBond>> imported_bonds;
  std::size_t src_rows = 0;  // the sphere list's rows
  if (src.kind == "generate") {
    PackingSpec spec;
    spec.box_m = src.box_m;
    spec.r_min_m = src.r_min_m;
    spec.r_max_m = src.r_max_m;
    spec.packing_fraction = src.packing_fraction;
    spec.seed = scene.seed;
    spec.phase = static_cast<std::uint8_t>(scene.interfaces.phase_index(src.phase));
    // Bars: each profile packed with its own spheres, together with the matrix around them (the
    // matrix's centres kept out of a profile to within the bars' smallest radius, so that the two
    // packings meet as one packing's spheres do, not as two faces of a plane).
    std::vector<PackedRegion<D>> bar_regions;
    KeepOut<D> around_bars;
    double reach_in = INFINITY;
    for (const auto& bs : scene.reinforcement) {
      bars.push_back(make_ribbed_bar<D>(bs, src.box_m));
      bar_regions.push_back(
          bar_packing_region<D>(bs, bars.back(), static_cast<std::uint8_t>(scene.interfaces.phase_index(bs.phase))));
      around_bars.measure += bars.back().measure();
      reach_in = std::min(reach_in, bs.r_min_m);
    }
    around_bars.contains = [&bars](const Vec& x) {
      for (const auto& b : bars)
        if (b.contains(x)) return true;
      return false;
    };
    around_bars.push_out = [&bars, reach_in](Vec x, double r) {
      for (const auto& b : bars) x = b.push_out(x, std::max(0.0, r - reach_in));
      return x;
    };
    const auto g = bars.empty() ? generate_packing<D>(spec, P) : generate_packing_with<D>(spec, around_bars, bar_regions, P);
    if (!bars.empty()) {
      // The matrix's spheres stay in P; each bar's are set aside and join after the mesostructure.
      std::size_t at = g.per_population[0];
      for (std::size_t k = 0; k < bars.size(); ++k) {
        std::vector<std::int32_t> slots(g.per_population[k + 1]);
        std::iota(slots.begin(), slots.end(), static_cast<std::int32_t>(at));
        at += slots.size();
        const auto one = P.select(slots);
        rep.bars.push_back(bar_report<D>(scene.reinforcement[k], bars[k], bar_regions[k].spec.phase, one.radius));
        append(bar_spheres, one);
      }
      std::vector<std::int32_t> matrix(g.per_population[0]);
      std::iota(matrix.begin(), matrix.end(), 0);
      P.take(matrix);
    }
    rep.generator_max_overlap = g.max_overlap_ratio;
    rep.generator_sweeps = g.sweeps;
    rep.generator_converged = g.max_overlap_ratio <= spec.overlap_tolerance;
    box_measure = src.shape.measure();
    if (src.shape.kind != SpecimenShape::Kind::box) {
      // Carve the cylinder (or half cylinder) out of the box packing: a sphere stays if it lies wholly inside.
      std::vector<std::int32_t> kept;
      for (std::size_t i = 0; i < P.size(); ++i)
        if (src.shape.contains(P.position[i], P.radius[i])) kept.push_back(static_cast<std::int32_t>(i));
      rep.carved = P.size() - kept.size();
      P.take(kept);
      std::iota(P.id.begin(), P.id.end(), 0);
      rep.shape = src.shape.name();
      if (src.shape.kind == SpecimenShape::Kind::dog_bone) {
        rep.neck_width_m = src.shape.neck_width_m;
        rep.neck_length_m = src.shape.neck_length_m;
        rep.fillet_radius_m = src.shape.fillet_radius_m;
        rep.dog_bone_measure = box_measure;
        const double mid = 0.5 * src.shape.box_m[static_cast<std::size_t>(src.shape.height_axis())];
        const double half = 0.5 * src.shape.neck_length_m + src.shape.fillet_length_m();
        rep.reduced_from_m = mid - half;
        rep.reduced_to_m = mid + half;
      } else {
        rep.cylinder_axis = src.shape.axis;
        rep.flat_half_angle_rad = src.shape.flat_half_angle_rad;
        if (src.shape.kind == SpecimenShape::Kind::half_cylinder) rep.flat_face = src.shape.flat_on_top ? 1 : -1;
        // The radius the spheres reach (the outline's, less the gap the carving leaves).
        const int a = (src.shape.axis + 1) % 3, b = (src.shape.axis + 2) % 3;
        for (std::size_t i = 0; i < P.size(); ++i) {
          const double dx = P.position[i][a] - src.shape.circle_centre(a), dy = P.position[i][b] - src.shape.circle_centre(b);
          rep.cylinder_radius_m = std::max(rep.cylinder_radius_m, std::sqrt(dx * dx + dy * dy) + P.radius[i]);
        }
      }
    }
  } else {
    if (src.kind == "csv") read_sphere_csv<D>(src.csv_path, scene.interfaces, P);
    else if (src.kind == "yade") read_yade_text<D>(src.csv_path, src.phase_of_material, src.import_phase, scene.interfaces, P);
    else if (src.kind == "lammps") {
      auto listed = read_lammps_data<D>(src.csv_path, src.phase_of_material, src.interface_of_bond_type, scene.interfaces, P);
      if (!listed.empty()) {
        if (src.bonding_rule_given)
          throw InputError(src.csv_path + ": its Bonds section gives " + std::to_string(listed.size()) +
                           " bonds; expected no particles.bond_range or particles.coordination beside them (or a file without bonds)");
        imported_bonds = std::move(listed);
      }
    }
    else imported_bonds = read_run_file_specimen<D>(src.csv_path, scene.interfaces, P);
    src_rows = P.size();
    if (!src.bonds_csv_path.empty()) imported_bonds = read_bond_csv<D>(src.bonds_csv_path, scene.interfaces, P);
  }
  const TakenRegion<D> near_a_bar = [&bars](const Vec& x, double grow) { return near_bars<D>(bars, x, grow); };
  if (scene.mesostructure)
    apply_mesostructure<D>(*scene.mesostructure, scene.interfaces, P, rep, bars.empty() ? TakenRegion<D>{} : near_a_bar);
  if (scene.image_mesostructure) apply_image_mesostructure<D>(*scene.image_mesostructure, scene.interfaces, P, rep);
  std::vector<std::int32_t> list_row;  // a notched list's row of each sphere the notch left (empty: ids are rows)
  if (scene.notch) {
    rep.notch = cut_notch_slot<D>(*scene.notch, P);
    list_row = P.id;
    std::iota(P.id.begin(), P.id.end(), 0);
  }
  // The bars' spheres after the matrix's, with the ids that follow (a bar crosses a notch whole).
  std::uint32_t bar_phases = 0;
  if (!bars.empty()) {
    std::iota(P.id.begin(), P.id.end(), 0);
    auto first = static_cast<std::int32_t>(P.size());
    for (auto& b : rep.bars) {
      b.first_id = first;
      first += static_cast<std::int32_t>(b.spheres);
      bar_phases |= 1u << b.phase;
    }
    append(P, bar_spheres);
    std::iota(P.id.begin(), P.id.end(), 0);
  }
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) P.set_sphere_mass(i, scene.interfaces.phases()[P.phase[i]].density_kg_m3);
  sort_spatially(P);

  // Rigid clumps get the bond network of breakable ones (the same mortar and ITZ bonds, so that the two
  // aggregate modes differ only in the aggregates); then the bonds inside a clump are dropped.
  InterfaceTable bonding = sim.interfaces;
  bonding.set_clumps_rigid(false);
  BondReport b;
  if (imported_bonds) {
    std::vector<std::int32_t> slot_of_row(src_rows, -1);
    for (std::size_t s = 0; s < n; ++s) slot_of_row[static_cast<std::size_t>(list_row.empty() ? P.id[s] : list_row[P.id[s]])] =
        static_cast<std::int32_t>(s);
    const auto listed = bonds_from_list<D>(P, *imported_bonds, slot_of_row, sim.interfaces, sim.bonds);
    b = listed.report;
    rep.bonds_with_own_values = listed.own_values;
    rep.bonds_source = src.bonds_csv_path.empty() ? src.csv_path : src.bonds_csv_path;
    rep.bonds_to_removed_spheres = listed.dropped;
  } else {
    b = src.coordination ? make_bonds_to_coordination<D>(P, bonding, *src.coordination, sim.bonds)
                         : make_bonds<D>(P, bonding, src.bond_range, sim.bonds);
  }
  if (sim.interfaces.clumps_rigid()) {
    rep.rigid = true;
    BondTable kept;
    for (std::size_t k = 0; k < sim.bonds.size(); ++k) {
      const auto ci = P.clump[sim.bonds.i[k]];
      if (ci >= 0 && ci == P.clump[sim.bonds.j[k]]) {
        --b.per_interface[sim.bonds.interface_type[k]];
        ++rep.bonds_inside_rigid_clumps;
      } else {
        kept.add(sim.bonds.i[k], sim.bonds.j[k], sim.bonds.interface_type[k], sim.bonds.initial_overlap_m[k]);
        kept.failure.back() = sim.bonds.failure[k];  // a listed bond may come cut
        if (sim.bonds.has_own_params()) kept.own_params.push_back(sim.bonds.own_params[k]);
      }
    }
    sim.bonds = std::move(kept);
    b.bonds = sim.bonds.size();
    b.coordination = n ? 2.0 * static_cast<double>(b.bonds) / static_cast<double>(n) : 0.0;
    std::vector<std::int32_t> ids(P.clump.begin(), P.clump.end());
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    rep.rigid_clumps = static_cast<std::size_t>(std::count_if(ids.begin(), ids.end(), [](auto c) { return c >= 0; }));
    rep.rigid_members = static_cast<std::size_t>(std::count_if(P.clump.begin(), P.clump.end(), [](auto c) { return c >= 0; }));
  }
  if (rep.notch.present) {
    cut_notch_bonds<D>(rep.notch, P, sim.bonds, b.per_interface, bar_phases);
    b.bonds = static_cast<std::size_t>(std::count(sim.bonds.failure.begin(), sim.bonds.failure.end(), FailureMode::intact));
    b.coordination = n ? 2.0 * static_cast<double>(b.bonds) / static_cast<double>(n) : 0.0;
  }
  rep.particles = n;
  rep.bonds = b.bonds;
  rep.coordination = b.coordination;
  rep.bond_range = b.equivalent_range;
  rep.unbonded_overlaps = b.unbonded_overlaps;
  rep.bonds_per_interface = b.per_interface;
  rep.per_phase.assign(scene.interfaces.phases().size(), 0);
  for (auto ph : P.phase) ++rep.per_phase[ph];

  Vec lo = Vec::Constant(INFINITY), hi = Vec::Constant(-INFINITY);
  double solid = 0.0, diam = 0.0, matrix_diam = 0.0;
  std::size_t matrix_spheres = 0;
  for (std::size_t i = 0; i < n; ++i) {
    lo = lo.cwiseMin(P.position[i] - Vec::Constant(P.radius[i]));
    hi = hi.cwiseMax(P.position[i] + Vec::Constant(P.radius[i]));
    const double r = P.radius[i];
    solid += D == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r;
    diam += 2.0 * r;
    if (!((bar_phases >> P.phase[i]) & 1u)) {
      matrix_diam += 2.0 * r;
      ++matrix_spheres;
    }
  }
  rep.mean_diameter_m = n ? diam / n : 0.0;
  // The matrix's mean diameter: a 2D specimen's default depth, whatever the bars' spheres are.
  const double matrix_diameter = matrix_spheres ? matrix_diam / static_cast<double>(matrix_spheres) : 0.0;
  if (box_measure == 0.0) {
    box_measure = 1.0;
    for (int k = 0; k < D; ++k) box_measure *= hi[k] - lo[k];
  }
  rep.porosity = 1.0 - solid / box_measure;
  for (int k = 0; k < D; ++k) {
    rep.box_min.push_back(lo[k]);
    rep.box_max.push_back(hi[k]);
  }
  if (D == 2) {
    rep.depth_m = src.depth_m ? *src.depth_m : matrix_diameter;
    for (auto& b : rep.bars) {  // a 2D bar is a strip of the specimen's depth
      b.section_m2 = b.diameter_m * rep.depth_m;
      b.perimeter_m = 2.0 * rep.depth_m;
    }
  }

  rep.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

template SpecimenReport build_specimen<2>(const SpecimenScene&, Simulation<2>&);
template SpecimenReport build_specimen<3>(const SpecimenScene&, Simulation<3>&);

}  // namespace kolsky
