#include "rigid_clumps.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "block_reduce.hpp"
#include "clump_mass.hpp"

namespace kolsky {

namespace {

Eigen::Vector3d embed(const Eigen::Vector2d& v) { return {v.x(), v.y(), 0.0}; }
Eigen::Vector3d embed(const Eigen::Vector3d& v) { return v; }

// Rotation by the vector theta (axis theta/|theta|, angle |theta|) as a unit quaternion.
Eigen::Quaterniond exp_map(const Eigen::Vector3d& theta) {
  const double a = theta.norm();
  if (a < 1e-300) return Eigen::Quaterniond::Identity();
  const Eigen::Vector3d axis = theta / a;
  const double s = std::sin(0.5 * a);
  return Eigen::Quaterniond(std::cos(0.5 * a), s * axis.x(), s * axis.y(), s * axis.z());
}

Eigen::Vector2d rotate(double angle, const Eigen::Vector2d& b) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * b.x() - s * b.y(), s * b.x() + c * b.y()};
}

}  // namespace

template <int D>
void RigidClumps<D>::build(ParticleStore<D>& P, const std::vector<double>& density_of_phase) {
  // Bodies in order of clump id, members in slot order: a fixed summation order.
  std::map<std::int32_t, std::vector<std::int32_t>> by_clump;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.clump[i] >= 0) by_clump[P.clump[i]].push_back(static_cast<std::int32_t>(i));
  const std::size_t nb = by_clump.size();
  clump_id.clear();
  member_start.assign(1, 0);
  member_slot.clear();
  member_offset_body.clear();
  mass_kg.assign(nb, 0.0);
  inv_mass.assign(nb, 0.0);
  inertia.resize(nb);
  centre_m.assign(nb, Vec::Zero());
  velocity.assign(nb, Vec::Zero());
  force.assign(nb, Vec::Zero());
  torque.assign(nb, Dim<D>::zero_ang());
  orientation.resize(nb);
  angular_velocity.assign(nb, Dim<D>::zero_ang());
  angular_momentum_3d.assign(D == 3 ? nb : 0, Eigen::Vector3d::Zero());
  overlap_volume_m3.assign(nb, 0.0);
  std::size_t b = 0;
  for (const auto& [id, slots] : by_clump) {
    std::vector<Eigen::Vector3d> c;
    std::vector<double> r;
    const double rho = density_of_phase.at(P.phase[slots[0]]);
    for (auto s : slots) {
      if (density_of_phase.at(P.phase[s]) != rho) {
        std::ostringstream m;
        m << "rigid clump " << id << " mixes phases of different densities (particles " << P.id[slots[0]] << " and "
          << P.id[s] << "); a rigid clump has one density";
        throw std::invalid_argument(m.str());
      }
      c.push_back(embed(P.position[s]));
      r.push_back(P.radius[s]);
    }
    const auto mp = union_mass_properties(c, r, rho);
    clump_id.push_back(id);
    mass_kg[b] = mp.mass_kg;
    inv_mass[b] = 1.0 / mp.mass_kg;
    overlap_volume_m3[b] = mp.overlap_volume_m3;
    Vec centre;
    for (int k = 0; k < D; ++k) centre[k] = mp.centre_m[k];
    centre_m[b] = centre;
    Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity();
    if constexpr (D == 2) {
      inertia[b] = mp.inertia_kg_m2(2, 2);
      orientation[b] = 0.0;
    } else {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(mp.inertia_kg_m2);
      R0 = eig.eigenvectors();
      if (R0.determinant() < 0.0) R0.col(2) = -R0.col(2);
      inertia[b] = eig.eigenvalues();
      orientation[b] = Eigen::Quaterniond(R0).normalized();
    }
    // Momentum of the members becomes the body's (sphere masses; the union's mass is what moves on).
    Vec p = Vec::Zero();
    Eigen::Vector3d L = Eigen::Vector3d::Zero();
    double m_sum = 0.0;
    for (auto s : slots) {
      p += P.mass[s] * P.velocity[s];
      m_sum += P.mass[s];
    }
    const Vec v_c = p / m_sum;
    for (auto s : slots) {
      const Eigen::Vector3d arm = embed(Vec(P.position[s] - centre));
      L += P.mass[s] * arm.cross(embed(Vec(P.velocity[s] - v_c)));
      if constexpr (D == 2) L.z() += 0.4 * P.mass[s] * P.radius[s] * P.radius[s] * P.angular_velocity[s];
      else L += 0.4 * P.mass[s] * P.radius[s] * P.radius[s] * P.angular_velocity[s];
    }
    for (auto s : slots) {
      member_slot.push_back(s);
      const Eigen::Vector3d arm = embed(Vec(P.position[s] - centre));
      const Eigen::Vector3d body = R0.transpose() * arm;
      Vec ob;
      for (int k = 0; k < D; ++k) ob[k] = body[k];
      member_offset_body.push_back(ob);
      P.inv_mass[s] = 0.0;
      P.inv_inertia[s] = 0.0;
    }
    member_start.push_back(static_cast<std::int32_t>(member_slot.size()));
    velocity[b] = v_c;
    if constexpr (D == 2) {
      angular_velocity[b] = L.z() / inertia[b];
    } else {
      angular_momentum_3d[b] = L;
      angular_velocity[b] = world_angular_velocity(b, orientation[b], L);
    }
    place_members(b, P);
    ++b;
  }
}

