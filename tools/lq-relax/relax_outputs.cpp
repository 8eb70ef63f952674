#include "relax_outputs.h"

#include <chrono>
#include <filesystem>

#include "lq/formats/atomic_file.h"
#include "lq/formats/edge_length_by_sizing_json.h"
#include "lq/formats/quality_json.h"
#include "lq/formats/sha256.h"
#include "lq/formats/stage_io.h"
#include "lq/formats/stage_properties.h"
#include "lq/formats/write_polygon_mesh.h"
#include "lq/metrics/edge_length_by_sizing.h"
#include "lq/metrics/surface_projector.h"

namespace lq::tools {
namespace {

nlohmann::json relaxation_json(const relax::RelaxStats& r) {
  return {{"surface_vertices", r.surface_vertices}, {"curve_vertices", r.curve_vertices},
          {"fixed_vertices", r.fixed_vertices},     {"watched_input_samples", r.watched_samples},
          {"watched_cells", r.watched_cells},
          {"shape_iterations", r.shape_iterations},
          {"shape_moves_taken_back", r.shape_taken_back}, {"newton_iterations", r.newton_iterations},
          {"polish_passes", r.polish_passes}, {"polish_moves", r.polish_moves}, {"sweeps", r.sweeps}, {"local_sweeps", r.local_sweeps},
          {"accepted_steps", r.accepted_steps},     {"rejected_steps", r.rejected_steps},
          {"max_displacement_over_s", r.max_displacement},
          {"folded_corners_before", r.folded_corners_before}, {"folded_corners_after", r.folded_corners_after},
          {"quads_below_0.2", r.low_quads}, {"quads_below_0.2_forced", r.low_quads_forced},
          {"converged", r.converged},               {"seconds", r.seconds}, {"setup_seconds", r.setup_seconds}, {"cpu_seconds", r.cpu_seconds},
          {"setup_cpu_seconds", r.setup_cpu_seconds}, {"shape_cpu_seconds", r.shape_cpu_seconds},
          {"newton_cpu_seconds", r.newton_cpu_seconds}};
}

nlohmann::json options_json(const relax::RelaxOptions& o) {
  return {{"max_sweeps", o.max_sweeps}, {"full_sweeps", o.full_sweeps}, {"over_relaxation", o.over_relaxation}, {"max_displacement", o.max_displacement},
          {"smoothing_displacement", o.smoothing_displacement},
          {"keep_jacobian", o.keep_jacobian}, {"size_weight", o.size_weight},
          {"smoothing_size_weight", o.smoothing_size_weight},
          {"aspect_weight", o.aspect_weight}, {"deviation_share", o.deviation_share},
          {"hausdorff_growth", o.hausdorff_growth},
          {"feature_angle_deg", o.feature_angle_deg}, {"reference_length", o.reference_length},
          {"shape_iterations", o.shape_iterations}, {"shape_damping", o.shape_damping},
          {"shape_size_weight", o.shape_size_weight}, {"newton_iterations", o.newton_iterations},
          {"jacobian_polish_passes", o.jacobian_polish_passes}, {"valence_targets", o.valence_targets},
          {"robust_angles", o.robust_angles}};
}

}  // namespace

RelaxQuality measure_quality(const RelaxInputs& in, const QuadMesh& relaxed) {
  const auto t0 = std::chrono::steady_clock::now();
  const SurfaceProjector input_tree(in.mesh.mesh);
  RelaxQuality q;
  q.before = quality_report(in.quads, in.mesh.mesh, in.s, input_tree);
  q.after = quality_report(relaxed, in.mesh.mesh, in.s, input_tree);
  q.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return q;
}

void write_relax_outputs(const std::string& output, const std::string& input, bool ascii, const RelaxInputs& in,
                         const QuadMesh& relaxed, const relax::RelaxOptions& options, const relax::RelaxStats& stats,
                         const RelaxQuality& quality, cli::ToolContext& ctx) {
  namespace fs = std::filesystem;
  const std::string ply_path = fs::path(output).replace_extension(".ply").string();
  const std::string json_path = fs::path(output).replace_extension(".json").string();
  const std::string ply = formats::polygon_ply_bytes(relaxed, formats::kRelaxSchema.text(), ascii);
  const std::string obj = formats::obj_bytes(relaxed, "lodquad lq-relax " + std::string(LQ_VERSION) + " from " + input);
  nlohmann::json params = in.parameters;
  params["relax"] = options_json(options);
  nlohmann::json side = formats::new_sidecar(formats::kRelaxSchema.text(), ctx.tool(), ctx.argv(), params);
  formats::add_input(side, input);
  formats::add_input(side, in.mesh_path);
  side["outputs"] = {{{"path", fs::path(output).filename().string()}, {"sha256", formats::sha256_hex(obj)}},
                     {{"path", fs::path(ply_path).filename().string()}, {"sha256", formats::sha256_hex(ply)}}};
  side["stats"] = formats::quality_json(quality.after, in.s, "quads sidecar");
  side["stats"]["before"] = formats::quality_json(quality.before, in.s, "quads sidecar");
  side["stats"]["relaxation"] = relaxation_json(stats);
  if (in.sizing.size()) {
    const EdgeLengthBySizing by_sizing = edge_length_by_sizing(relaxed, in.mesh.mesh, in.sizing);
    side["stats"]["edge_length_by_sizing"] = formats::edge_length_by_sizing_json(by_sizing);
    side["stats"]["edge_length_achieved_over_asked_mean"] = by_sizing.achieved_over_asked_mean;
  }
  side["stats"]["seconds"] = stats.seconds;
  side["stats"]["seconds_quality"] = quality.seconds;
  side["stats"]["warnings"] = ctx.warnings();
  side["warnings"] = ctx.warnings();
  formats::write_files_atomically({{json_path, side.dump(2) + "\n"}, {ply_path, ply}, {output, obj}});
}

}  // namespace lq::tools
