// lq-normals: scale-aware filtered face normals (paper §3). Reads a triangle mesh, writes
// NAME.normals.ply (the mesh unchanged + per-face lq_nx lq_ny lq_nz) and NAME.normals.json.
#include <cmath>
#include <map>

#include "cli/option_names.h"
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
  std::string input, output, sizing;
  double s = 0, relative = 0, sigma = -1;
  long target_quads = 0;
  bool ascii = false;
  // Each option is bound to its NormalFilterOptions / ReadOptions member, so the default --help
  // shows is the struct's.
  NormalFilterOptions options;
  formats::ReadOptions read_options;
  const std::map<std::string, NormalFilterOptions::Method> methods{
      {"gaussian", NormalFilterOptions::Method::Gaussian}, {"diffusion", NormalFilterOptions::Method::Diffusion}};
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
  app.add_option("--radius-factor", options.radius_factor, "Kernel truncated at r = factor·σ (the paper's 2σ)")
      ->capture_default_str();
  app.add_option("--sizing", sizing,
                 "Sizing field S: per-face or per-vertex target edge lengths (model units), plain text one value "
                 "a line, or a PLY property lq_sizing/sizing/quality/value; σ(f) = S(f)/2 (overrides -s per face; "
                 "without -s, s is the area-weighted mean of S)");
  cli::add_enum_option(app, "--method", options.method, methods,
                       "gaussian (geodesic Gaussian, the paper's) or diffusion (implicit heat flow, faster)");
  app.add_option("--cluster-radius", options.cluster_radius,
                 "Gaussian only: faces within this fraction of r of each other share one geodesic chart "
                 "(faster on large balls; the same result on developable surfaces, see docs/RESULTS.md) "
                 "or 0 = one exact geodesic ball per face; in [0, 2]")
      ->capture_default_str()->check(CLI::Range(0.0, 2.0));
  app.add_option("--diffusion-steps", options.diffusion_steps, "Backward-Euler steps of the diffusion method")
      ->capture_default_str()->check(cli::positive());
  app.add_option("--threads", options.threads, "Worker threads (0 = all cores); the output is identical for any value")
      ->capture_default_str()->check(cli::non_negative());
  app.add_flag("--ascii", ascii, "Write ASCII PLY (for debugging) instead of binary little-endian");
  cli::add_clearing_flag(app, "--keep-orientation", read_options.reorient,
               "Refuse inconsistently oriented input instead of re-orienting it (with a warning)");
  app.add_flag("--repair-non-manifold", read_options.repair_non_manifold,
               "Split non-manifold vertices and edges (no face is dropped) instead of refusing the input");
  app.add_flag("--merge-duplicate-vertices", read_options.merge_duplicate_vertices, "Merge vertices with identical positions before building the mesh");
  cli::add_clearing_flag(app, "--keep-coincident-vertices", read_options.merge_coincident_on_zero_area_faces,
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
    if (!(options.radius_factor > 0)) throw InputError("--radius-factor must be positive");

    ctx.current_file = input;
    const formats::InputMesh in = formats::read_mesh(input, read_options, ctx.warning_sink());
    const double diagonal = bounding_box_diagonal(in.mesh);
    if (rel_opt->count()) s = relative * diagonal;
    if (quads_opt->count()) s = std::sqrt(face_areas(in.mesh).sum() / double(target_quads));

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
                             {"radius_factor", options.radius_factor},
                             {"cluster_radius", options.cluster_radius},
                             {"method", cli::name_of(methods, options.method)},
                             {"diffusion_steps", options.diffusion_steps},
                             {"threads", options.threads},
                             {"sizing", sizing.empty() ? nlohmann::json(nullptr) : nlohmann::json(sizing)},
                             {"reorient", read_options.reorient},
                             {"merge_duplicate_vertices", read_options.merge_duplicate_vertices},
                             {"merge_coincident_vertices", read_options.merge_coincident_on_zero_area_faces},
                             {"repair_non_manifold", read_options.repair_non_manifold}};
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
