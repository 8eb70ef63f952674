#include "lq/formats/param_stats_json.h"

namespace lq::formats {

namespace {

nlohmann::json handle_loop_list_json(const std::vector<HandleLoopFigures>& loops) {
  nlohmann::json list = nlohmann::json::array();
  for (const HandleLoopFigures& h : loops)
    list.push_back({{"length_over_s", h.length_over_s}, {"uv_length", h.uv_length}, {"faces", h.faces},
                    {"first_face", h.first_face}, {"rotation", h.rotation},
                    {"relaxed_translation", {h.relaxed_translation[0], h.relaxed_translation[1]}},
                    {"translation", {h.translation[0], h.translation[1]}},
                    {"centroid", {h.centroid[0], h.centroid[1], h.centroid[2]}}});
  return list;
}

}  // namespace

nlohmann::json param_stats_json(const ParamStats& st) {
  return {{"vertex_copies", st.vertex_copies}, {"seam_edges", st.seam_edges},
          {"cut_edges", st.cut_edges}, {"seam_chains", st.seam_chains},
          {"singularities", st.singularities}, {"integer_variables", st.integer_variables},
          {"constraints", st.constraints}, {"rounding_steps", st.rounding_steps},
          {"full_solves", st.full_solves}, {"energy", st.energy},
          {"relative_energy", st.relative_energy}, {"relaxed_energy", st.relaxed_energy},
          {"flipped", st.flipped}, {"flipped_intended", st.flipped_intended},
          {"flipped_other", st.flipped_other}, {"reversed_crosses", st.reversed_crosses},
          {"folds", st.folds}, {"folds_refused", st.folds_refused}, {"fold_faces_refused", st.fold_faces_refused},
          {"max_constraint_residual", st.max_constraint_residual}, {"uv_extent", st.uv_extent},
          {"stiffening_done", st.stiffening_done}, {"degenerate", st.degenerate},
          {"degenerate_faces", st.degenerate_faces}, {"pinned_variables", st.pinned_variables},
          {"nearby_cone_pairs", st.nearby_cone_pairs}, {"cones_on_one_point", st.cones_on_one_point},
          {"cone_rejections", st.cone_rejections}, {"cones_kept_apart", st.cones_kept_apart}, {"fold_rejections", st.fold_rejections},
          {"branch_vertices", st.branch_vertices}, {"branch_vertices_boundary", st.branch_vertices_boundary},
          {"branch_vertices_rounded", st.branch_vertices_rounded},
          {"winding_unjudged_vertices", st.winding_unjudged_vertices},
          {"repair_undone_for_branch_points", st.repair_undone_for_branch_points},
          {"handle_loops", st.handle_loops}, {"handle_loop_shortest_over_s", st.handle_loop_shortest_over_s},
          {"handle_loops_rotating", st.handle_loops_rotating}, {"handle_periods_moved", st.handle_periods_moved},
          {"handle_loop_list", handle_loop_list_json(st.handle_loop_list)},
          {"warnings", st.warnings},
          {"seconds_setup", st.seconds_setup}, {"seconds_solve", st.seconds_solve},
          {"seconds", st.seconds},
          {"repair_accepted", st.repair.accepted}, {"repair_bad_before", st.repair.bad_before},
          {"repair_bad_after", st.repair.bad_after},
          {"repair_flipped_other_before", st.repair.unintended_before},
          {"repair_flipped_other_after", st.repair.unintended_after},
          {"repair_rounds", st.repair.rounds}, {"repair_outer_iterations", st.repair.outer_iterations},
          {"repair_newton_iterations", st.repair.newton_iterations},
          {"repair_region_vertices", st.repair.region_vertices},
          {"repair_parts", st.repair.parts}, {"repair_parts_accepted", st.repair.parts_accepted},
          {"repair_parts_branch_rejected", st.repair.parts_branch_rejected}, {"repair_epsilon", st.repair.epsilon},
          {"repair_max_constraint_residual", st.repair.max_constraint_residual},
          {"repair_seconds", st.repair.seconds}};
}

}  // namespace lq::formats
