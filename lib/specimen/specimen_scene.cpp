#include "specimen_scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/number_text.hpp"
#include "particle_budget.hpp"

namespace kolsky {

namespace {
constexpr double kBig = 1e300;
const Range positive{0.0, kBig, true};
const Range non_negative{0.0, kBig, false};
}  // namespace

namespace {

InterfaceParams read_interface_params(SceneReader& r, const std::string& k, const std::string& name,
                                      const InterfaceParams* fallback) {
  auto get = [&](const std::string& key, Unit u, Range range, double InterfaceParams::*field) {
    return r.quantity(k + key, u, range, fallback ? std::optional<double>(fallback->*field) : std::nullopt);
  };
  InterfaceParams p;
  p.name = name;
  p.E_c_Pa = get("E_c", Unit::pressure, {0.0, 1e13, true}, &InterfaceParams::E_c_Pa);
  p.nu_c = get("nu_c", Unit::none, {0.0, 10.0}, &InterfaceParams::nu_c);
  const double mu = r.quantity(k + "mu_c", Unit::angle_deg, {0.0, 89.9},
                               fallback ? std::optional<double>(std::atan(fallback->tan_mu) * 180.0 / M_PI) : std::nullopt);
  p.tan_mu = std::tan(mu * M_PI / 180.0);
  p.C_Pa = get("C", Unit::pressure, {0.0, 1e12}, &InterfaceParams::C_Pa);
  p.T_Pa = get("T", Unit::pressure, {0.0, 1e12}, &InterfaceParams::T_Pa);
  // Optional on every interface (an interface taken from another takes its values).
  p.T_yield_Pa = r.quantity(k + "T_yield", Unit::pressure, {0.0, 1e12}, fallback ? fallback->T_yield_Pa : 0.0);
  p.hardening = r.quantity(k + "hardening", Unit::none, {0.0, 0.99}, fallback ? fallback->hardening : 0.0);
  if (p.T_yield_Pa > 0.0 && !(p.T_yield_Pa < p.T_Pa))
    r.fail(k + "T_yield", "a tensile yield below T (" + num(p.T_Pa / 1e6) + " MPa): a bond yields before it breaks",
           num(p.T_yield_Pa / 1e6) + " MPa");
  if (p.hardening > 0.0 && !p.yields())
    r.fail(k + "hardening", "T_yield as well (hardening is the slope after yield)", "hardening without T_yield");
  return p;
}

std::uint8_t phase_named(SceneReader& r, const SpecimenScene& s, const std::string& key, const std::string& name) {
  const int k = s.interfaces.phase_index(name);
  if (k < 0) r.fail(key, "names of phases defined under [materials]", "\"" + name + "\"");
  return static_cast<std::uint8_t>(k);
}

// Each pair of phases has one interface, and two spheres of two different clumps may have one of
// their own (between_clumps; the ITZ between two aggregates): a pair claimed twice is refused (the
// later would silently win), and so is a pair of phases with no interface at all.
void read_interface_table(SceneReader& r, SpecimenScene& s) {
  for (const auto& name : r.subtables("materials")) {
    const double rho = r.quantity("materials." + name + ".density", Unit::density, {1.0, 1e5});
    s.interfaces.add_phase({name, rho});
  }
  auto& t = s.interfaces;
  auto pair_text = [&](std::uint8_t a, std::uint8_t b) {
    return "[\"" + t.phases()[a].name + "\", \"" + t.phases()[b].name + "\"]";
  };
  for (const auto& name : r.subtables("interfaces")) {
    const std::string k = "interfaces." + name + ".";
    const auto idx = t.add_interface(read_interface_params(r, k, name, nullptr));
    const auto phases = r.string_list(k + "phases", 2);
    const auto a = phase_named(r, s, k + "phases", phases[0]), b = phase_named(r, s, k + "phases", phases[1]);
    if (t.rule(a, b) != InterfaceTable::kNone)
      r.fail(k + "phases", "a pair of phases no other interface has (one interface per pair; two different clumps touching: between_clumps)",
             pair_text(a, b) + ", the pair of interface '" + t[t.rule(a, b)].name + "' already");
    t.set_rule(a, b, idx);
    if (r.has(k + "between_clumps")) {
      // Spheres of these phases in two different clumps (two aggregates touching) use this interface.
      const auto pair = r.string_list(k + "between_clumps", 2);
      const auto c = phase_named(r, s, k + "between_clumps", pair[0]), d = phase_named(r, s, k + "between_clumps", pair[1]);
      if (t.rule_between_clumps(c, d) != InterfaceTable::kNone)
        r.fail(k + "between_clumps", "a pair of phases no other interface has between clumps",
               pair_text(c, d) + ", between the clumps of interface '" + t[t.rule_between_clumps(c, d)].name + "' already");
      t.set_rule_between_clumps(c, d, idx);
    }
  }
  for (std::size_t a = 0; a < t.phases().size(); ++a)
    for (std::size_t b = a; b < t.phases().size(); ++b)
      if (t.rule(static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b)) == InterfaceTable::kNone)
        r.fail("interfaces", "an interface for every pair of phases (spheres of any two phases may touch)",
               "none for " + pair_text(static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b)) +
                   ": add [interfaces.NAME] with phases = " + pair_text(static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b)));
}

