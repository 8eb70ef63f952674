#pragma once
//! \file repair_region.h
//! \brief The bookkeeping of the injectivity repair (repair_injectivity.h): signed (u,v) areas,
//! each face's target orientation, which faces miss it, and the region of vertices that move.

#include <vector>

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"
#include "lq/param/cut_mesh.h"
#include "lq/param/projected_cross.h"

namespace lq::repair {

//! Faces whose (u,v) area is at most this (grid units², a quad has 1) count as collapsed; the
//! same threshold as ParamStats' flip counts.
constexpr double kDegenerateArea = 1e-10;

//! \brief Twice the signed (u,v) area of every face of the map x over the cut mesh.
Eigen::VectorXd signed_uv_areas(const CutMesh& cut, const Eigen::VectorXd& x);

//! \brief The map x per corner: #F by 6, (u,v) of corner k of face f at columns 2k, 2k+1.
Eigen::MatrixXd corner_uv(const CutMesh& cut, const Eigen::VectorXd& x);

//! \brief 1 where the face must be flipped: a reversed projected cross that the map flipped.
std::vector<char> flip_targets(const ProjectedCross& cross, const Eigen::VectorXd& area);

//! \brief Is face f out of its target orientation?
inline bool is_bad(double area, char flip) { return (flip ? -area : area) <= kDegenerateArea; }

//! \brief Counts of a map: faces out of their target orientation, and unintended flips (negative
//! area, no reversed cross). Faces without a frame (no_frame: zero area in space, so no
//! orientation to reach) are never counted.
struct OrientationCounts {
  int bad = 0, unintended = 0;
};
OrientationCounts count_orientation(const ProjectedCross& cross, const std::vector<char>& flip,
                                    const std::vector<char>& no_frame, const Eigen::VectorXd& area);

//! \brief Vertices within `radius` of a vertex of a bad face, the distance measured along edges in
//! units of the target edge length (each edge's length over the mean S of its faces).
std::vector<char> region_around(const TriMesh& mesh, const Eigen::VectorXd& target_length,
                                const std::vector<char>& bad_face, double radius);

}  // namespace lq::repair
