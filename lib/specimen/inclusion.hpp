#pragma once
// Inclusions of the mesostructure: aggregates and macropores, each a convex shape placed in the
// specimen. Shapes: ellipse/ellipsoid (a circle or sphere at aspect ratio 1) and random convex
// polygon/polyhedron, the intersection of `faces` planes tangent to an ellipsoid at stratified random
// points (fewer faces: more angular), clipped by the box 1.5x the ellipsoid's axes so that it is
// bounded. Every shape is scaled to its equivalent diameter d: the area (2D) or volume (3D) of a
// circle or sphere of diameter d (grading.hpp).
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "engine/dimension.hpp"

namespace kolsky {

enum class InclusionShape : std::uint8_t { ellipsoid, polytope };

template <int D>
struct Inclusion {
  using Vec = typename Dim<D>::Vec;
  using Mat = Eigen::Matrix<double, D, D>;

  InclusionShape shape = InclusionShape::ellipsoid;
  Vec centre = Vec::Zero();
  Mat rotation = Mat::Identity();  // local -> world; columns are the local axes
  Vec semi_axes = Vec::Ones();     // ellipsoid, and the polytope's construction ellipsoid
  std::vector<Vec> face_normals;   // polytope: unit normals in the local frame
  std::vector<double> face_offsets;
  double bounding_radius_m = 0.0;  // from the centre: no point of the shape is farther
  double diameter_m = 0.0;         // equivalent diameter

  // Whether x lies in the shape grown by `grow_m`: a superset of every point within grow_m of the
  // shape (polytope: each face moved out by grow_m; ellipsoid: scaled, see below).
  bool contains(const Vec& x, double grow_m = 0.0) const {
    const Vec local = rotation.transpose() * (x - centre);
    if (shape == InclusionShape::ellipsoid) {
      // Grown about the centre by 1 + g / b (b the shortest semi-axis): for a convex set K holding
      // the ball of radius b, (1 + g/b) K = K + (g/b) K contains K + g B. Moving each axis out by g
      // instead would miss points of the offset of an elongated ellipse.
      const double scale = 1.0 + grow_m / semi_axes.minCoeff();
      double s = 0.0;
      for (int k = 0; k < D; ++k) {
        const double q = local[k] / (semi_axes[k] * scale);
        s += q * q;
      }
      return s <= 1.0;
    }
    for (std::size_t f = 0; f < face_normals.size(); ++f)
      if (face_normals[f].dot(local) > face_offsets[f] + grow_m) return false;
    return true;
  }
};

struct InclusionShapeSpec {
  InclusionShape shape = InclusionShape::ellipsoid;
  double aspect_min = 1.0, aspect_max = 1.0;  // longest / shortest axis, drawn uniformly
  int faces_min = 6, faces_max = 10;          // polytope only
};

// A shape of equivalent diameter d at `centre`, with random orientation, aspect ratio and faces.
template <int D>
Inclusion<D> make_inclusion(const InclusionShapeSpec& spec, double d_m, const typename Dim<D>::Vec& centre,
                            std::mt19937_64& rng);

// Area (2D) or volume (3D) of the shape, by counting points of a regular grid over its bounding
// box (resolution `per_side` points per side).
template <int D>
double inclusion_measure(const Inclusion<D>& inc, int per_side);

}  // namespace kolsky