// docs/model.md section 4, Table 1: mortar as given (defaults: the compression study's mortar), aggregate
// E_c, C, T = factor x mortar, ITZ = itz_factor x mortar (0.7; E_c 7.84 GPa for Table 1's 7.8),
// nu_c and mu_c as the mortar's. Mortar-mortar: mortar; spheres of one aggregate: aggregate;
// mortar-aggregate and two different aggregates: ITZ.
void read_concrete(SceneReader& r, SpecimenScene& s) {
  auto& c = s.concrete;
  c.given = true;
  c.aggregate_factor = r.quantity("concrete.aggregate_factor", Unit::none, {0.0, 1000.0, true});
  c.itz_factor = r.quantity("concrete.itz_factor", Unit::none, {0.0, 10.0, true}, 0.7);
  c.aggregates = r.text_value("concrete.aggregates", {"breakable", "rigid"}, std::string("breakable"));
  InterfaceParams table1;
  table1.E_c_Pa = 11.2e9;
  table1.nu_c = 0.2;
  table1.tan_mu = std::tan(18.0 * M_PI / 180.0);
  table1.C_Pa = 48e6;
  table1.T_Pa = 24e6;
  const InterfaceParams mortar = read_interface_params(r, "concrete.mortar.", "mortar", &table1);
  const double rho_m = r.quantity("concrete.mortar.density", Unit::density, {1.0, 1e5}, 2400.0);
  const double rho_a = r.quantity("concrete.aggregate_density", Unit::density, {1.0, 1e5}, 2600.0);
  auto scaled = [&](const std::string& name, double f) {
    InterfaceParams p = mortar;
    p.name = name;
    p.E_c_Pa *= f;
    p.C_Pa *= f;
    p.T_Pa *= f;
    return p;
  };
  auto& t = s.interfaces;
  const auto ph_m = t.add_phase({"mortar", rho_m});
  const auto ph_a = t.add_phase({"aggregate", rho_a});
  const auto i_m = t.add_interface(mortar);
  const auto i_a = t.add_interface(scaled("aggregate", c.aggregate_factor));
  const auto i_itz = t.add_interface(scaled("itz", c.itz_factor));
  t.set_rule(ph_m, ph_m, i_m);
  t.set_rule(ph_a, ph_a, i_a);
  t.set_rule(ph_m, ph_a, i_itz);
  t.set_rule_between_clumps(ph_a, ph_a, i_itz);
  t.set_clumps_rigid(c.aggregates == "rigid");
}

// [contacts]: where the law's conventions part from other codes' (contact_conventions.hpp,
// docs/conventions.md); a preset sets all four, each key on its own overrides it.
void read_contact_conventions(SceneReader& r, SpecimenScene& s) {
  const std::string k = "contacts.";
  const auto preset = r.text_value(k + "preset", {"kolsky", "yade"}, std::string("kolsky"));
  const ContactConventions base = preset == "yade" ? ContactConventions::yade() : ContactConventions{};
  ContactConventions c;
  c.material_new_contacts = r.text_value(k + "new_contact_stiffness", {"interface", "material"},
                                         std::string(base.material_new_contacts ? "material" : "interface")) == "material";
  c.signed_broken_reference = r.text_value(k + "broken_bond_reference", {"clamped", "signed"},
                                           std::string(base.signed_broken_reference ? "signed" : "clamped")) == "signed";
  c.delete_on_tensile_break = r.boolean(k + "delete_on_tensile_break", base.delete_on_tensile_break);
  c.material_walls = r.text_value(k + "wall_stiffness", {"wall", "material"},
                                  std::string(base.material_walls ? "material" : "wall")) == "material";
  try {
    s.interfaces.set_conventions(c);
  } catch (const std::length_error& e) {
    r.fail(k + "new_contact_stiffness", "at most " + std::to_string(InterfaceTable::kMaxInterfaces) + " interfaces in all", e.what());
  }
}

