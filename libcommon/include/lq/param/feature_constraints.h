#pragma once
//! \file feature_constraints.h
//! \brief Which feature edges can be put on integer iso-lines together with the seams' integer
//! translations: a feature iso-line row that the constraint elimination cannot satisfy (it
//! contradicts the rows before it, or leaves an integer-only row without an integral pivot: two
//! feature lines meeting at a non-singular corner) drops only its own edge.

#include <string>
#include <utility>
#include <vector>

#include "lq/field/cross_field.h"
#include "lq/mesh/mesh_types.h"

namespace lq {

//! \brief One feature edge left off, with the reason.
struct DroppedFeatureEdge {
  int from = -1, to = -1;  //!< vertex pair, as given
  std::string reason;
  int chain = -1;          //!< feature_chains_at_folds: which chain (0 = the one touching most folds)
  int chain_folds = 0;     //!< feature_chains_at_folds: folded faces at the chain's vertices
};

//! \brief The feature edges (vertex pairs) whose iso-line constraints conflict, found by
//! eliminating the seamless constraints of lq/param/seamless_constraints.h with rejected rows
//! reported (lq/solver/constraint_elimination.h): the gauge, seam and boundary rows come first,
//! so a conflict is charged to the feature row that causes it. Dropping those edges and building the constraints
//! again can expose another conflict, so this repeats until the elimination passes (at most
//! 10 rounds; what is still left conflicting after that is reported too).
//! \param[in] feature_edges vertex pairs naming mesh edges (InputError otherwise).
//! \param[in] min_cosine, align_boundary as in ParamOptions.
//! \brief The feature edges (vertex pairs) of every feature chain that touches a folded face:
//! a chain is a maximal run of the given edges through vertices where exactly two of them meet
//! (junctions, corners and ends stop it), and it touches a fold when one of its vertices is a
//! corner of a face with folded[f]. The chains come in order of the folded faces at their
//! vertices, most first (ties: the longer chain first), numbered by `chain`. Integer iso-lines that the rounding can only satisfy by folding
//! whole patches are dropped chain by chain: a chain kept in part would leave its pieces free to
//! take different integer values, a step the map folds around too.
//! \param[in] folded #F, 1 where the map folds (lq/mesh/parametrization.h Parametrization::flipped).
//! \throw InputError for a pair that names no mesh edge.
std::vector<DroppedFeatureEdge> feature_chains_at_folds(const TriMesh& mesh,
                                                        const std::vector<std::pair<int, int>>& feature_edges,
                                                        const std::vector<char>& folded);

std::vector<DroppedFeatureEdge> conflicting_feature_edges(const TriMesh& mesh, const CrossField& field,
                                                          const std::vector<std::pair<int, int>>& feature_edges,
                                                          double min_cosine, bool align_boundary);

}  // namespace lq
