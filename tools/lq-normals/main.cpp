// lq-normals: scale-aware filtered face normals (paper §3). Reads a triangle mesh, writes
// NAME.normals.ply (the mesh unchanged + per-face lq_nx lq_ny lq_nz) and NAME.normals.json.
#include <cmath>

#include "cli/run_tool.h"
#include "lq/formats/read_mesh.h"
#include "lq/formats/read_sizing.h"
#include "lq/formats/atomic_file.h"
#include "lq/formats/normals_stage.h"
#include "lq/formats/normals_stats_json.h"
#include "lq/formats/stage_io.h"
#include "lq/formats/stage_properties.h"
#include "lq/mesh/face_geometry.h"
#include "lq/normals/filter_normals.h"
#include "lq/util/errors.h"

namespace {

//! Mean of per-face values weighted by face area: the one edge length a sizing field asks for on average.
double area_weighted_mean(const lq::TriMesh& mesh, const Eigen::VectorXd& per_face) {
  const Eigen::VectorXd area = lq::face_areas(mesh);
  return area.dot(per_face) / area.sum();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-normals", {argv, argv + argc});
  CLI::App app{"Gaussian-filtered face normals at the scale of a target edge length s (paper §3). "
               "Writes OUT (.normals.ply: the input mesh unchanged plus per-face filtered normals) and its "
               "sidecar OUT with .json."};
  std::string input, output, sizing, method = "gaussian";
  double s = 0, relative = 0, sigma = -1, radius_factor = 2.0, cluster_radius = 1.0;
  int threads = 0, diffusion_steps = 1;
  long target_quads = 0;
  bool ascii = false, keep_orientation = false, merge = false, keep_coincident = false, repair = false;
  app.add_option("input", input, "Input triangle mesh (.obj, .ply, .off, .stl)")->required();
  app.add_option("-o,--output", output, "Output stage file, e.g. NAME.normals.ply")->required();
  auto* s_opt = app.add_option("-s,--target-edge-length", s, "Target quad edge length s, model units (> 0)");
  auto* rel_opt = app.add_option("--relative-edge-length", relative,
                                 "Target edge length as a fraction of the bounding-box diagonal (e.g. 0.02)");
  auto* quads_opt = app.add_option("--target-quads", target_quads,
                                   "Target number of quads: s = sqrt(surface area / N)");
  app.add_option("--sigma", sigma,
                 "Kernel standard deviation σ, model units (default s/2; 0 = unfiltered input normals, the MIQ baseline)")
      ->check(cli::non_negative());
  app.add_option("--radius-factor", radius_factor, "Kernel truncated at r = factor·σ (default 2, as in the paper)");
  app.add_option("--sizing", sizing,
                 "Sizing field S: per-face or per-vertex target edge lengths (model units), plain text one value "
                 "a line, or a PLY property lq_sizing/sizing/quality/value; σ(f) = S(f)/2 (overrides -s per face; "
                 "without -s, s is the area-weighted mean of S)");
  app.add_option("--method", method, "gaussian (geodesic Gaussian, the paper's) or diffusion (implicit heat flow, faster)")
      ->check(CLI::IsMember({"gaussian", "diffusion"}));
  app.add_option("--cluster-radius", cluster_radius,
                 "Gaussian only: faces within this fraction of r of each other share one geodesic chart "
                 "(default 1, about 4x faster on large balls; same result on developable surfaces, mean "
                 "angle 0.01-0.05° from 0) or 0 = one exact geodesic ball per face; in [0, 2]")
      ->check(CLI::Range(0.0, 2.0));
  app.add_option("--diffusion-steps", diffusion_steps, "Backward-Euler steps of the diffusion method (default 1)")
      ->check(cli::positive());
  app.add_option("--threads", threads, "Worker threads (default 0 = all cores); the output is identical for any value")
      ->check(cli::non_negative());
  app.add_flag("--ascii", ascii, "Write ASCII PLY (for debugging) instead of binary little-endian");
  app.add_flag("--keep-orientation", keep_orientation,
               "Refuse inconsistently oriented input instead of re-orienting it (with a warning)");
  app.add_flag("--repair-non-manifold", repair,
               "Split non-manifold vertices and edges (no face is dropped) instead of refusing the input");
  app.add_flag("--merge-duplicate-vertices", merge, "Merge vertices with identical positions before building the mesh");
  app.add_flag("--keep-coincident-vertices", keep_coincident,
               "Keep the coincident corners of zero-area triangles apart (by default they are merged)");
  s_opt->excludes(rel_opt)->excludes(quads_opt);
  rel_opt->excludes(quads_opt);
  cli::add_common_flags(app, ctx);

  return cli::run_tool(app, argc, argv, ctx, [&] {
    formats::check_writable(output);
    if (s_opt->count() && !(s > 0 && std::isfinite(s))) throw InputError("--target-edge-length must be positive");
    if (rel_opt->count() && !(relative > 0 && std::isfinite(relative)))
      throw InputError("--relative-edge-length must be positive");
    if (quads_opt->count() && target_quads <= 0) throw InputError("--target-quads must be positive");
    if (!s_opt->count() && !rel_opt->count() && !quads_opt->count() && sizing.empty())
      throw InputError("give --target-edge-length, --relative-edge-length, --target-quads or --sizing");
    if (!(radius_factor > 0)) throw InputError("--radius-factor must be positive");

    ctx.current_file = input;
    formats::ReadOptions read_options;
    read_options.reorient = !keep_orientation;
    read_options.merge_duplicate_vertices = merge;
    read_options.merge_coincident_on_zero_area_faces = !keep_coincident;
    read_options.repair_non_manifold = repair;
    const formats::InputMesh in = formats::read_mesh(input, read_options, ctx.warning_sink());
    const double diagonal = bounding_box_diagonal(in.mesh);
    if (rel_opt->count()) s = relative * diagonal;
    if (quads_opt->count()) s = std::sqrt(face_areas(in.mesh).sum() / double(target_quads));

    NormalFilterOptions options;
    options.radius_factor = radius_factor;
    options.threads = threads;
    options.diffusion_steps = diffusion_steps;
    options.cluster_radius = cluster_radius;
    options.method = method == "diffusion" ? NormalFilterOptions::Method::Diffusion : NormalFilterOptions::Method::Gaussian;
    Eigen::VectorXd S;
    if (!sizing.empty()) {
      const cli::CurrentFile reading(ctx, sizing);
      S = formats::read_sizing(sizing, in.mesh);
      options.face_sigma = S / 2;
      // The sizing field alone sets the scale: later stages need one s (the integer grid's unit).
      if (!s_opt->count() && !rel_opt->count() && !quads_opt->count()) s = area_weighted_mean(in.mesh, S);
    }
    options.sigma = sigma >= 0 ? sigma : s / 2;
    const NormalFilterResult r = filter_normals(in.mesh, options, ctx.progress());

    const formats::StageFile file = formats::normals_stage_file(in.mesh, r.normals, S);
    nlohmann::json params = {{"target_edge_length", s},
                             {"sigma", options.sigma},
                             {"radius", options.radius_factor * options.sigma},
                             {"radius_factor", radius_factor},
                             {"cluster_radius", cluster_radius},
                             {"method", method},
                             {"diffusion_steps", diffusion_steps},
                             {"threads", threads},
                             {"sizing", sizing.empty() ? nlohmann::json(nullptr) : nlohmann::json(sizing)},
                             {"reorient", !keep_orientation},
                             {"merge_duplicate_vertices", merge},
                             {"merge_coincident_vertices", !keep_coincident},
                             {"repair_non_manifold", repair}};
    nlohmann::json side = formats::new_sidecar(formats::kNormalsSchema.text(), ctx.tool(), ctx.argv(), params);
    formats::add_input(side, input);
    if (!sizing.empty()) formats::add_input(side, sizing);
    side["stats"] = formats::normals_stats_json(in, diagonal, r);
    formats::write_stage(output, file, side, ascii, ctx.warnings());
    ctx.info("σ = " + std::to_string(options.sigma) + ", " + std::to_string(in.mesh.n_faces()) + " faces, " +
             std::to_string(r.flipped_faces) + " fold-overs, mean angle " + std::to_string(r.mean_angle_deg) +
             "°, " + std::to_string(r.seconds) + " s");
  });
}