// [mesostructure]: aggregates from a grading curve and macropores, in a generated packing.
MesostructureSpec read_mesostructure(SceneReader& r, const SpecimenScene& s) {
  const std::string m = "mesostructure.";
  const int D = s.dimension;
  MesostructureSpec spec;
  spec.box_m = s.particles.box_m;
  spec.outline = s.particles.shape;
  spec.seed = s.seed;
  const Range positive{0.0, 1e300, true};
  spec.aggregate_fraction = r.quantity(m + "aggregate_fraction", Unit::none, {0.0, 0.75}, 0.0);
  if (spec.aggregate_fraction > 0.0) {
    const std::string g = m + "grading.";
    const auto kind = r.text_value(g + "kind", {"fuller", "sieve"});
    try {
      if (kind == "fuller") {
        const double d_min = r.quantity(g + "d_min", Unit::length, positive);
        const double d_max = r.quantity(g + "d_max", Unit::length, positive);
        if (d_max <= d_min) r.fail(g + "d_max", "d_max > d_min", std::to_string(d_max) + " m");
        spec.grading = GradingCurve::fuller(d_min, d_max, r.quantity(g + "exponent", Unit::none, {0.05, 5.0}, 0.5));
      } else {
        const auto sizes = r.vector(g + "sizes", Unit::length, SceneReader::kAnyLength, positive);
        const auto passing = r.vector(g + "passing_percent", Unit::none, sizes.size(), {0.0, 100.0});
        std::vector<double> fraction;
        for (double p : passing) fraction.push_back(p / 100.0);
        spec.grading = GradingCurve::sieve(sizes, fraction);
      }
    } catch (const std::invalid_argument& e) {
      r.fail(g + (kind == "fuller" ? "exponent" : "sizes"), "a valid grading curve", e.what());
    }
    const std::vector<std::string> shapes = D == 2 ? std::vector<std::string>{"circle", "ellipse", "polygon"}
                                                   : std::vector<std::string>{"sphere", "ellipsoid", "polyhedron"};
    const auto shape = r.text_value(m + "shape", shapes, shapes[2]);
    auto& sh = spec.aggregate_shape;
    const bool round = shape == shapes[0];
    sh.shape = shape == shapes[2] ? InclusionShape::polytope : InclusionShape::ellipsoid;
    const auto aspect = r.vector(m + "aspect_ratio", Unit::none, 2, {1.0, 10.0},
                                 round ? std::vector<double>{1.0, 1.0} : std::vector<double>{1.0, 1.6});
    if (round && aspect[1] != 1.0) r.fail(m + "aspect_ratio", "[1, 1] for " + shape + "s (use " + shapes[1] + ")", "a ratio above 1");
    if (aspect[1] < aspect[0]) r.fail(m + "aspect_ratio", "[min, max] with min <= max", "max < min");
    sh.aspect_min = aspect[0];
    sh.aspect_max = aspect[1];
    if (sh.shape == InclusionShape::polytope) {
      const auto faces = r.vector(m + "faces", Unit::none, 2, {D == 2 ? 4.0 : 6.0, 64.0},
                                  D == 2 ? std::vector<double>{6, 10} : std::vector<double>{10, 16});
      if (faces[1] < faces[0]) r.fail(m + "faces", "[min, max] with min <= max", "max < min");
      sh.faces_min = static_cast<int>(faces[0]);
      sh.faces_max = static_cast<int>(faces[1]);
    }
  }
  spec.min_gap_m = r.quantity(m + "min_gap", Unit::length, {0.0, 1.0}, s.particles.r_max_m);
  spec.pore_fraction = r.quantity(m + "pore_fraction", Unit::none, {0.0, 0.3}, 0.0);
  // The pore sizes are read (and checked) also at pore_fraction = 0, so that --set
  // mesostructure.pore_fraction=0 switches a scene's pores off without editing it.
  if (spec.pore_fraction > 0.0 || r.has(m + "pore_d_min") || r.has(m + "pore_d_max")) {
    spec.pore_d_min_m = r.quantity(m + "pore_d_min", Unit::length, positive);
    spec.pore_d_max_m = r.quantity(m + "pore_d_max", Unit::length, positive, spec.pore_d_min_m);
    if (spec.pore_d_max_m < spec.pore_d_min_m)
      r.fail(m + "pore_d_max", "pore_d_max >= pore_d_min", std::to_string(spec.pore_d_max_m) + " m");
  }
  spec.attempts = static_cast<int>(r.integer(m + "attempts", 1, 100000000, 20000));
  return spec;
}

