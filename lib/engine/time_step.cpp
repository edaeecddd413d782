// The stable time step (docs/model.md section 3): dt = s min_i sqrt(m_i / k_i) over the current contacts.
#include "simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "contact_formulas.hpp"
#include "pair_stiffness.hpp"
#include "wall_shape.hpp"

namespace kolsky {

// ---------------------------------------------------------------------------------------------
// Time step (docs/model.md section 3)

template <int D>
void Simulation<D>::pair_stiffness_sums(std::vector<double>& kn_sum_of, std::vector<double>& ks_sum_of) const {
  // Summed in the order of a serial loop over the pairs (rows ascending), whatever the thread count.
  // A pair of force block b reaches blocks b and b + 1 only (force_blocks.hpp), and every pair of
  // block b comes before any of b + 1. So first each block adds its pairs' shares for the next
  // block's spheres, which start from zero; then each block adds the shares for its own spheres onto
  // what the block before left there. Split over ranks with rank-local rows, each rank runs its own
  // blocks: the shares of its last block for the next rank's first go up to it between the passes,
  // and the sums of each rank's spheres then go to every rank.
  const std::size_t n = particles.size();
  const auto& x = particles.position;
  const auto& r = particles.radius;
  kn_sum_of.assign(n, 0.0);
  ks_sum_of.assign(n, 0.0);
  auto stiffness = [&](std::int32_t p, std::size_t i, std::size_t j, double& kn, double& ks) {
    const double rs = r[i] + r[j];
    if (pairs.bond[p] < 0 && (x[j] - x[i]).squaredNorm() >= rs * rs) return false;  // not touching
    const auto& ip = pair_params(p);
    kn = pair_normal_stiffness(ip, r[i], r[j], rs);
    ks = pair_shear_stiffness(ip, kn, r[i], r[j]);
    return true;
  };
  const long first = pairs_local_ ? static_cast<long>(rank_blocks_.first) : 0;
  const long last = pairs_local_ ? static_cast<long>(rank_blocks_.last) : static_cast<long>(force_blocks_.count());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (long b = first; b < last; ++b)  // shares for the next block's spheres
    for (std::size_t i = force_blocks_.begin(b), end = force_blocks_.end(b); i < end; ++i)
      for (auto p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p) {
        const std::size_t j = pairs.j[p];
        double kn, ks;
        if (j < end || !stiffness(p, i, j, kn, ks)) continue;
        kn_sum_of[j] += kn;
        ks_sum_of[j] += ks;
      }
  if (pairs_local_) pass_cut_sums(kn_sum_of, ks_sum_of);
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (long b = first; b < last; ++b)  // shares for the block's own spheres
    for (std::size_t i = force_blocks_.begin(b), end = force_blocks_.end(b); i < end; ++i)
      for (auto p = pairs.row_start[i]; p < pairs.row_start[i + 1]; ++p) {
        const std::size_t j = pairs.j[p];
        double kn, ks;
        if (!stiffness(p, i, j, kn, ks)) continue;
        kn_sum_of[i] += kn;
        ks_sum_of[i] += ks;
        if (j < end) {
          kn_sum_of[j] += kn;
          ks_sum_of[j] += ks;
        }
      }
  if (pairs_local_) share_sphere_sums(kn_sum_of, ks_sum_of);
}

template <int D>
double Simulation<D>::critical_dt() const {
  // dt_i = sqrt(m_i / k_i), k_i the sum of the normal stiffnesses acting on i (bonds, touching
  // contacts, walls), and for rotation sqrt(I_i / sum K_s R^2) = sqrt(0.4 m_i / sum K_s). A particle
  // that touches nothing gets the stiffness of one contact with an equal sphere of the stiffest
  // interface, so that free particles still get a step that holds once they touch.
  const std::size_t n = particles.size();
  const auto& x = particles.position;
  const auto& r = particles.radius;
  double e_max = interfaces.max_modulus_Pa();
  for (const auto& w : walls) e_max = std::max(e_max, w.max_contact_modulus_Pa());
  for (const auto& own : bonds.own_params) e_max = std::max(e_max, own.E_c_Pa);  // their contacts after a break
  std::vector<double> kn_sum_of, ks_sum_of;
  pair_stiffness_sums(kn_sum_of, ks_sum_of);
  // Members of rigid clumps move with their body: the body's step replaces theirs.
  double dt_min = has_rigid_clumps() ? clumps.critical_dt(kn_sum_of, particles, e_max) : INFINITY;
  const double* im = particles.inv_mass.data();
#pragma omp parallel for reduction(min : dt_min) schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    if (im[i] == 0.0) continue;
    double kn_sum = kn_sum_of[i], ks_sum = ks_sum_of[i];
    for (const auto& w : walls)
      with_wall_shape(w, [&]<class Surface>() {
        Vec normal;
        if (Surface::distance(w, x[i], normal) < r[i] + w.bedding(i)) {
          const double kn = Surface::normal_stiffness(w, r[i], w.contact_modulus_Pa(particles.phase[i]));
          kn_sum += kn;
          ks_sum += contact::shear_stiffness(w.nu_c, kn);
        }
      });
    kn_sum = std::max(kn_sum, e_max * r[i]);  // K_n of eq. 3 for R_A = R_B = R: E_c R
    const double m = particles.mass[i];
    double dt_i = std::sqrt(m / kn_sum);
    if (needs_rotation_ && ks_sum > 0.0) dt_i = std::min(dt_i, std::sqrt(0.4 * m / ks_sum));
    dt_min = std::min(dt_min, dt_i);
  }
  return dt_min;
}

template <int D>
void Simulation<D>::choose_time_step() {
  const double limit = critical_dt();
  if (time_step.fixed_s) {
    dt_s = *time_step.fixed_s;
    if (time_step.enforce_limit && dt_s > limit) {
      std::ostringstream m;
      m << "fixed time step " << dt_s << " s is above the stability limit " << limit
        << " s (min sqrt(m/k) of the initial contact network)";
      throw std::invalid_argument(m.str());
    }
  } else {
    dt_s = time_step.safety_factor * limit;
  }
}

template void Simulation<2>::pair_stiffness_sums(std::vector<double>&, std::vector<double>&) const;
template double Simulation<2>::critical_dt() const;
template void Simulation<2>::choose_time_step();
template void Simulation<3>::pair_stiffness_sums(std::vector<double>&, std::vector<double>&) const;
template double Simulation<3>::critical_dt() const;
template void Simulation<3>::choose_time_step();

}  // namespace kolsky
