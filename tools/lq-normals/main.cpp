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
using namespace lq;

//! Mean of per-face values weighted by face area: the one edge length a sizing field asks for on average.
double area_weighted_mean(const lq::TriMesh& mesh, const Eigen::VectorXd& per_face) {
  const Eigen::VectorXd area = lq::face_areas(mesh);
  return area.dot(per_face) / area.sum();
}

const std::map<std::string, lq::NormalFilterOptions::Method>& method_names() {
  static const std::map<std::string, lq::NormalFilterOptions::Method> names{
      {"gaussian", lq::NormalFilterOptions::Method::Gaussian}, {"diffusion", lq::NormalFilterOptions::Method::Diffusion}};
  return names;
}

struct NormalsCli {
  std::string input, output, sizing;
  double s = 0, relative = 0, sigma = -1;
  long target_quads = 0;
  bool ascii = false;
  // Each option is bound to its NormalFilterOptions / ReadOptions member, so the default --help
  // shows is the struct's.
  lq::NormalFilterOptions options;
  lq::formats::ReadOptions read_options;
  CLI::Option* s_opt = nullptr;
  CLI::Option* rel_opt = nullptr;
  CLI::Option* quads_opt = nullptr;
  bool scale_given() const { return s_opt->count() || rel_opt->count() || quads_opt->count(); }
};

void add_options(CLI::App& app, NormalsCli& c) {
  app.add_option("input", c.input, "Input triangle mesh (.obj, .ply, .off, .stl)")->required();
  app.add_option("-o,--output", c.output, "Output stage file, e.g. NAME.normals.ply")->required();
  c.s_opt = app.add_option("-s,--target-edge-length", c.s, "Target quad edge length s, model units (> 0)");
  c.rel_opt = app.add_option("--relative-edge-length", c.relative,
                                 "Target edge length as a fraction of the bounding-box diagonal (e.g. 0.02)");
  c.quads_opt = app.add_option("--target-quads", c.target_quads,
                                   "Target number of quads: s = sqrt(surface area / N)");
  app.add_option("--sigma", c.sigma,
                 "Kernel standard deviation σ, model units (default s/2; 0 = unfiltered input normals, the MIQ baseline)")
      ->check(cli::non_negative());
  app.add_option("--radius-factor", c.options.radius_factor, "Kernel truncated at r = factor·σ (the paper's 2σ)")
      ->capture_default_str();
  app.add_option("--sizing", c.sizing,
                 "Sizing field S: per-face or per-vertex target edge lengths (model units), plain text one value "
                 "a line, or a PLY property lq_sizing/sizing/quality/value; σ(f) = S(f)/2 (overrides -s per face; "
                 "without -s, s is the area-weighted mean of S)");
  cli::add_enum_option(app, "--method", c.options.method, method_names(),
                       "gaussian (geodesic Gaussian, the paper's) or diffusion (implicit heat flow, faster)");
  app.add_option("--cluster-radius", c.options.cluster_radius,
                 "Gaussian only: faces within this fraction of r of each other share one geodesic chart "
                 "(faster on large balls; the same result on developable surfaces, see docs/RESULTS.md) "
                 "or 0 = one exact geodesic ball per face; in [0, 2]")
      ->capture_default_str()->check(CLI::Range(0.0, 2.0));
  app.add_option("--diffusion-steps", c.options.diffusion_steps, "Backward-Euler steps of the diffusion method")
      ->capture_default_str()->check(cli::positive());
  app.add_option("--threads", c.options.threads, "Worker threads (0 = all cores); the output is identical for any value")
      ->capture_default_str()->check(cli::non_negative());
  app.add_flag("--ascii", c.ascii, "Write ASCII PLY (for debugging) instead of binary little-endian");
  cli::add_clearing_flag(app, "--keep-orientation", c.read_options.reorient,
               "Refuse inconsistently oriented input instead of re-orienting it (with a warning)");
  app.add_flag("--repair-non-manifold", c.read_options.repair_non_manifold,
               "Split non-manifold vertices and edges (no face is dropped) instead of refusing the input");
  app.add_flag("--merge-duplicate-vertices", c.read_options.merge_duplicate_vertices, "Merge vertices with identical positions before building the mesh");
  cli::add_clearing_flag(app, "--keep-coincident-vertices", c.read_options.merge_coincident_on_zero_area_faces,
               "Keep the coincident corners of zero-area triangles apart (by default they are merged)");
  c.s_opt->excludes(c.rel_opt)->excludes(c.quads_opt);
  c.rel_opt->excludes(c.quads_opt);
}

