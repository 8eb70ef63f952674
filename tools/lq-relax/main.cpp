// lq-relax: element quality by relaxation on the input surface (issue 13). Reads
// NAME.quads.obj/.ply and its sidecar, writes NAME.relaxed.obj, NAME.relaxed.ply and
// NAME.relaxed.json (schema lq.relax/1): the same faces, vertices moved.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli/run_tool.h"
#include "lq/formats/atomic_file.h"
#include "lq/formats/edge_length_by_sizing_json.h"
#include "lq/formats/quality_json.h"
#include "lq/formats/sha256.h"
#include "lq/formats/stage_io.h"
#include "lq/formats/write_polygon_mesh.h"
#include "lq/metrics/edge_length_by_sizing.h"
#include "lq/metrics/quality_report.h"
#include "lq/metrics/surface_projector.h"
#include "lq/relax/relax_quads.h"
#include "lq/util/errors.h"
#include "relax_inputs.h"

namespace {

nlohmann::json relaxation_json(const lq::relax::RelaxStats& r) {
  return {{"surface_vertices", r.surface_vertices}, {"curve_vertices", r.curve_vertices},
          {"fixed_vertices", r.fixed_vertices},     {"watched_input_samples", r.watched_samples},
          {"watched_cells", r.watched_cells},
          {"shape_iterations", r.shape_iterations},
          {"shape_moves_taken_back", r.shape_taken_back}, {"sweeps", r.sweeps},
          {"accepted_steps", r.accepted_steps},     {"rejected_steps", r.rejected_steps},
          {"max_displacement_over_s", r.max_displacement},
          {"folded_corners_before", r.folded_corners_before}, {"folded_corners_after", r.folded_corners_after},
          {"quads_below_0.2", r.low_quads}, {"quads_below_0.2_forced", r.low_quads_forced},
          {"converged", r.converged},               {"seconds", r.seconds}, {"setup_seconds", r.setup_seconds}, {"cpu_seconds", r.cpu_seconds},
          {"setup_cpu_seconds", r.setup_cpu_seconds}, {"shape_cpu_seconds", r.shape_cpu_seconds}};
}

nlohmann::json options_json(const lq::relax::RelaxOptions& o) {
  return {{"max_sweeps", o.max_sweeps}, {"max_displacement", o.max_displacement},
          {"smoothing_displacement", o.smoothing_displacement},
          {"keep_jacobian", o.keep_jacobian}, {"size_weight", o.size_weight},
          {"smoothing_size_weight", o.smoothing_size_weight},
          {"aspect_weight", o.aspect_weight}, {"deviation_share", o.deviation_share},
          {"hausdorff_growth", o.hausdorff_growth},
          {"feature_angle_deg", o.feature_angle_deg}, {"reference_length", o.reference_length},
          {"shape_iterations", o.shape_iterations}, {"shape_damping", o.shape_damping},
          {"shape_size_weight", o.shape_size_weight}};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-relax", {argv, argv + argc});
  CLI::App app{"Relax a quad mesh on its input surface for element quality: every vertex moves tangentially "
               "(feature and boundary vertices along their curves, corners stay), the faces stay exactly as they "
               "are, folded quads are untangled first, and no quad ends worse than it started in the scaled "
               "Jacobian. Reads NAME.quads.obj or .ply with its sidecar NAME.quads.json (lq.quads/1: s, the "
               "feature angle, the input mesh through the stage sidecars); writes OUT (.relaxed.obj), the same "
               "mesh as .relaxed.ply and the quality figures before and after in the .json sidecar (lq.relax/1). "
               "Non-quad faces are kept and their vertices do not move."};
  std::string input, output, mesh_override;
  bool ascii = false;
  double feature_angle = -1;
  relax::RelaxOptions options;
  app.add_option("input", input, "Quad mesh NAME.quads.obj or NAME.quads.ply (from lq-extract), with NAME.quads.json")
      ->required();
  app.add_option("-o,--output", output, "Output NAME.relaxed.obj (the .ply and .json are written beside it)")->required();
  app.add_option("--input", mesh_override,
                 "The input triangle mesh (default: the one the sidecars record, through NAME.param/field/normals.json)");
  app.add_option("--max-displacement", options.max_displacement,
                 "Largest distance of a vertex from its original position, as a fraction of s; never exceeded")
      ->capture_default_str();
  app.add_option("--smoothing-displacement", options.smoothing_displacement,
                 "The same bound, as a fraction of s, for vertices whose corners are all valid (shape improvement, "
                 "not untangling); the smaller of the two applies")
      ->capture_default_str();
  app.add_option("--shape-iterations", options.shape_iterations,
                 "Local/global shape iterations before the sweeps: every quad's best-fitting square, then one sparse "
                 "least-squares placement of all vertices (0: sweeps only)")
      ->capture_default_str();
  app.add_option("--shape-damping", options.shape_damping,
                 "Damping of the shape iterations' global step (> 0, dimensionless): larger takes shorter steps")
      ->capture_default_str();
  app.add_option("--shape-size-weight", options.shape_size_weight,
                 "Share of the target squares' side that is s (or the sizing field) rather than the quad's own "
                 "fitted side, in [0, 1]")
      ->capture_default_str();
  app.add_option("--max-sweeps", options.max_sweeps, "Bound on the sweeps over all vertices (0: copy the input)")
      ->capture_default_str();
  app.add_option("--keep-jacobian", options.keep_jacobian,
                 "A quad's scaled Jacobian may fall to min(its input value, this), never below (dimensionless, in [-1, 1])")
      ->capture_default_str();
  app.add_option("--size-weight", options.size_weight,
                 "Weight of the size term (edges of length s) against the shape term (right angles) while untangling, >= 0")
      ->capture_default_str();
  app.add_option("--smoothing-size-weight", options.smoothing_size_weight,
                 "The same weight for vertices whose corners are all valid (shape improvement, not untangling), >= 0")
      ->capture_default_str();
  app.add_option("--aspect-weight", options.aspect_weight,
                 "Share of the shape term that also asks for equal edges at each corner, in [0, 1]")
      ->capture_default_str();
  app.add_option("--deviation-share", options.deviation_share,
                 "A quad's centre may get as far from the input surface as it was, or this fraction of the largest "
                 "such distance over all input quads (dimensionless, >= 0)")
      ->capture_default_str();
  app.add_option("--hausdorff-growth", options.hausdorff_growth,
                 "The distance from the input's vertices and face centroids to the quads may grow to (1 + this) times "
                 "the raw extraction's largest, never farther (dimensionless, >= 0)")
      ->capture_default_str();
  app.add_option("--feature-angle", feature_angle,
                 "Input edges with a dihedral angle above this (degrees) are feature curves that vertices slide along; "
                 "180: none (default: lq-field's --feature-angle from the sidecar, else 40)");
  app.add_option("--reference-length", options.reference_length,
                 "Edge length the energy aims at, model units (default 0: s from the sidecar)")
      ->capture_default_str();
  app.add_flag("--ascii", ascii, "Write the .ply as ASCII instead of binary little-endian");
  cli::add_common_flags(app, ctx);

  return cli::run_tool(app, argc, argv, ctx, [&] {
    namespace fs = std::filesystem;
    // Warnings go to stderr even with -q (and to stats.warnings).
    auto warn = [&](const std::string& m) {
      ctx.warn(m);
      if (ctx.quiet) std::cerr << ctx.tool() << ": warning: " << m << "\n";
    };
    if (fs::path(output).extension() != ".obj") throw InputError("--output must end in .obj (e.g. NAME.relaxed.obj)");
    if (feature_angle != -1 && !(feature_angle > 0 && feature_angle <= 180))
      throw InputError("--feature-angle must be in (0, 180]");
    const std::string ply_path = fs::path(output).replace_extension(".ply").string();
    const std::string json_path = fs::path(output).replace_extension(".json").string();
    formats::check_writable(output);

    ctx.info("reading " + input);
    tools::RelaxInputs in = tools::read_relax_inputs(input, mesh_override, ctx.current_file);
    for (const auto& w : in.warnings) warn(w);
    options.feature_angle_deg = feature_angle != -1 ? feature_angle : in.feature_angle_deg;
    relax::RelaxStats rs;
    const QuadMesh relaxed = relax::relax_quads(in.quads, in.mesh.mesh, in.s, options, ctx.progress(), &rs, in.sizing);

    const auto t0 = std::chrono::steady_clock::now();
    ctx.info("quality figures");
    const SurfaceProjector input_tree(in.mesh.mesh);  // one tree for both reports
    const QualityReport before = quality_report(in.quads, in.mesh.mesh, in.s, input_tree);
    const QualityReport after = quality_report(relaxed, in.mesh.mesh, in.s, input_tree);
    const double quality_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (after.other_faces > 0)
      warn(std::to_string(after.other_faces) + " faces are not quads: they are kept and their vertices did not move");
    if (after.inverted_quads > 0)
      warn(std::to_string(after.inverted_quads) + " quads are still inverted (scaled Jacobian <= 0) after relaxation");

    const std::string ply = formats::polygon_ply_bytes(relaxed, "lq.relax/1", ascii);
    const std::string obj = formats::obj_bytes(relaxed, "lodquad lq-relax " + std::string(LQ_VERSION) + " from " + input);
    nlohmann::json params = in.parameters;
    params["relax"] = options_json(options);
    nlohmann::json side = formats::new_sidecar("lq.relax/1", ctx.tool(), ctx.argv(), params);
    formats::add_input(side, input);
    formats::add_input(side, in.mesh_path);
    side["outputs"] = {{{"path", fs::path(output).filename().string()}, {"sha256", formats::sha256_hex(obj)}},
                       {{"path", fs::path(ply_path).filename().string()}, {"sha256", formats::sha256_hex(ply)}}};
    side["stats"] = formats::quality_json(after, in.s, "quads sidecar");
    side["stats"]["before"] = formats::quality_json(before, in.s, "quads sidecar");
    side["stats"]["relaxation"] = relaxation_json(rs);
    if (in.sizing.size()) {
      const EdgeLengthBySizing by_sizing = edge_length_by_sizing(relaxed, in.mesh.mesh, in.sizing);
      side["stats"]["edge_length_by_sizing"] = formats::edge_length_by_sizing_json(by_sizing);
      side["stats"]["edge_length_achieved_over_asked_mean"] = by_sizing.achieved_over_asked_mean;
    }
    side["stats"]["seconds"] = rs.seconds;
    side["stats"]["seconds_quality"] = quality_s;
    side["stats"]["warnings"] = ctx.warnings();
    side["warnings"] = ctx.warnings();
    // The sidecar first, the .obj (the make target) last.
    formats::write_files_atomically({{json_path, side.dump(2) + "\n"}, {ply_path, ply}, {output, obj}});
    ctx.info("min scaled Jacobian " + std::to_string(before.scaled_jacobian_min) + " -> " +
             std::to_string(after.scaled_jacobian_min) + ", inverted quads " + std::to_string(before.inverted_quads) +
             " -> " + std::to_string(after.inverted_quads) + ", angle deviation mean " +
             std::to_string(before.angle_deviation_mean_deg) + " -> " + std::to_string(after.angle_deviation_mean_deg) +
             " deg, " + std::to_string(rs.seconds) + " s");
  });
}
