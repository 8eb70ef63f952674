#include "lq/formats/normals_stats_json.h"

namespace lq::formats {

nlohmann::json read_report_json(const ReadReport& r) {
  return {{"format", r.format},
          {"polygons_triangulated", r.polygons_triangulated},
          {"faces_removed_degenerate", r.faces_removed_degenerate},
          {"unreferenced_vertices_dropped", r.unreferenced_vertices_dropped},
          {"duplicate_vertices", r.duplicate_vertices},
          {"duplicate_vertices_merged", r.duplicate_vertices_merged},
          {"coincident_vertices_merged", r.coincident_vertices_merged},
          {"zero_area_faces", r.zero_area_faces},
          {"faces_reoriented", r.faces_reoriented},
          {"vertices_added_by_repair", r.vertices_added_by_repair},
          {"single_precision", r.single_precision},
          {"file_vertices", r.file_vertices},
          {"file_faces", r.file_faces},
          {"triangles_from_polygons", r.triangles_from_polygons},
          {"fan_triangulated", r.fan_triangulated},
          {"non_manifold_edges", r.non_manifold_edges},
          {"non_manifold_vertices", r.non_manifold_vertices},
          {"inconsistent_edges", r.inconsistent_edges},
          {"boundary_edges", r.boundary_edges}};
}

nlohmann::json normals_stats_json(const InputMesh& in, double bbox_diagonal, const NormalFilterStats& r) {
  return {{"vertices", in.mesh.n_vertices()},
          {"faces", in.mesh.n_faces()},
          {"bbox_diagonal", bbox_diagonal},
          {"euler_characteristic", in.report.euler_characteristic},
          {"components", in.report.components},
          {"boundary_loops", in.report.boundary_loops},
          {"input_report", read_report_json(in.report)},
          {"flipped_faces", r.flipped_faces},
          {"mean_angle_deg", r.mean_angle_deg},
          {"max_angle_deg", r.max_angle_deg},
          {"mean_ball_faces", r.mean_ball_faces},
          {"mean_cluster_faces", r.mean_cluster_faces},
          {"exact_ball_faces", r.exact_ball_faces},
          {"degenerate_faces", r.degenerate_faces},
          {"fallback_faces", r.fallback_faces},
          {"threads_used", r.threads},
          {"seconds", r.seconds}};
}

}  // namespace lq::formats