// [mesostructure.image]: a labelled image (2D) or voxel volume (3D), read and checked here so that a
// bad image stops the run before anything is built.
ImageMesostructureSpec read_image_mesostructure(SceneReader& r, int dimension) {
  const std::string k = "mesostructure.image.";
  for (const char* other : {"aggregate_fraction", "grading", "shape", "aspect_ratio", "faces", "min_gap", "pore_fraction",
                            "pore_d_min", "pore_d_max", "attempts"})
    if (r.has(std::string("mesostructure.") + other))
      r.fail(std::string("mesostructure.") + other,
             "no grading or placement keys beside [mesostructure.image] (the image is the mesostructure)", "both");
  ImageMesostructureSpec spec;
  const std::string file = r.path_value(k + "file");
  const std::string dataset = r.text_value(k + "dataset", {}, std::string());
  auto image = std::make_shared<LabelImage>(read_label_image(file, dataset));
  if (image->dimension() != dimension)
    r.fail(k + "file", dimension == 2 ? "a 2D image for dimension = 2" : "a 3D voxel volume for dimension = 3",
           image->dimension() == 2 ? "a 2D image" : "a volume of " + std::to_string(image->nz) + " slices");
  if (image->spacing_m && !r.has(k + "pixel_size")) {
    spec.pixel_m = *image->spacing_m;
  } else {
    spec.pixel_m = r.quantity(k + "pixel_size", Unit::length, {0.0, 1.0, true});
  }
  auto& L = spec.labels;
  L.mortar = static_cast<std::uint16_t>(r.integer(k + "labels.mortar", 0, 65535, 0));
  L.pore = static_cast<std::uint16_t>(r.integer(k + "labels.pore", 0, 65535, 1));
  const auto agg = r.vector(k + "labels.aggregate", Unit::none, 2, {0.0, 65535.0}, std::vector<double>{2, 65535});
  if (agg[1] < agg[0] || agg[0] != std::floor(agg[0]) || agg[1] != std::floor(agg[1]))
    r.fail(k + "labels.aggregate", "[first, last] integer labels with first <= last", "[" + num(agg[0]) + ", " + num(agg[1]) + "]");
  L.aggregate_min = static_cast<std::uint16_t>(agg[0]);
  L.aggregate_max = static_cast<std::uint16_t>(agg[1]);
  if (L.mortar == L.pore) r.fail(k + "labels.pore", "a label different from the mortar's", std::to_string(L.pore));
  const long long bad = first_unknown_label(*image, L);
  if (bad >= 0)
    throw InputError(file + ": " + image->where(static_cast<std::size_t>(bad)) + " has label " +
                     std::to_string(image->labels[static_cast<std::size_t>(bad)]) + ", expected mortar " +
                     std::to_string(L.mortar) + ", pore " + std::to_string(L.pore) + " or an aggregate " +
                     std::to_string(L.aggregate_min) + " to " + std::to_string(L.aggregate_max) + " (set by " +
                     k + "labels in " + r.path() + ")");
  spec.image = image;
  return spec;
}

// particles.generate's dog-bone keys (specimen_shape.hpp): the neck's width (required), its length
// (a third of the height by default) and the fillets' radius (by default the width the neck takes
// off: fillets of 60 degrees of arc); the fillets must leave both ends some height.
void read_dog_bone(SceneReader& r, const std::string& g, SpecimenShape& shape) {
  shape.kind = SpecimenShape::Kind::dog_bone;
  const double W = shape.box_m[0], H = shape.box_m[static_cast<std::size_t>(shape.height_axis())];
  shape.neck_width_m = r.quantity(g + "neck_width", Unit::length, positive);
  if (!(shape.neck_width_m < W))
    r.fail(g + "neck_width", "less than the specimen's width across x (" + num(W * 1e3) + " mm)", num(shape.neck_width_m * 1e3) + " mm");
  shape.neck_length_m = r.quantity(g + "neck_length", Unit::length, non_negative, H / 3.0);
  const double cut = 0.5 * (W - shape.neck_width_m);
  shape.fillet_radius_m = r.quantity(g + "fillet_radius", Unit::length, positive, 2.0 * cut);
  if (shape.fillet_radius_m < cut)
    r.fail(g + "fillet_radius", "at least half the width the neck takes off (" + num(cut * 1e3) + " mm), so the fillet reaches the full width",
           num(shape.fillet_radius_m * 1e3) + " mm");
  const double reduced = shape.neck_length_m + 2.0 * shape.fillet_length_m();
  if (!(reduced < H))
    r.fail(g + "neck_length", "a neck and fillets shorter than the height (" + num(H * 1e3) + " mm), leaving ends to grip",
           "neck " + num(shape.neck_length_m * 1e3) + " mm and fillets of " + num(shape.fillet_length_m() * 1e3) + " mm each");
}

