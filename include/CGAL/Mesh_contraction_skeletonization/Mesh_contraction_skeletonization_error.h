// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_ERROR_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_ERROR_H

#include <stdexcept>
#include <string>

namespace CGAL {

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Thrown by `Mesh_contraction_skeletonization` and `extract_mesh_contraction_skeleton()` for every
/// problem that the user's data can cause (open or non-manifold mesh, non-triangle faces, non-finite
/// coordinates, a failed factorization). `what()` names the problem in one line.
class Mesh_contraction_skeletonization_error : public std::runtime_error
{
public:
  /// Kinds of problem, so that a caller can react without parsing the message.
  enum Kind {
    EMPTY_MESH,           ///< no vertex or no face
    NOT_TRIANGLE_MESH,    ///< a face with more or fewer than three vertices
    OPEN_MESH,            ///< the mesh has boundary edges
    NON_MANIFOLD,         ///< a non-manifold vertex or edge, or inconsistent orientation
    NON_FINITE_POINT,     ///< a coordinate is NaN or infinite
    SOLVER_FAILURE,       ///< the sparse solver could not factor or solve the contraction system
    INVALID_PARAMETER,    ///< a parameter outside its documented range
    WRONG_STEP_ORDER,     ///< a step was called before the step it needs
    COORDINATE_OUT_OF_RANGE ///< a coordinate of magnitude above 1e150, or a mesh less than 1e-150
                            ///< across, where squared lengths overflow or underflow (rescale it)
  };

  /// Creates an error of kind `kind` with message `message`.
  Mesh_contraction_skeletonization_error(Kind kind, const std::string& message)
    : std::runtime_error(message), kind_(kind)
  {}

  /// The kind of problem.
  Kind kind() const { return kind_; }

private:
  Kind kind_;
};

} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_ERROR_H
