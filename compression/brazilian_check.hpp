#pragma once
// Is a Brazilian test a splitting test? Its formula f_t = 2 P / (pi D t) holds only if the disc splits
// along the loaded diameter, the crack starting near the centre where the tension is uniform
// (ASTM C496, ISRM); a disc that crushes under a platen first gives a contact failure instead (with
// stiff flat platens on a bonded packing it does: soft bearing strips, a lower platen E_c, avoid it).
// The check reads the bonds broken by the peak: at least half must lie in the band |u| < R/4 about
// the loaded diameter (u across it), and some in its central half |v| < R/2 (v along the load). Half,
// not all: the peak may come after the split, once the halves carry load again and crack near the
// platens (measured 67 % in the band on the shipped disc with 1.25 x stiffer mortar, 100 % at 1 x).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/bond_table.hpp"
#include "run/snapshot.hpp"

namespace kolsky {

struct SplitCheck {
  std::size_t broken = 0;     // bonds broken by the peak
  std::size_t in_band = 0;    // of them, within R/4 of the loaded diameter
  std::size_t in_centre = 0;  // of those, within R/2 of the centre along the load
  bool valid() const { return broken > 0 && in_band >= 0.5 * static_cast<double>(broken) && in_centre > 0; }
};

// `peak`: the state at the peak (positions 3 per particle, by particle id, and bond failures);
// `particle_id` maps the bonds' particle slots to ids; `centre_m` the disc's
// centre (3 components), R its radius; `load_axis` the platen axis, `across_axis` the in-plane axis
// normal to it (2D: the other one; 3D: neither the load nor the cylinder axis).
SplitCheck check_split(const Snapshot& peak, const BondTable& bonds, const std::vector<std::int32_t>& particle_id,
                       const std::vector<double>& centre_m, double R, int load_axis, int across_axis);

}  // namespace kolsky