template <int D>
typename RigidClumps<D>::Ang RigidClumps<D>::world_angular_velocity(std::size_t b, const Orientation& q,
                                                                    const Ang& L) const {
  if constexpr (D == 2) {
    (void)q;
    return L / inertia[b];
  } else {
    const Eigen::Matrix3d R = q.toRotationMatrix();
    return R * (R.transpose() * L).cwiseQuotient(inertia[b]);
  }
}

template <int D>
void RigidClumps<D>::place_members(std::size_t b, ParticleStore<D>& P) const {
  for (auto k = member_start[b]; k < member_start[b + 1]; ++k) {
    const auto s = member_slot[k];
    Vec arm;
    if constexpr (D == 2) arm = rotate(orientation[b], member_offset_body[k]);
    else arm = orientation[b] * member_offset_body[k];
    P.position[s] = centre_m[b] + arm;
    P.velocity[s] = velocity[b] + Dim<D>::cross(angular_velocity[b], arm);
    P.angular_velocity[s] = angular_velocity[b];
  }
}

template <int D>
void RigidClumps<D>::set_motion(std::size_t b, const Vec& v, const Ang& w, ParticleStore<D>& P) {
  velocity[b] = v;
  angular_velocity[b] = w;
  if constexpr (D == 3) {
    const Eigen::Matrix3d R = orientation[b].toRotationMatrix();
    angular_momentum_3d[b] = R * (inertia[b].cwiseProduct(R.transpose() * w));
  }
  place_members(b, P);
}

template <int D>
void RigidClumps<D>::collect_forces(const ParticleStore<D>& P) {
  const std::size_t nb = size();
#pragma omp parallel for schedule(dynamic, 8) if (member_count() > kParallelMin)
  for (std::size_t b = 0; b < nb; ++b) {
    Vec f = Vec::Zero();
    Ang t = Dim<D>::zero_ang();
    for (auto k = member_start[b]; k < member_start[b + 1]; ++k) {
      const auto s = member_slot[k];
      f += P.force[s];
      t += P.torque[s] + Dim<D>::cross(Vec(P.position[s] - centre_m[b]), P.force[s]);
    }
    force[b] = f;
    torque[b] = t;
  }
}

template <int D>
double RigidClumps<D>::damp(double alpha, double dt) {
  // As the sphere damping (simulation.cpp): each DOF's force loses alpha |F_k| against the sign of
  // its velocity estimated at the current time; the ledger takes the work at that velocity.
  auto damp_dof = [alpha, dt](double& f, double v_half, double h) {
    const double v_now = v_half + h * f;
    const double df = v_now != 0.0 ? -std::copysign(alpha * std::abs(f), v_now) : 0.0;
    f += df;
    return -df * (v_half + h * f) * dt;
  };
  return block_sum(size(), [&](std::size_t b0, std::size_t e) {
    double sum = 0.0;
    for (std::size_t b = b0; b < e; ++b) {
      const double h = 0.5 * dt * inv_mass[b];
      for (int k = 0; k < D; ++k) sum += damp_dof(force[b][k], velocity[b][k], h);
      if constexpr (D == 2) {
        sum += damp_dof(torque[b], angular_velocity[b], 0.5 * dt / inertia[b]);
      } else {
        // w(n) ~ I_w^-1 (L(n-1/2) + dt/2 T); the torque's share of it, per world axis, uses the
        // diagonal of I_w^-1 (exact for a spherical body, an estimate of the sign otherwise).
        const Eigen::Matrix3d R = orientation[b].toRotationMatrix();
        const Eigen::Matrix3d inv_I = R * inertia[b].cwiseInverse().asDiagonal() * R.transpose();
        const Eigen::Vector3d w_half = inv_I * angular_momentum_3d[b];
        for (int k = 0; k < 3; ++k) sum += damp_dof(torque[b][k], w_half[k], 0.5 * dt * inv_I(k, k));
      }
    }
    return sum;
  });
}

