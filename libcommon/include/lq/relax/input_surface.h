#pragma once
//! \file input_surface.h
//! \brief The input triangle mesh as the relaxation queries it: closest points found once from
//! scratch (the AABB tree of SurfaceProjector), then, as a vertex moves, by walking across
//! adjacent faces from where it was. The walk keeps a vertex on its own sheet of the surface: a
//! thin part's other side, however close in space, is never reached unless it is connected
//! through faces nearer than the vertex's previous foot point.

#include <vector>

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"
#include "lq/metrics/surface_projector.h"

namespace lq::relax {

//! \brief The closest point of triangle (a, b, c) to x (its vertex, edge or interior region).
//! A degenerate triangle gives the closest point of its edges.
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c);

class InputSurface {
 public:
  //! \param[in] mesh the input triangle mesh; it must outlive this object.
  //! \throw InputError if the mesh has no face of positive area.
  explicit InputSurface(const TriMesh& mesh);

  //! \brief The closest point of the surface to `x` over all faces of positive area (ties: the
  //! tree's deterministic first). SurfacePoint::triangle is the face index.
  SurfacePoint closest(const Eigen::Vector3d& x) const;
  //! \brief Where a point that moved from `from` to x lies on its own sheet: from `from`'s face,
  //! step to the adjacent face nearest to x while it is nearer (a local minimum of the distance),
  //! then the closest point among the faces connected to that one through faces no farther from
  //! x. From scratch (closest()) when `from` has no face.
  SurfacePoint closest_near(const Eigen::Vector3d& x, const SurfacePoint& from) const;
  //! \brief Distance from `x` to the face of `p` alone (an upper bound of its distance to the surface).
  double distance_to_face(const Eigen::Vector3d& x, const SurfacePoint& p) const;
  //! \brief Unit normal of face f (zero for a face of zero area).
  const Eigen::Vector3d& normal(int f) const { return normal_[size_t(f)]; }

 private:
  Eigen::Vector3d closest_on_face(int f, const Eigen::Vector3d& x) const;
  double distance_to_any_face(int f, const Eigen::Vector3d& x) const;

  SurfaceProjector projector_;
  std::vector<Eigen::Vector3d> corner_;  // 3 per face
  std::vector<Eigen::Vector3d> normal_;
  std::vector<int> neighbour_;           // 3 per face: across edge i (corner i to i+1), -1 at a boundary
  std::vector<char> usable_;             // positive area
  double scale_ = 1;                     // bounding-box diagonal: the unit of the walk's absolute slack
};

}  // namespace lq::relax
