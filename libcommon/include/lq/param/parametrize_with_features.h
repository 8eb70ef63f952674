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
  int fold_retries = 0;                            //!< solves again after dropping chains at folds
  std::vector<std::string> warnings;               //!< one sentence per feature edge or chain dropped
};

//! \brief compute_parametrization with options.feature_edges as hard iso-line constraints, in
//! three steps: edges whose iso-lines conflict are dropped one by one with their reason; if the
//! solve still finds the constraints contradictory, it solves without features; while more than 1%
//! of the faces fold, the feature chains through the folds are dropped and the map solved again
//! (at most 3 times), keeping the map with fewer folds.
//! \throw SolverError if the solve fails without feature constraints. \throw Cancelled.
FeatureParametrization parametrize_with_features(const TriMesh& mesh, const CrossField& field,
                                                 const ParamOptions& options, const Progress& progress = {});

}  // namespace lq
