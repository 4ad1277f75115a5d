// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The diagonal of a bounding box, without overflow or underflow: the input checks measure meshes
// at any finite scale (repair_triangle_mesh.h, internal/input_validation.h).

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_BOX_DIAGONAL_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_BOX_DIAGONAL_H

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Length of the diagonal of the box [low, high]. Half extents first ((high - low) overflows for
/// coordinates near the largest double), and the squares in units of the largest half extent (the
/// squares of a box 1e-160 across underflow to 0). 0 for an empty or a point box.
inline double box_diagonal(const std::array<double, 3>& low, const std::array<double, 3>& high)
{
  std::array<double, 3> half;
  for(std::size_t i = 0; i < 3; ++i)
    half[i] = 0.5 * high[i] - 0.5 * low[i];
  const double largest = (std::max)({half[0], half[1], half[2]});
  if(!(largest > 0.))
    return 0.;
  double sum = 0.;
  for(const double h : half)
    sum += (h / largest) * (h / largest);
  return 2. * largest * std::sqrt(sum);
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_BOX_DIAGONAL_H