// [reinforcement.NAME]: bars packed with their own spheres before the matrix (reinforcement.hpp).
std::vector<ReinforcementSpec> read_reinforcement(SceneReader& r, const SpecimenScene& s) {
  std::vector<ReinforcementSpec> bars;
  const std::size_t D = static_cast<std::size_t>(s.dimension);
  const auto& box = s.particles.box_m;
  for (const auto& name : r.subtables("reinforcement")) {
    const std::string k = "reinforcement." + name + ".";
    ReinforcementSpec b;
    b.name = name;
    b.phase = r.text_value(k + "phase", {}, std::string("steel"));
    if (s.interfaces.phase_index(b.phase) < 0)
      r.fail(k + "phase", "a phase defined under [materials] (the bar's, e.g. steel)", "\"" + b.phase + "\"");
    if (s.interfaces.phase_index(b.phase) == s.interfaces.phase_index(s.particles.phase))
      r.fail(k + "phase", "a phase of its own, not the packing's", "\"" + b.phase + "\"");
    const std::vector<std::string> axes = D == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
    b.axis = r.text_value(k + "axis", axes, std::string("x"))[0] - 'x';
    b.diameter_m = r.quantity(k + "diameter", Unit::length, positive);
    b.rib_height_m = r.quantity(k + "rib_height", Unit::length, non_negative, 0.0);
    if (b.rib_height_m > 0.0) {
      b.rib_spacing_m = r.quantity(k + "rib_spacing", Unit::length, positive);
      b.rib_width_m = r.quantity(k + "rib_width", Unit::length, positive);
      if (b.rib_width_m >= b.rib_spacing_m)
        r.fail(k + "rib_width", "a rib narrower than its spacing (" + num(b.rib_spacing_m * 1e3) + " mm)",
               num(b.rib_width_m * 1e3) + " mm");
      b.rib_offset_m = r.quantity(k + "rib_offset", Unit::length, {-kBig, kBig}, 0.0);
    }
    b.r_min_m = r.quantity(k + "r_min", Unit::length, positive);
    b.r_max_m = r.quantity(k + "r_max", Unit::length, positive);
    if (b.r_min_m > b.r_max_m)
      r.fail(k + "r_max", "r_max >= r_min (" + num(b.r_min_m * 1e3) + " mm)", num(b.r_max_m * 1e3) + " mm");
    if (b.r_max_m > 0.25 * b.diameter_m)
      r.fail(k + "r_max", "spheres of at most a quarter of the bar's diameter (" + num(0.25 * b.diameter_m * 1e3) +
                              " mm), so that at least two fit across it", num(b.r_max_m * 1e3) + " mm");
    if (b.rib_height_m > 0.0 && 2.0 * b.r_min_m > std::min(b.rib_height_m, b.rib_width_m))
      r.fail(k + "r_min", "spheres that fit in a rib (2 r_min <= rib height and width, " +
                              num(std::min(b.rib_height_m, b.rib_width_m) * 1e3) + " mm)",
             num(b.r_min_m * 1e3) + " mm");
    b.packing_fraction = r.quantity(k + "packing_fraction", Unit::none, {0.1, D == 2 ? 0.86 : 0.64}, 0.0);
    b.station_spacing_m = r.quantity(k + "station_spacing", Unit::length, positive, 0.5 * b.diameter_m);
    const double L = box[static_cast<std::size_t>(b.axis)];
    if (r.has(k + "start")) b.start_m = r.quantity(k + "start", Unit::length, {0.0, L});
    if (r.has(k + "end")) b.end_m = r.quantity(k + "end", Unit::length, {0.0, L});
    if (b.start_m.value_or(0.0) + 4.0 * b.r_max_m >= b.end_m.value_or(L))
      r.fail(k + "end", "an end beyond the start (" + num(b.start_m.value_or(0.0) * 1e3) + " mm) by more than 4 r_max",
             num(b.end_m.value_or(L) * 1e3) + " mm");
    // Across the axis: the bar (ribs included) inside the specimen's box.
    b.position_m = r.vector(k + "position", Unit::length, D - 1, {-kBig, kBig});
    const double reach = 0.5 * b.diameter_m + b.rib_height_m;
    for (std::size_t a = 0, m = 0; a < D; ++a) {
      if (static_cast<int>(a) == b.axis) continue;
      const double c = b.position_m[m++];
      if (c - reach < 0.0 || c + reach > box[a])
        r.fail(k + "position", std::string("the bar, ribs included, inside the specimen (its axis ") + num(reach * 1e3) +
                                   " mm or more inside the box across " + static_cast<char>('x' + a) + ", 0 to " +
                                   num(box[a] * 1e3) + " mm)",
               num(c * 1e3) + " mm");
    }
    bars.push_back(b);
  }
  return bars;
}

}  // namespace

