#include "lq/formats/extract_stats_json.h"

namespace lq::formats {

nlohmann::json extract_stats_json(const ExtractStats& s) {
  nlohmann::json sizes = nlohmann::json::object();
  for (const auto& [n, c] : s.faces_by_size) sizes[std::to_string(n)] = c;
  nlohmann::json unclosed = nlohmann::json::array();
  for (const auto& p : s.unclosed_face_positions) unclosed.push_back({p.x(), p.y(), p.z()});
  nlohmann::json dropped = nlohmann::json::array();
  for (const auto& p : s.dropped_face_positions) dropped.push_back({p.x(), p.y(), p.z()});
  return {{"grid_points_on_vertices", s.grid_points_on_vertices},
          {"grid_points_on_edges", s.grid_points_on_edges},
          {"grid_points_in_faces", s.grid_points_in_faces},
          {"flipped_faces", s.flipped_faces},
          {"degenerate_faces", s.degenerate_faces},
          {"seam_edges", s.seam_edges},
          {"ambiguous_transitions", s.ambiguous_transitions},
          {"inconsistent_vertices", s.inconsistent_vertices},
          {"singular_vertices", s.singular_vertices},
          {"branch_vertices", s.branch_vertices},
          {"traced_half_edges", s.traced_half_edges},
          {"dead_end_traces", s.dead_end_traces},
          {"lost_grid_points", s.lost_grid_points},
          {"zero_length_edges", s.zero_length_edges},
          {"merged_grid_points", s.merged_grid_points},
          {"exact_copy_joins", s.exact_copy_joins},
          {"shared_arrival_joins", s.shared_arrival_joins},
          {"flat_face_joins", s.flat_face_joins},
          {"folded_copies", s.folded_copies},
          {"rejected_far_joins", s.rejected_far_joins},
          {"rejected_cone_joins", s.rejected_cone_joins},
          {"rejected_unflipped_joins", s.rejected_unflipped_joins},
          {"rejected_deep_joins", s.rejected_deep_joins},
          {"fold_rounds", s.fold_rounds},
          {"fold_merging_capped", s.fold_merging_capped},
          {"fold_merging_too_many", s.fold_merging_too_many},
          {"fold_merging_fell_back", s.fold_merging_fell_back},
          {"max_copy_distance_found", s.max_copy_distance_found},
          {"grid_unit", s.grid_unit},
          {"grid_unit_estimated", s.grid_unit_estimated},
          {"unmatched_half_edges", s.unmatched_half_edges},
          {"parallel_edges_joined", s.parallel_edges_joined},
          {"unified_orders_changed", s.unified_orders_changed},
          {"missing_face_cycles", s.missing_face_cycles},
          {"oversized_cycles", s.oversized_cycles},
          {"unclosed_faces", unclosed},
          {"boundary_loops", s.boundary_loops},
          {"degenerate_cycles", s.degenerate_cycles},
          {"spikes_removed", s.spikes_removed},
          {"spiked_hexagons_split", s.spiked_hexagons_split},
          {"cancelled_face_pairs", s.cancelled_face_pairs},
          {"non_manifold_faces_dropped", s.non_manifold_faces_dropped},
          {"dropped_faces", dropped},
          {"dissolved_valence_two", s.dissolved_valence_two},
          {"valence_two_vertices", s.valence_two_vertices},
          {"even_faces_split", s.even_faces_split},
          {"valence_six_plus_vertices", s.valence_six_plus_vertices},
          {"faces_by_size", sizes}};  // the time is the sidecar's stats.seconds
}

}  // namespace lq::formats
