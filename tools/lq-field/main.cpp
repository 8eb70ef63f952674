// lq-field: the scale-aware cross field with integer period jumps (paper §4). Reads
// NAME.normals.ply, writes NAME.field.ply (+ crosses, period jumps, singularity indices) and .json.
#include <cmath>
#include <initializer_list>
#include <map>

#include "cli/option_names.h"
#include "cli/run_tool.h"
#include "lq/field/compute_cross_field.h"
#include "lq/formats/atomic_file.h"
#include "lq/formats/read_edge_list.h"
#include "lq/formats/field_stage.h"
#include "lq/formats/field_stats_json.h"
#include "lq/formats/normals_stage.h"
#include "lq/formats/stage_io.h"
#include "lq/formats/stage_properties.h"
#include "lq/util/errors.h"

namespace {
using namespace lq;

// The run's own figures that show a result the later stages cannot turn into a clean quad mesh.
std::vector<std::string> field_problems(const lq::FieldStats& st) {
  std::vector<std::string> out;
  if (std::abs(st.index_sum_quarters / 4.0 - st.effective_euler_characteristic) > 0.01)
    out.push_back("index sum " + std::to_string(st.index_sum_quarters / 4.0) +
                  " differs from the effective Euler characteristic " +
                  std::to_string(st.effective_euler_characteristic));
  // The bar: at most 5% of the cones may have a neighbour closer than the spacing.
  const double spacing = st.spacing > 0 ? st.spacing : st.unit;  // s when the cancellation is off
  if (spacing > 0 && st.cones_below_spacing > 0.05 * st.singularities)
    out.push_back(std::to_string(st.cones_below_spacing) + " of " + std::to_string(st.singularities) +
                  " cones have another cone closer than the spacing (" + std::to_string(spacing) +
                  " model units)");
  return out;
}

// The words of the enum options, as the sidecar writes them.
template <class Enum>
std::map<std::string, Enum> words_of(std::initializer_list<Enum> values) {
  std::map<std::string, Enum> names;
  for (Enum v : values) names[lq::to_string(v)] = v;
  return names;
}
const std::map<std::string, lq::FieldWeights> kWeightNames = words_of({lq::FieldWeights::Uniform, lq::FieldWeights::Cotan});
const std::map<std::string, lq::FieldSolver> kSolverNames = words_of({lq::FieldSolver::Miq, lq::FieldSolver::Smoothest});
const std::map<std::string, lq::FieldAlignment> kAlignmentNames =
    words_of({lq::FieldAlignment::None, lq::FieldAlignment::Curvature, lq::FieldAlignment::Features,
              lq::FieldAlignment::Both});

// The command line: the options bound to FieldOptions and the choices kept as given.
struct FieldCli {
  std::string input, output, features;
  // Each option is bound to its FieldOptions member, so the default --help shows is the struct's.
  lq::FieldOptions options;
  // --alignment as given (a feature edge file turns none into features; the sidecar keeps the word given).
  lq::FieldAlignment alignment_given = lq::FieldAlignment::None;
  double sigma = -1;
  bool ascii = false, strict = false, no_boundary = false;
};

void add_options(CLI::App& app, FieldCli& c) {
  lq::AlignmentOptions& a = c.options.alignment;
  lq::FieldOptions& options = c.options;
  app.add_option("input", c.input, "Normals stage file NAME.normals.ply (from lq-normals)")->required();
  app.add_option("-o,--output", c.output, "Output stage file, e.g. NAME.field.ply")->required();
  cli::add_enum_option(app, "--weights", options.weights, kWeightNames,
                       "Smoothness weights: uniform (as in the paper) or cotan (projected dual cotangent weights, §4.2)");
  cli::add_enum_option(app, "--alignment", a.mode, kAlignmentNames,
                       "Alignment constraints (§4.3): none (boundaries still align), curvature, features or both");
  app.add_option("--feature-angle", a.feature_angle_deg, "Sharp feature edges: dihedral angle above this, degrees")
      ->capture_default_str();
  app.add_option("--feature-edges", c.features,
                 "File of feature edges, one '<vertex> <vertex>' pair (0-based) a line; replaces the dihedral test");
  app.add_option("--anisotropy", a.anisotropy_threshold,
                 "Curvature alignment where |k1-k2|/(|k1|+|k2|) of the shape operator is at least this, in [0,1]")
      ->capture_default_str();
  app.add_option("--min-curvature", a.min_curvature,
                 "... and the larger |k| times the bounding-box diagonal is at least this (flat areas stay free)")
      ->capture_default_str();
  app.add_option("--curvature-yield", a.curvature_yield_deg,
                 "With --alignment both: curvature constraints only where the principal direction is within this "
                 "many degrees of the field the features alone give (45 = keep them all)")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--curvature-min-patch", a.curvature_min_patch,
                 "Leave free every connected patch of curvature-aligned faces smaller than this many (2σ)² "
                 "(about one grid cell at the default σ = s/2); 0 = keep them all")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--spur-keep-distance", a.spur_keep_distance,
                 "Of a dangling feature branch meeting another feature in a wedge under 45°, drop only the part "
                 "within this many 2σ (about s at the default σ = s/2) of the other branch and keep the rest if "
                 "at least that long; 0 = drop the whole branch")
      ->capture_default_str()->check(cli::non_negative());
  app.add_option("--curvature-radius", a.curvature_radius,
                 "Shape operator neighbourhood radius, model units (default 2σ, the normal filter's ball; 0 = one ring)")->check(cli::non_negative());
  app.add_option("--boundary-sigma", options.boundary_sigma,
                 "Scale of the boundary turning, model units (default σ: rims that zig-zag below s turn smoothly, "
                 "corners at scale s keep their cones; 0 = every polygon vertex's turn counts)")->check(cli::non_negative());
  app.add_option("--cone-spacing", options.cone_spacing,
                 "Cancel opposite-sign cone pairs closer than this many s (target edge length from the input's "
                 "sidecar); 0 = off")
      ->capture_default_str()->check(cli::non_negative());
  cli::add_clearing_flag(app, "--no-move-unforced-cones", options.move_unforced_cones,
                         "Keep the cones of the pairs closer than the spacing that the filtered curvature around "
                         "them does not force (the sidecar's close_cone_pairs); by default one cone of each such "
                         "pair moves to the nearest free vertex within 3 s");
  app.add_flag("--no-boundary-alignment", c.no_boundary, "Do not align the crosses of boundary faces to the boundary");
  cli::add_enum_option(app, "--solver", options.solver, kSolverNames,
                       "miq (mixed-integer, greedy rounding, the paper's) or smoothest "
                       "(globally smoothest field, Knöppel et al. 2013, jumps by rounding; faster)");
  app.add_option("--round-per-step", options.rounding.variables_per_step, "MIQ: period jumps rounded per greedy step")
      ->capture_default_str();
  app.add_option("--multiple-rounding", options.rounding.multiple_rounding_threshold,
                 "MIQ: each greedy step also rounds the next period jumps (greedy order) whose value is within "
                 "this of an integer, in [0, 0.5], e.g. 0.1; 0 = one greedy pick per step (classic MIQ)")
      ->capture_default_str();
  app.add_option("--sigma", c.sigma, "σ of the normals, model units (default: read from the input's sidecar)")->check(cli::non_negative());
  app.add_flag("--strict", c.strict, "Fail (exit 1) if at σ = 0 the index sum differs from the Euler characteristic");
  app.add_flag("--ascii", c.ascii, "Write ASCII PLY instead of binary little-endian");
}

