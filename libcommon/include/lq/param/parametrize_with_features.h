#pragma once
//! \file parametrize_with_features.h
//! \brief The parametrization with feature iso-lines (paper §5, MIQ constraints), keeping as many
//! of the given feature edges as give a usable map.

#include <string>
#include <utility>
#include <vector>

#include "lq/param/compute_parametrization.h"

namespace lq {

struct FeatureParametrization {
  Parametrization param;
  ParamStats stats;
  std::vector<std::pair<int, int>> feature_edges;  //!< the feature edges the map keeps
  int fold_retries = 0;                            //!< solves again without feature edges at folds (each candidate)
  bool fold_aware_tried = false;                   //!< the map folded, so it was solved again with fold-aware rounding
  bool rounded_fold_aware = false;                 //!< the map kept is the fold-aware one
  std::vector<std::string> warnings;               //!< one sentence per feature edge or chain dropped
};

//! \brief compute_parametrization with options.feature_edges as hard iso-line constraints, in
//! three steps: edges whose iso-lines conflict are dropped one by one with their reason; if the
//! solve still finds the constraints contradictory, it solves without features; while more than 1%
//! of the faces fold (at most 3 rounds), it solves again without (a) the edges at folds of the
//! feature chain at the most folded faces, (b) that whole chain, (c) every chain at a fold, each
//! set checked for conflicts as above, and keeps the map with the fewest folds (then the most
//! features), stopping when no candidate has fewer folds than the map it has. When the map still
//! has an unintended fold-over and options.fold_aware_rounding is off, all of that runs again with
//! fold-aware rounding, and the better map is kept (fewer unintended fold-overs, then more
//! features); without feature edges nothing changes.
//! \throw SolverError if the solve fails without feature constraints. \throw Cancelled.
FeatureParametrization parametrize_with_features(const TriMesh& mesh, const CrossField& field,
                                                 const ParamOptions& options, const Progress& progress = {});

}  // namespace lq
