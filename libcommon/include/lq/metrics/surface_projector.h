#pragma once
//! \file surface_projector.h
//! \brief Closest points on the input triangle mesh (an AABB tree, CGAL inside the .cpp only):
//! what keeps a relaxed vertex on the input surface, and which input face an output point lies over.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"

namespace lq {

//! \brief A point of the input surface and the face it lies on.
struct SurfacePoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  //!< model units
  int face = -1;                                       //!< input face index
  int triangle = -1;                                   //!< the projector's own number of that face
};

//! \brief Exact closest-point queries on a triangle mesh. Zero-area faces are left out (they
//! have no plane); every other face can be returned.
class SurfaceProjector {
 public:
  //! \param[in] mesh the input triangle mesh; it must outlive the projector.
  //! \throw InputError if it has no face of positive area.
  explicit SurfaceProjector(const TriMesh& mesh);
  //! \brief The same over a triangle soup: triangle t has the corners corners[3t .. 3t+2], and
  //! SurfacePoint::face is t. \throw InputError if no triangle has positive area.
  explicit SurfaceProjector(const std::vector<Eigen::Vector3d>& corners);
  ~SurfaceProjector();
  SurfaceProjector(const SurfaceProjector&) = delete;
  SurfaceProjector& operator=(const SurfaceProjector&) = delete;

  //! \brief The closest point of the surface to `x` (ties: the tree's deterministic first).
  SurfacePoint closest(const Eigen::Vector3d& x) const;
  //! \brief The same, searched from `hint` (a surface point near x, e.g. where x was before a
  //! small move): the same answer, found faster.
  SurfacePoint closest(const Eigen::Vector3d& x, const SurfacePoint& hint) const;
  //! \brief Distance from `x` to the face of `p` alone: an upper bound of its distance to the
  //! surface, found without a search. Infinity when p has no face.
  double distance_to_face(const Eigen::Vector3d& x, const SurfacePoint& p) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace lq