void check_options(const FieldCli& c) {
  const lq::AlignmentOptions& a = c.options.alignment;
  const lq::FieldOptions& options = c.options;
  if (!(a.feature_angle_deg > 0 && a.feature_angle_deg < 180)) throw InputError("--feature-angle must be in (0, 180)");
  if (!(a.anisotropy_threshold >= 0 && a.anisotropy_threshold <= 1)) throw InputError("--anisotropy must be in [0, 1]");
  if (options.rounding.variables_per_step < 1) throw InputError("--round-per-step must be at least 1");
  if (!(options.rounding.multiple_rounding_threshold >= 0 && options.rounding.multiple_rounding_threshold <= 0.5))
    throw InputError("--multiple-rounding must be in [0, 0.5]");
  if (!(options.cone_spacing >= 0) || !std::isfinite(options.cone_spacing)) throw InputError("--cone-spacing must be >= 0");
}

// The field options of the choices given as names, σ and s from the normals' sidecar, and the
// feature edge file when there is one.
void resolve_options(FieldCli& c, const nlohmann::json& up, lq::cli::ToolContext& ctx) {
  using namespace lq;
  FieldOptions& options = c.options;
  AlignmentOptions& a = options.alignment;
  if (c.sigma < 0) c.sigma = up.value("sigma", 0.0);
  options.sigma = c.sigma;
  options.edge_length = up.value("target_edge_length", 0.0);
  c.alignment_given = a.mode;
  a.boundary = !c.no_boundary;
  if (!c.features.empty()) {
    const cli::CurrentFile reading(ctx, c.features);
    a.feature_edges = formats::read_edge_list(c.features);
    if (a.mode == FieldAlignment::None) a.mode = FieldAlignment::Features;
  }
}