SpecimenScene read_specimen_scene(SceneReader& r) {
  SpecimenScene s;
  s.dimension = static_cast<int>(r.integer("dimension", 2, 3));
  s.seed = static_cast<std::uint64_t>(r.integer("seed", 0, INT64_MAX, 1));
  const std::size_t D = static_cast<std::size_t>(s.dimension);

  // Phases (materials) and the interface table (docs/model.md sections 2 and 4): either spelled out, or
  // the concrete preset.
  if (r.has("concrete")) {
    if (r.has("materials") || r.has("interfaces"))
      r.fail("concrete", "either [concrete] or [materials] with [interfaces], not both", "both");
    read_concrete(r, s);
  } else {
    read_interface_table(r, s);
  }
  read_contact_conventions(r, s);

  if (r.has("mesostructure.image")) {
    if (const auto kind = r.text_value("particles.source", {"generate", "csv", "yade", "lammps", "run"}); kind != "generate")
      r.fail("mesostructure.image", "particles.source = \"generate\" (imported spheres carry their own phases)", kind);
    if (s.interfaces.phase_index("aggregate") < 0)
      r.fail("mesostructure", "a phase named \"aggregate\" (use [concrete], or define it under [materials])", "none");
    s.image_mesostructure = read_image_mesostructure(r, s.dimension);
  }

  // Particles.
  auto& ps = s.particles;
  ps.kind = r.text_value("particles.source", {"generate", "csv", "yade", "lammps", "run"});
  if (ps.kind == "generate") {
    const std::string g = "particles.generate.";
    if (s.image_mesostructure) {
      // The packing fills the image; a size, if given, must agree with it to half a pixel.
      const auto& im = *s.image_mesostructure;
      const int n[3] = {im.image->nx, im.image->ny, im.image->nz};
      std::vector<double> extent;
      std::string text;
      for (std::size_t k = 0; k < D; ++k) {
        extent.push_back(n[k] * im.pixel_m);
        text += (k ? " x " : "") + num(extent[k] * 1e3);
      }
      text += " mm (" + std::to_string(n[0]) + " x " + std::to_string(n[1]) + (D == 3 ? " x " + std::to_string(n[2]) : "") +
              " pixels of " + num(im.pixel_m * 1e3) + " mm)";
      if (r.has(g + "size")) {
        ps.box_m = r.vector(g + "size", Unit::length, D, positive);
        for (std::size_t k = 0; k < D; ++k)
          if (std::abs(ps.box_m[k] - extent[k]) > 0.5 * im.pixel_m)
            r.fail(g + "size", "the image's extent " + text + ", or no size", "a size that differs (image size mismatch)");
      }
      ps.box_m = extent;
    } else {
      ps.box_m = r.vector(g + "size", Unit::length, D, positive);
    }
    ps.r_min_m = r.quantity(g + "r_min", Unit::length, positive);
    ps.r_max_m = r.quantity(g + "r_max", Unit::length, positive);
    if (ps.r_min_m > ps.r_max_m)
      r.fail(g + "r_max", "r_max >= r_min (" + std::to_string(ps.r_min_m) + " m)", std::to_string(ps.r_max_m) + " m");
    for (std::size_t k = 0; k < D; ++k)
      if (ps.box_m[k] < 4.0 * ps.r_max_m)
        r.fail(g + "size", "a box at least 4 r_max wide in every direction", "a side of " + std::to_string(ps.box_m[k]) + " m");
    ps.packing_fraction = r.quantity(g + "packing_fraction", Unit::none, {0.1, D == 2 ? 0.86 : 0.64}, 0.0);
    // The particle budget, before anything is generated.
    ps.estimated_spheres = estimated_spheres(s.dimension, ps.box_m, ps.r_min_m, ps.r_max_m, ps.packing_fraction);
    const std::int64_t budget = r.integer("particles.max_count", 1, INT32_MAX, std::min<std::int64_t>(
                                                                                   INT32_MAX, default_particle_budget(s.dimension)));
    if (ps.estimated_spheres > static_cast<double>(budget)) {
      std::ostringstream expected, found;
      expected.precision(3);
      found.precision(3);
      expected << "a specimen within the particle budget of " << static_cast<double>(budget)
               << " spheres (particles.max_count; the default is what 3/4 of this machine's "
               << physical_memory_bytes() / (1 << 30) << " GiB holds at " << bytes_per_sphere(s.dimension)
               << " bytes a sphere)";
      found << "about " << ps.estimated_spheres << " spheres (" << ps.estimated_spheres * bytes_per_sphere(s.dimension) / (1 << 30)
            << " GiB) in a box of " << num(ps.box_m[0]) << (D == 3 ? " x " + num(ps.box_m[1]) + " x " + num(ps.box_m[2]) : " x " + num(ps.box_m[1]))
            << " m with radii of " << num(ps.r_min_m) << " to " << num(ps.r_max_m) << " m";
      r.fail(g + "size", expected.str(), found.str());
    }
    // Outline: a box (2D: rectangle) or, in 3D, a cylinder whose diameter is the box across its axis.
    ps.shape.box_m = ps.box_m;
    const std::string shape = r.text_value(g + "shape", D == 2 ? std::vector<std::string>{"box", "disc", "half_disc", "dog_bone"}
                                                               : std::vector<std::string>{"box", "cylinder", "half_cylinder", "dog_bone"},
                                           std::string("box"));
    if (shape == "dog_bone") read_dog_bone(r, g, ps.shape);
    else
      for (const char* key : {"neck_width", "neck_length", "fillet_radius"})
        if (r.has(g + key)) r.fail(g + key, "shape = \"dog_bone\" (only a dog-bone has a neck)", "shape = \"" + shape + "\"");
    if (shape == "disc") {  // 2D: a cylinder along z, the disc of a Brazilian test
      ps.shape.kind = SpecimenShape::Kind::cylinder;
      ps.shape.axis = 2;
      if (std::abs(ps.box_m[0] - ps.box_m[1]) > 1e-9 * ps.box_m[0])
        r.fail(g + "size", "equal sizes (they are the disc's diameter)", num(ps.box_m[0] * 1e3) + " and " + num(ps.box_m[1] * 1e3) + " mm");
    }
    // A flattened Brazilian disc (ISRM: loading over an arc rather than at a point, which crushes).
    ps.shape.flat_half_angle_rad = 0.5 * r.quantity(g + "flats", Unit::angle_deg, {0.0, 30.0}, 0.0) * M_PI / 180.0;
    ps.shape.flat_axis = r.text_value(g + "flats_axis", D == 2 ? std::vector<std::string>{"x", "y"}
                                                               : std::vector<std::string>{"x", "y", "z"},
                                      std::string(D == 2 ? "y" : "z"))[0] - 'x';
    if (shape == "box" && ps.shape.flat_half_angle_rad > 0.0)
      r.fail(g + "flats", "flats only on a disc or a cylinder (shape = \"disc\" or \"cylinder\")", "a box");
    if (shape == "cylinder") {
      ps.shape.kind = SpecimenShape::Kind::cylinder;
      ps.shape.axis = r.text_value(g + "cylinder_axis", {"x", "y", "z"}, std::string("z"))[0] - 'x';
      const int a = (ps.shape.axis + 1) % 3, b = (ps.shape.axis + 2) % 3;
      if (std::abs(ps.box_m[a] - ps.box_m[b]) > 1e-9 * ps.box_m[a])
        r.fail(g + "size", "equal sizes across the cylinder's axis (they are its diameter)",
               num(ps.box_m[a] * 1e3) + " and " + num(ps.box_m[b] * 1e3) + " mm");
    }
    if (shape == "half_disc" || shape == "half_cylinder") {
      // The half disc of a semi-circular bend test: 2R across (the span axis), R high.
      ps.shape.kind = SpecimenShape::Kind::half_cylinder;
      ps.shape.axis = D == 2 ? 2 : r.text_value(g + "cylinder_axis", {"x", "y"}, std::string("y"))[0] - 'x';
      ps.shape.flat_on_top = r.text_value(g + "flat_face", {"bottom", "top"}, std::string("bottom")) == "top";
      const int span = ps.shape.span_axis(), h = ps.shape.height_axis();
      if (std::abs(ps.box_m[span] - 2.0 * ps.box_m[h]) > 1e-9 * ps.box_m[span])
        r.fail(g + "size", std::string("the ") + static_cast<char>('x' + span) + " size twice the " + static_cast<char>('x' + h) +
                               " size (the diameter and the radius of the " + ps.shape.name() + ")",
               num(ps.box_m[span] * 1e3) + " and " + num(ps.box_m[h] * 1e3) + " mm");
      if (ps.shape.flat_half_angle_rad > 0.0) r.fail(g + "flats", "no flats on a " + ps.shape.name(), "flats");
    } else if (r.has(g + "flat_face")) {
      r.fail(g + "flat_face", "shape = \"" + std::string(D == 2 ? "half_disc" : "half_cylinder") + "\" (only a half disc has a flat face)",
             "shape = \"" + shape + "\"");
    }
    if (ps.shape.flat_half_angle_rad > 0.0 && ps.shape.flat_axis == ps.shape.axis)
      r.fail(g + "flats_axis", "an axis across the disc (the flats are where the platens press)",
             std::string(1, static_cast<char>('x' + ps.shape.axis)) + ", the cylinder's own axis");
    ps.phase = r.text_value(g + "phase", {});
    if (s.interfaces.phase_index(ps.phase) < 0) r.fail(g + "phase", "a phase defined under [materials]", "\"" + ps.phase + "\"");
  } else {
    // An imported specimen: a sphere list, a YADE sphere text, a LAMMPS data file or an earlier run's
    // file (whose bonds come with them), and for the first two an optional bond list.
    const std::string k = "particles." + ps.kind + ".";
    ps.csv_path = r.path_value(k + "file");
    auto phases_named = [&](const std::string& key) {
      std::vector<std::uint8_t> out;
      for (const auto& name : r.string_list(key, SceneReader::kAnyLength)) out.push_back(phase_named(r, s, key, name));
      return out;
    };
    if (ps.kind == "yade") {
      if (r.has(k + "materials")) ps.phase_of_material = phases_named(k + "materials");
      if (r.has(k + "phase")) ps.import_phase = phase_named(r, s, k + "phase", r.text_value(k + "phase", {}));
      else if (s.interfaces.phases().size() > 1 && ps.phase_of_material.empty())
        r.fail(k + "phase", "the phase of the file's spheres (or particles.yade.materials, matId k -> phase)", "neither");
    }
    if (ps.kind == "lammps") {
      if (r.has(k + "atom_types")) ps.phase_of_material = phases_named(k + "atom_types");
      if (r.has(k + "bond_types"))
        for (const auto& name : r.string_list(k + "bond_types", SceneReader::kAnyLength)) {
          const int i = s.interfaces.interface_index(name);
          if (i < 0) r.fail(k + "bond_types", "names of interfaces of the scene's table", "\"" + name + "\"");
          ps.interface_of_bond_type.push_back(static_cast<std::uint8_t>(i));
        }
    }
    // A LAMMPS file may come without a Bonds section (bonds made by fix bond/create in the run):
    // its spheres then take the bonding rule (build_specimen refuses a rule beside listed bonds).
    ps.bonding_rule_given = r.has("particles.coordination") || r.has("particles.bond_range");
    const bool bonds_in_file = ps.kind == "run";
    if (!bonds_in_file && ps.kind != "lammps" && r.has(k + "bonds")) ps.bonds_csv_path = r.path_value(k + "bonds");
    if (!ps.bonds_csv_path.empty() || bonds_in_file)
      for (const char* rule : {"particles.coordination", "particles.bond_range"})
        if (r.has(rule))
          r.fail(rule, "no bonding rule with bonds read from a file (" + k + (bonds_in_file ? "file" : "bonds") + " gives them)",
                 std::string(rule) + " as well");
  }
  if (r.has("particles.coordination")) {
    ps.coordination = r.quantity("particles.coordination", Unit::none, {0.0, 20.0});
  } else {
    ps.bond_range = r.quantity("particles.bond_range", Unit::none, {0.0, 2.0}, 1.0);
  }
  if (r.has("mesostructure") && !s.image_mesostructure) {
    if (ps.kind != "generate")
      r.fail("mesostructure", "particles.source = \"generate\" (imported spheres carry their own phases)", "\"" + ps.kind + "\"");
    if (s.interfaces.phase_index("aggregate") < 0)
      r.fail("mesostructure", "a phase named \"aggregate\" (use [concrete], or define it under [materials])", "none");
    s.mesostructure = read_mesostructure(r, s);
  }
  // Clumps of an explicit table (imported spheres with clump ids): bonded like any spheres, or rigid.
  if (r.has("particles.clumps")) {
    if (s.concrete.given) r.fail("particles.clumps", "concrete.aggregates under [concrete]", "particles.clumps");
    s.interfaces.set_clumps_rigid(r.text_value("particles.clumps", {"bonded", "rigid"}) == "rigid");
  }
  if (r.has("reinforcement")) {
    if (ps.kind != "generate")
      r.fail("reinforcement", "particles.source = \"generate\" (imported spheres carry their own phases)", "\"" + ps.kind + "\"");
    if (s.particles.shape.kind != SpecimenShape::Kind::box)
      r.fail("reinforcement", "a box specimen (particles.generate.shape = \"box\")", s.particles.shape.name());
    s.reinforcement = read_reinforcement(r, s);
  }
  if (D == 2 && r.has("particles.depth")) ps.depth_m = r.quantity("particles.depth", Unit::length, positive);
  if (r.has("particles.notch")) {
    const std::string k = "particles.notch.";
    NotchSpec n;
    if (r.has(k + "depth") == r.has(k + "relative_depth"))
      r.fail(k + "depth", "one of particles.notch.depth (a length) and particles.notch.relative_depth (a / W)",
             r.has(k + "depth") ? "both" : "neither");
    if (r.has(k + "depth")) n.depth_m = r.quantity(k + "depth", Unit::length, positive);
    else n.relative_depth = r.quantity(k + "relative_depth", Unit::none, {0.0, 0.9, true});
    n.width_m = r.quantity(k + "width", Unit::length, {0.0, 1e3}, 0.0);
    n.offset_m = r.quantity(k + "offset", Unit::length, {-1e3, 1e3}, 0.0);
    // A half disc is notched from its flat face.
    const bool flat_top = ps.kind == "generate" && ps.shape.kind == SpecimenShape::Kind::half_cylinder && ps.shape.flat_on_top;
    n.from_top = r.text_value(k + "face", {"bottom", "top"}, std::string(flat_top ? "top" : "bottom")) == "top";
    s.notch = n;
  }

  return s;
}

}  // namespace kolsky