void check_options(const NormalsCli& c) {
  if (c.s_opt->count() && !(c.s > 0 && std::isfinite(c.s))) throw InputError("--target-edge-length must be positive");
  if (c.rel_opt->count() && !(c.relative > 0 && std::isfinite(c.relative)))
    throw InputError("--relative-edge-length must be positive");
  if (c.quads_opt->count() && c.target_quads <= 0) throw InputError("--target-quads must be positive");
  if (!c.scale_given() && c.sizing.empty())
    throw InputError("give --target-edge-length, --relative-edge-length, --target-quads or --sizing");
  if (!(c.options.radius_factor > 0)) throw InputError("--radius-factor must be positive");
}

// The sizing field of --sizing, which sets σ per face (and s, when no scale flag is given).
Eigen::VectorXd read_sizing_field(NormalsCli& c, const TriMesh& mesh, cli::ToolContext& ctx) {
  if (c.sizing.empty()) return {};
  const cli::CurrentFile reading(ctx, c.sizing);
  Eigen::VectorXd S = formats::read_sizing(c.sizing, mesh);
  c.options.face_sigma = S / 2;
  // The sizing field alone sets the scale: later stages need one s (the integer grid's unit).
  if (!c.scale_given()) c.s = area_weighted_mean(mesh, S);
  return S;
}

nlohmann::json normals_parameters(const NormalsCli& c) {
  const NormalFilterOptions& options = c.options;
  return {{"target_edge_length", c.s},
          {"sigma", options.sigma},
          {"radius", options.radius_factor * options.sigma},
          {"radius_factor", options.radius_factor},
          {"cluster_radius", options.cluster_radius},
          {"method", cli::name_of(method_names(), options.method)},
          {"diffusion_steps", options.diffusion_steps},
          {"threads", options.threads},
          {"sizing", c.sizing.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.sizing)},
          {"reorient", c.read_options.reorient},
          {"merge_duplicate_vertices", c.read_options.merge_duplicate_vertices},
          {"merge_coincident_vertices", c.read_options.merge_coincident_on_zero_area_faces},
          {"repair_non_manifold", c.read_options.repair_non_manifold}};
}

void run(NormalsCli& c, cli::ToolContext& ctx) {
  formats::check_writable(c.output);
  check_options(c);
  ctx.current_file = c.input;
  const formats::InputMesh in = formats::read_mesh(c.input, c.read_options, ctx.warning_sink());
  const double diagonal = bounding_box_diagonal(in.mesh);
  if (c.rel_opt->count()) c.s = c.relative * diagonal;
  if (c.quads_opt->count()) c.s = std::sqrt(face_areas(in.mesh).sum() / double(c.target_quads));
  const Eigen::VectorXd S = read_sizing_field(c, in.mesh, ctx);
  c.options.sigma = c.sigma >= 0 ? c.sigma : c.s / 2;
  NormalFilterStats r;
  const Eigen::MatrixX3d normals = filter_normals(in.mesh, c.options, ctx.progress(), &r);

  const formats::StageFile file = formats::normals_stage_file(in.mesh, normals, S);
  nlohmann::json side = formats::new_sidecar(formats::kNormalsSchema.text(), ctx.tool(), ctx.argv(), normals_parameters(c));
  formats::add_input(side, c.input);
  if (!c.sizing.empty()) formats::add_input(side, c.sizing);
  side["stats"] = formats::normals_stats_json(in, diagonal, r);
  formats::write_stage(c.output, file, side, c.ascii, ctx.warnings());
  ctx.info("σ = " + std::to_string(c.options.sigma) + ", " + std::to_string(in.mesh.n_faces()) + " faces, " +
           std::to_string(r.flipped_faces) + " fold-overs, mean angle " + std::to_string(r.mean_angle_deg) +
           "°, " + std::to_string(r.seconds) + " s");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-normals", {argv, argv + argc});
  CLI::App app{"Gaussian-filtered face normals at the scale of a target edge length s (paper §3). "
               "Writes OUT (.normals.ply: the input mesh unchanged plus per-face filtered normals) and its "
               "sidecar OUT with .json."};
  NormalsCli c;
  add_options(app, c);
  cli::add_common_flags(app, ctx);
  return cli::run_tool(app, argc, argv, ctx, [&] { run(c, ctx); });
}