// The sidecar's parameters: the normals' ones forwarded (s, σ, sizing) for later stages, and this run's.
nlohmann::json field_parameters(const FieldCli& c, const nlohmann::json& up) {
  const lq::AlignmentOptions& a = c.options.alignment;
  const lq::FieldOptions& options = c.options;
  nlohmann::json params = up;
  params["field"] = {{"weights", to_string(options.weights)}, {"alignment", to_string(c.alignment_given)},
                     {"feature_angle_deg", a.feature_angle_deg},
                     {"feature_edges", c.features}, {"anisotropy", a.anisotropy_threshold},
                     {"min_curvature", a.min_curvature}, {"curvature_radius", a.curvature_radius},
                     {"curvature_yield_deg", a.curvature_yield_deg},
                     {"curvature_min_patch", a.curvature_min_patch},
                     {"feature_spur_keep_distance", a.spur_keep_distance},
                     {"boundary_alignment", !c.no_boundary}, {"solver", to_string(options.solver)},
                     {"round_per_step", options.rounding.variables_per_step},
                     {"multiple_rounding", options.rounding.multiple_rounding_threshold}, {"sigma", c.sigma},
                     {"boundary_sigma", options.boundary_sigma}, {"cone_spacing", options.cone_spacing},
                     {"move_unforced_cones", options.move_unforced_cones}, {"strict", c.strict}};
  return params;
}

void run(FieldCli& c, lq::cli::ToolContext& ctx) {
  using namespace lq;
  formats::check_writable(c.output);
  check_options(c);
  ctx.current_file = c.input;
  const formats::NormalsStage in = formats::read_normals_stage(c.input, ctx.warning_sink());
  const TriMesh& mesh = in.mesh;
  const nlohmann::json up = in.source.parameters();
  resolve_options(c, up, ctx);
  FieldStats stats;
  const CrossField field = compute_cross_field(mesh, in.normals, c.options, ctx.progress(), &stats);
  const bool index_mismatch = c.sigma == 0 && stats.index_sum_quarters != 4 * stats.euler_characteristic;
  if (c.strict && index_mismatch)
    throw SolverError("index sum " + std::to_string(stats.index_sum_quarters / 4.0) +
                      " differs from the Euler characteristic " + std::to_string(stats.euler_characteristic));

  const formats::StageFile file = formats::field_stage_file(mesh, in.normals, in.sizing, field);
  nlohmann::json side = formats::new_sidecar(formats::kFieldSchema.text(), ctx.tool(), ctx.argv(), field_parameters(c, up));
  formats::add_input(side, c.input);
  if (!c.features.empty()) formats::add_input(side, c.features);
  side["stats"] = formats::field_stats_json(stats);
  side["stats"]["singularities"] = formats::singularities_json(mesh, field);
  const std::vector<std::string> problems = field_problems(stats);
  for (const std::string& m : problems) ctx.warn_result(m);
  side["stats"]["warnings"] = problems;
  if (index_mismatch)
    ctx.warn("index sum " + std::to_string(stats.index_sum_quarters / 4.0) + " differs from χ = " +
             std::to_string(stats.euler_characteristic) + " at σ = 0");
  formats::write_stage(c.output, file, side, c.ascii, ctx.warnings());
  ctx.info(std::to_string(stats.singularities) + " singularities, index sum " +
           std::to_string(stats.index_sum_quarters / 4.0) + " (χ = " + std::to_string(stats.euler_characteristic) +
           "), " + std::to_string(stats.seconds) + " s");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-field", {argv, argv + argc});
  CLI::App app{"Cross field in the filtered tangent planes, with integer period jumps and singularities "
               "(paper §4). Reads a normals stage file (lq.normals/1), writes OUT (lq.field/1) and its .json sidecar."};
  FieldCli c;
  add_options(app, c);
  cli::add_common_flags(app, ctx);
  return cli::run_tool(app, argc, argv, ctx, [&] { run(c, ctx); });
}
