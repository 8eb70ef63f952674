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

//! One solve with the features of `options`: the conflicting ones dropped first (with a warning
//! each), then, if the solve still finds the constraints contradictory, without any.
//! \throw SolverError if the solve fails without feature constraints.
FeatureParametrization solve_keeping_consistent_features(const TriMesh& mesh, const CrossField& field,
                                                         ParamOptions options, const Progress& progress) {
  FeatureParametrization out;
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
  out.feature_edges = std::move(options.feature_edges);
  return out;
}

//! 1 for the corners of the faces with folded[f].
std::vector<char> vertices_of_folded_faces(const TriMesh& mesh, const std::vector<char>& folded) {
  std::vector<char> out(mesh.n_vertices(), 0);
  for (auto f : mesh.faces())
    if (folded[f.idx()])
      for (auto v : mesh.fv_range(f)) out[v.idx()] = 1;
  return out;
}

//! The map with feature iso-lines: the consistent features, then the fold retries below.
FeatureParametrization features_without_fold_chains(const TriMesh& mesh, const CrossField& field,
                                                    const ParamOptions& given, const Progress& progress) {
  FeatureParametrization out = solve_keeping_consistent_features(mesh, field, given, progress);

  // A map that folds more than 1% of its faces around feature iso-lines is worth less than one
  // with fewer features: drop feature edges through the folds and solve again, keep the better
  // map. Three candidates a round, the best map wins (fewest unintended folds, then the most
  // features): the edges at folded faces of the chain at the most folds (one bad stretch, e.g.
  // a saddle vertex on a feature line, folds the map around it), that whole chain (its pieces
  // left could take different integer values, a step the map folds around too), and every chain
  // at a fold (folds spread over many chains). The smaller sets go through the same consistency
  // check: leaving out some iso-lines can leave another one's row without an integral pivot.
  for (int round = 0; round < 3 && out.stats.flipped_other > 0.01 * double(mesh.n_faces()); ++round) {
    const std::vector<DroppedFeatureEdge> at_folds = feature_chains_at_folds(mesh, out.feature_edges, out.param.flipped);
    if (at_folds.empty()) break;
    const std::vector<char> folded_vertex = vertices_of_folded_faces(mesh, out.param.flipped);
    std::vector<std::vector<DroppedFeatureEdge>> candidates(3);
    for (const DroppedFeatureEdge& d : at_folds) {
      if (d.chain != 0) continue;
      if (folded_vertex[d.from] || folded_vertex[d.to]) candidates[0].push_back(d);
      candidates[1].push_back(d);
    }
    candidates[2] = at_folds;
    FeatureParametrization best;
    bool improved = false;
    for (size_t k = 0; k < candidates.size(); ++k) {
      if (candidates[k].empty() || (k > 0 && candidates[k].size() == candidates[k - 1].size())) continue;
      ParamOptions trial_options = given;
      trial_options.feature_edges = out.feature_edges;
      for (const DroppedFeatureEdge& d : candidates[k]) erase_edge(trial_options.feature_edges, d);
      FeatureParametrization trial;
      try {
        trial = solve_keeping_consistent_features(mesh, field, trial_options, progress);
      } catch (const SolverError&) {
        continue;
      }
      ++out.fold_retries;
      const FeatureParametrization& bar = improved ? best : out;
      if (trial.stats.flipped_other > bar.stats.flipped_other ||
          (trial.stats.flipped_other == bar.stats.flipped_other &&
           (!improved || trial.feature_edges.size() <= best.feature_edges.size())))
        continue;
      trial.warnings.insert(trial.warnings.begin(),
                            std::to_string(candidates[k].size()) + " feature edges dropped: they ran through " +
                                std::to_string(out.stats.flipped_other) + " folded faces (" +
                                candidates[k].front().reason + ")");
      best = std::move(trial);
      improved = true;
    }
    if (!improved) break;
    out.warnings.insert(out.warnings.end(), best.warnings.begin(), best.warnings.end());
    out.param = std::move(best.param);
    out.stats = std::move(best.stats);
    out.feature_edges = std::move(best.feature_edges);
  }
  return out;
}

//! True when map a is better than b: fewer unintended fold-overs, then more feature edges kept.
bool better_map(const FeatureParametrization& a, const FeatureParametrization& b) {
  if (a.stats.flipped_other != b.stats.flipped_other) return a.stats.flipped_other < b.stats.flipped_other;
  return a.feature_edges.size() > b.feature_edges.size();
}

}  // namespace

FeatureParametrization parametrize_with_features(const TriMesh& mesh, const CrossField& field,
                                                 const ParamOptions& given, const Progress& progress) {
  FeatureParametrization out = features_without_fold_chains(mesh, field, given, progress);
  // Feature iso-lines are integer constraints the plain greedy rounding meets blindly: it rounds a
  // seam's translation by its relaxed value and leaves the features' strip between two iso-lines to
  // fold where the cheapest integer does not fit it. Where the map folds, rounding again judged by
  // the folds it makes (fold-aware rounding) often gives a fold-free map with every feature; the
  // better of the two maps is kept. Without features plain rounding stays the rule (the default
  // output does not change).
  if (given.feature_edges.empty() || given.fold_aware_rounding || out.stats.flipped_other == 0) return out;
  ParamOptions fold_aware = given;
  fold_aware.fold_aware_rounding = true;
  FeatureParametrization second;
  try {
    second = features_without_fold_chains(mesh, field, fold_aware, progress);
  } catch (const SolverError&) {
    return out;
  }
  second.fold_retries += out.fold_retries;
  second.rounded_fold_aware = true;
  if (!better_map(second, out)) {
    out.fold_retries = second.fold_retries;
    out.fold_aware_tried = true;
    return out;
  }
  second.fold_aware_tried = true;
  second.warnings.insert(second.warnings.begin(),
                         "plain rounding left " + std::to_string(out.stats.flipped_other) +
                             " unintended fold-overs with the feature iso-lines; fold-aware rounding left " +
                             std::to_string(second.stats.flipped_other) + ", kept");
  return second;
}

}  // namespace lq
