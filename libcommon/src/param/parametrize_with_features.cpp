#include "lq/param/parametrize_with_features.h"

#include <algorithm>

#include "lq/param/feature_constraints.h"
#include "lq/util/errors.h"

namespace lq {
namespace {

void erase_edge(std::vector<std::pair<int, int>>& edges, const DroppedFeatureEdge& d) {
  edges.erase(std::remove_if(edges.begin(), edges.end(),
                             [&](const std::pair<int, int>& p) {
                               return (p.first == d.from && p.second == d.to) ||
                                      (p.first == d.to && p.second == d.from);
                             }),
              edges.end());
}

}  // namespace

FeatureParametrization parametrize_with_features(const TriMesh& mesh, const CrossField& field,
                                                 const ParamOptions& given, const Progress& progress) {
  FeatureParametrization out;
  ParamOptions options = given;
  for (const DroppedFeatureEdge& d :
       conflicting_feature_edges(mesh, field, options.feature_edges, options.min_cosine, options.align_boundary)) {
    out.warnings.push_back("feature edge (" + std::to_string(d.from) + "," + std::to_string(d.to) +
                           ") dropped: " + d.reason);
    erase_edge(options.feature_edges, d);
  }

  try {
    out.param = compute_parametrization(mesh, field, options, progress, &out.stats);
  } catch (const SolverError& e) {
    // Feature iso-line constraints can contradict the seams' integer translations (e.g. two
    // feature lines meeting at a non-singular corner); the map without them is still useful.
    if (options.feature_edges.empty()) throw;
    out.warnings.push_back(std::string("feature edges could not all be put on integer iso-lines (") + e.what() +
                           "); solved again without feature constraints");
    options.feature_edges.clear();
    out.stats = ParamStats();
    out.param = compute_parametrization(mesh, field, options, progress, &out.stats);
  }

  // A map that folds more than 1% of its faces around feature iso-lines is worth less than one
  // with fewer features: drop the chains through the folds and solve again, keep the better map.
  for (int round = 0; round < 3 && out.stats.flipped_other > 0.01 * double(mesh.n_faces()); ++round) {
    const std::vector<DroppedFeatureEdge> drop = feature_chains_at_folds(mesh, options.feature_edges, out.param.flipped);
    if (drop.empty()) break;
    ParamOptions trial = options;
    for (const DroppedFeatureEdge& d : drop)
      trial.feature_edges.erase(
          std::remove(trial.feature_edges.begin(), trial.feature_edges.end(), std::make_pair(d.from, d.to)),
          trial.feature_edges.end());
    ParamStats trial_stats;
    Parametrization trial_param;
    try {
      trial_param = compute_parametrization(mesh, field, trial, progress, &trial_stats);
    } catch (const SolverError&) {
      break;
    }
    ++out.fold_retries;
    if (trial_stats.flipped_other >= out.stats.flipped_other) break;
    out.warnings.push_back(std::to_string(drop.size()) + " feature edges dropped: their chains ran through " +
                           std::to_string(out.stats.flipped_other) + " folded faces (" + drop.front().reason + ")");
    options = std::move(trial);
    out.stats = std::move(trial_stats);
    out.param = std::move(trial_param);
  }
  out.feature_edges = std::move(options.feature_edges);
  return out;
}

}  // namespace lq