template <int D>
double RigidClumps<D>::integrate(double dt, ParticleStore<D>& P, const std::vector<Vec>& reference) {
  const std::size_t nb = size();
  double max_d2 = 0.0;
#pragma omp parallel for schedule(dynamic, 8) reduction(max : max_d2) if (member_count() > kParallelMin)
  for (std::size_t b = 0; b < nb; ++b) {
    velocity[b] += (dt * inv_mass[b]) * force[b];
    centre_m[b] += dt * velocity[b];
    if constexpr (D == 2) {
      angular_velocity[b] += dt * torque[b] / inertia[b];
      orientation[b] += dt * angular_velocity[b];
    } else {
      Eigen::Vector3d& L = angular_momentum_3d[b];
      const Eigen::Vector3d L_now = L + 0.5 * dt * torque[b];
      L += dt * torque[b];
      const Eigen::Quaterniond q_half =
          (exp_map(0.5 * dt * world_angular_velocity(b, orientation[b], L_now)) * orientation[b]).normalized();
      const Eigen::Vector3d w_half = world_angular_velocity(b, q_half, L);
      orientation[b] = (exp_map(dt * w_half) * orientation[b]).normalized();
      angular_velocity[b] = w_half;
    }
    place_members(b, P);
    for (auto k = member_start[b]; k < member_start[b + 1]; ++k) {
      const auto s = member_slot[k];
      max_d2 = std::max(max_d2, (P.position[s] - reference[s]).squaredNorm());
    }
  }
  return max_d2;
}

template <int D>
double RigidClumps<D>::kinetic_energy(double dt) const {
  return block_sum(size(), [&](std::size_t b0, std::size_t e) {
    double s = 0.0;
    for (std::size_t b = b0; b < e; ++b) {
      const Vec v_plus = velocity[b] + (dt * inv_mass[b]) * force[b];
      s += 0.5 * mass_kg[b] * velocity[b].dot(v_plus);
      if constexpr (D == 2) {
        s += 0.5 * inertia[b] * angular_velocity[b] * (angular_velocity[b] + dt * torque[b] / inertia[b]);
      } else {
        s += 0.5 * angular_velocity[b].dot(angular_momentum_3d[b] + dt * torque[b]);
      }
    }
    return s;
  });
}

template <int D>
typename RigidClumps<D>::Vec RigidClumps<D>::linear_momentum() const {
  Vec p = Vec::Zero();
  for (std::size_t b = 0; b < size(); ++b) p += mass_kg[b] * velocity[b];
  return p;
}

template <int D>
typename RigidClumps<D>::Ang RigidClumps<D>::angular_momentum_about_origin() const {
  Ang L = Dim<D>::zero_ang();
  for (std::size_t b = 0; b < size(); ++b) {
    L += Dim<D>::cross(centre_m[b], Vec(mass_kg[b] * velocity[b]));
    if constexpr (D == 2) L += inertia[b] * angular_velocity[b];
    else L += angular_momentum_3d[b];
  }
  return L;
}

template <int D>
double RigidClumps<D>::critical_dt(const std::vector<double>& kn_sum_of, const ParticleStore<D>& P,
                                   double k_floor_per_radius) const {
  double dt = INFINITY;
  for (std::size_t b = 0; b < size(); ++b) {
    double k = 0.0, k_arm2 = 0.0, r_max = 0.0, arm2_max = 0.0;
    for (auto m = member_start[b]; m < member_start[b + 1]; ++m) {
      const auto s = member_slot[m];
      const double arm2 = (P.position[s] - centre_m[b]).squaredNorm();
      k += kn_sum_of[s];
      k_arm2 += kn_sum_of[s] * arm2;
      r_max = std::max(r_max, P.radius[s]);
      arm2_max = std::max(arm2_max, arm2);
    }
    // A body that touches nothing gets one contact of its largest member at its farthest point, so
    // that its step still holds when it first touches (as for free spheres).
    const double k_floor = k_floor_per_radius * r_max;
    if (k < k_floor) {
      k = k_floor;
      k_arm2 = std::max(k_arm2, k_floor * arm2_max);
    }
    // A contact point k moves under F as 1/M + arm^2 / I per unit force: both terms add.
    double i_min;
    if constexpr (D == 2) i_min = inertia[b];
    else i_min = inertia[b].minCoeff();
    dt = std::min(dt, 1.0 / std::sqrt(k / mass_kg[b] + (i_min > 0.0 ? k_arm2 / i_min : 0.0)));
  }
  return dt;
}

template class RigidClumps<2>;
template class RigidClumps<3>;

}  // namespace kolsky
