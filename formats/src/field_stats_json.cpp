#include "lq/formats/field_stats_json.h"

#include <string>

namespace lq::formats {

nlohmann::json field_stats_json(const FieldStats& st) {
  nlohmann::json by_index = nlohmann::json::object();
  for (const auto& [q, n] : st.singularities_by_quarters) by_index[std::to_string(q / 4.0)] = n;
  nlohmann::json pairs = nlohmann::json::array();
  int forced = 0;
  for (const ClosePair& p : st.close_pairs) {
    forced += p.forced ? 1 : 0;
    pairs.push_back({{"vertices", {p.a, p.b}}, {"distance", p.distance}, {"index_sum", p.quarters / 4.0},
                     {"cluster_index_sum", p.cluster_quarters / 4.0}, {"cluster_cones", p.cluster_cones},
                     {"curvature_quarter_turns", p.curvature_quarters}, {"forced", p.forced}});
  }
  return {{"vertices", st.vertices}, {"edges", st.edges}, {"faces", st.faces},
          {"boundary_loops", st.boundary_loops}, {"euler_characteristic", st.euler_characteristic},
          {"singularity_count", st.singularities}, {"singularities_by_index", by_index},
          {"boundary_singularities", st.boundary_singularities},
          {"boundary_corners", st.boundary_corners},
          {"index_sum", st.index_sum_quarters / 4.0},
          {"effective_euler_characteristic", st.effective_euler_characteristic},
          {"worst_index_deviation", st.worst_index_deviation},
          {"constrained_faces", st.constrained_faces}, {"boundary_faces", st.boundary_faces},
          {"feature_faces", st.feature_faces}, {"curvature_faces", st.curvature_faces},
          {"curvature_faces_yielded", st.curvature_yielded},
          {"curvature_faces_small_patch", st.curvature_small_patch},
          {"feature_edges", st.feature_edges},
          {"feature_spurs_dropped", st.feature_spurs}, {"feature_spur_edges_dropped", st.feature_spur_edges},
          {"feature_wedges_left", st.feature_wedges_left}, {"feature_spurs_trimmed", st.feature_spurs_trimmed}, {"integer_variables", st.integer_variables},
          {"fixed_jumps", st.fixed_jumps}, {"rounding_steps", st.rounding_steps},
          {"rounding_full_solves", st.rounding_full_solves},
          {"solver_iterations", st.solver_iterations}, {"energy", st.energy},
          {"max_deviation_rad", st.max_deviation}, {"seconds_setup", st.seconds_setup},
          {"seconds_alignment", st.seconds_alignment}, {"seconds_solve", st.seconds_solve},
          {"seconds_index", st.seconds_index}, {"seconds", st.seconds},
          {"cone_spacing_model_units", st.spacing}, {"cone_pairs_found", st.cone_pairs_found},
          {"cones_cancelled", st.cones_cancelled}, {"cones_moved", st.cones_moved},
          {"cones_moved_unforced", st.cones_moved_unforced},
          {"nearest_cone_min", st.nearest_cone_min}, {"nearest_cone_median", st.nearest_cone_median},
          {"cones_below_spacing", st.cones_below_spacing}, {"cone_distance_unit", st.unit},
          {"close_cone_pairs", pairs}, {"close_cone_pairs_forced", forced},
          {"cones_below_spacing_unforced", st.cones_below_spacing_unforced}};
}

nlohmann::json singularities_json(const TriMesh& mesh, const CrossField& field) {
  nlohmann::json out = nlohmann::json::array();
  for (const Singularity& s : field.singularities) {
    const auto p = mesh.point(VertexHandle(s.vertex));
    out.push_back({{"vertex", s.vertex}, {"index", s.quarters / 4.0}, {"position", {p[0], p[1], p[2]}}});
  }
  return out;
}

}  // namespace lq::formats
