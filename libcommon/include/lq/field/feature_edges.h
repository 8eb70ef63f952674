#pragma once
//! \file feature_edges.h
//! \brief Sharp feature edges that the cross field aligns to (paper §4.3, lq-field --feature-angle
//! or a user list of edges).

#include <array>
#include <vector>

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"

namespace lq {

//! \brief Edges whose unsigned dihedral angle |beta_e| (lq/field/principal_curvature.h
//! dihedral_angles, input surface) exceeds feature_angle_deg. Boundary edges are not included.
//! \param[in] feature_angle_deg threshold in degrees, in [0, 180].
//! \return #E flags. \throw InputError for a threshold outside [0, 180].
std::vector<char> sharp_edges(const TriMesh& mesh, double feature_angle_deg);

//! \brief Flags for the edges named by vertex pairs (either order).
//! \param[in] pairs vertex index pairs, each naming an existing edge of the mesh.
//! \return #E flags.
//! \throw InputError naming the pairs (up to 10 of them, and how many in all) that are not edges
//!        of the mesh or name vertices out of range.
std::vector<char> edges_from_vertex_pairs(const TriMesh& mesh,
                                          const std::vector<std::array<int, 2>>& pairs);

//! \brief Figures of drop_feature_spurs.
struct FeatureSpurs {
  int spurs = 0;          //!< dangling branches dropped
  int edges_dropped = 0;  //!< their edges
  int trimmed = 0;        //!< of the spurs, those only cut back near the wedge (keep_distance)
  int wedges_left = 0;    //!< acute wedges between two branches that both end at junctions (kept)
};

//! \brief Drop the feature branches that no integer-grid map can follow: where two feature edges
//! meet at an interior vertex with a surface sector between them narrower than min_sector_deg, the
//! two branches would be iso-lines of one coordinate through one point, so the map must close the
//! wedge to 0 degrees (a fold) or open it to 90 (a cone the field does not have). Such a wedge is
//! what the dihedral test leaves where a crease fades out and the detected edges turn back along
//! a neighbouring crease. Of the two branches (the feature edges walked from the vertex through
//! vertices of feature degree 2), the shorter one that ends at a free end (feature degree 1) is
//! unflagged; a wedge between two branches ending at junctions is a corner of the part and stays.
//! Repeated until no droppable wedge is left. With keep_distance > 0 only the part of the branch
//! next to the wedge goes, up to its first vertex at least keep_distance from the other branch:
//! beyond that the two lines are a grid cell apart and the rest is an iso-line of its own (a crease
//! that fades out beside another keeps its long stretch); if the rest is shorter than
//! keep_distance, the whole branch goes.
//! \param[in,out] flags #E feature flags. \param[in] min_sector_deg degrees, in (0, 90].
//! \param[in] keep_distance model units, >= 0 (0: drop whole branches).
FeatureSpurs drop_feature_spurs(const TriMesh& mesh, std::vector<char>& flags, double min_sector_deg = 45.0,
                                double keep_distance = 0.0);

//! \brief Distance from every vertex to the nearest flagged edge along mesh edges (Dijkstra from the
//! flagged edges' vertices), model units; vertices farther than reach get +infinity.
//! \param[in] flags #E. \param[in] reach model units, >= 0.
Eigen::VectorXd distance_to_edges(const TriMesh& mesh, const std::vector<char>& flags, double reach);

}  // namespace lq
