// The sphere list: any bytes as a CSV, read in 2D and in 3D against a table of two phases.
#include "engine/interface_table.hpp"
#include "fuzz_input.hpp"
#include "io/input_error.hpp"
#include "specimen/sphere_csv.hpp"

namespace {

kolsky::InterfaceTable two_phases() {
  kolsky::InterfaceTable t;
  const auto mortar = t.add_phase({"mortar", 2400.0});
  const auto aggregate = t.add_phase({"aggregate", 2600.0});
  kolsky::InterfaceParams p;
  p.name = "any";
  p.E_c_Pa = 1e10;
  const auto k = t.add_interface(p);
  t.set_rule(mortar, mortar, k);
  t.set_rule(mortar, aggregate, k);
  t.set_rule(aggregate, aggregate, k);
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const kolsky::InterfaceTable table = two_phases();
  const std::string path = kolsky::fuzz::as_file(data, size, "spheres.csv");
  try {
    kolsky::ParticleStore<2> p2;
    kolsky::read_sphere_csv<2>(path, table, p2);
  } catch (const kolsky::InputError&) {
  }
  try {
    kolsky::ParticleStore<3> p3;
    kolsky::read_sphere_csv<3>(path, table, p3);
  } catch (const kolsky::InputError&) {
  }
  return 0;
}
