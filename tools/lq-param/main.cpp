// lq-param: the scale-aware integer-grid parametrization (paper §5). Reads NAME.field.ply, writes
// NAME.param.ply (+ per-corner uv, flipped flags, seams) and NAME.param.json.
#include <algorithm>
#include <cmath>

#include "cli/option_names.h"
#include "cli/run_tool.h"
#include "lq/formats/atomic_file.h"
#include "lq/formats/read_edge_list.h"
#include "lq/formats/field_stage.h"
#include "lq/formats/param_stage.h"
#include "lq/formats/param_stats_json.h"
#include "lq/formats/stage_io.h"
#include "lq/formats/stage_properties.h"
#include "lq/param/compute_parametrization.h"
#include "lq/param/parametrize_with_features.h"
#include "lq/util/errors.h"

namespace {
using namespace lq;

struct ParamCli {
  std::string input, output, features;
  double s = 0;
  bool ascii = false;
  // Each option is bound to its ParamOptions member, so the default --help shows is the struct's.
  ParamOptions options;
  CLI::Option* s_opt = nullptr;
};

void add_options(CLI::App& app, ParamCli& c) {
  app.add_option("input", c.input, "Field stage file NAME.field.ply (from lq-field)")->required();
  app.add_option("-o,--output", c.output, "Output stage file, e.g. NAME.param.ply")->required();
  c.s_opt = app.add_option("-s,--target-edge-length", c.s,
                               "Target edge length s, model units: one integer step of (u,v) (default: the s "
                               "lq-normals recorded; a sizing field in the input overrides it per face)");
  app.add_option("--stiffening", c.options.stiffening_iterations,
                 "Iterations of Bommes 2009's stiffening (re-weighting distorted faces) against fold-overs the "
                 "filtering did not ask for (the paper uses none)")
      ->capture_default_str();
  app.add_option("--feature-edges", c.features,
                 "File of feature edges, one '<vertex> <vertex>' pair (0-based) a line, put on integer iso-lines");
  cli::add_clearing_flag(app, "--no-boundary-alignment", c.options.align_boundary, "Do not put boundary edges on integer iso-lines");
  cli::add_clearing_flag(app, "--no-repair", c.options.repair,
               "Skip the injectivity repair after rounding (untangling of the faces not in their target "
               "orientation, with the integers fixed): write the rounded map as it is");
  app.add_option("--round-per-step", c.options.solver.variables_per_step, "Integer variables rounded per greedy step")
      ->capture_default_str();
  app.add_flag("--separate-cones", c.options.separate_cones,
               "Keep nearby singular vertices off one integer point while rounding (each such pair's "
               "last integers rounded jointly to the cheapest point apart; experimental: it avoids "
               "most collisions, but the repair does not always recover the folds it adds)");
  app.add_flag("--fold-aware-rounding", c.options.fold_aware_rounding,
               "Judge each rounding by the unintended fold-overs a local re-solve around it shows, before "
               "its energy (with --separate-cones also the joint choices of nearby cone pairs; "
               "experimental: fewer folds on most maps, but not always a better extraction)");
  app.add_flag("--branch-points-invalid", c.options.branch_points_invalid,
               "Count branch points (vertices whose (u,v) corner angles do not sum to what their index "
               "implies) as invalid next to the unintended fold-overs: in the stiffening's choice of round "
               "and in the repair, undone when it leaves more of both (experimental)");
  app.add_flag("--repair-parts", c.options.repair_options.separate_parts,
               "Untangle each independent part of the repair region on its own, each kept only if it "
               "orients more faces (experimental: fewer folds on some maps, more on others)");
  app.add_flag("--repair-reject-branch-points", c.options.repair_options.reject_branch_points,
               "Retry a repaired part that makes a new branch point with a rotation term, and reject it "
               "if it still does (experimental: far fewer branch points, but more folds and a worse extraction)");
  app.add_flag("--repair-converge", c.options.repair_options.converging_schedule,
               "Injectivity repair with epsilon started from the worst det (0.2 |min det J|, Garanzha et al.) "
               "and more Newton steps per epsilon, each part of the region on its own (experimental: far fewer "
               "folds left on coarse maps, but more boundary edges after extraction on several)");
  app.add_flag("--keep-handle-periods", c.options.keep_handle_periods,
               "Keep the integer period of every short handle loop without holonomy rotation on the floor or "
               "the ceiling of its relaxed value while rounding, so that no rounding pulls a handle's ring "
               "of quads towards nothing (experimental)");
  app.add_flag("--handle-loops", c.options.report_handle_loops,
               "Find the shortest loop around each handle and report the loops in the sidecar (handle_loops, "
               "handle_loop_shortest_over_s: its length in units of s, handle_periods_moved)");
  app.add_flag("--refuse-large-folds", c.options.refuse_large_folds,
               "Count a fold of reversed crosses whose (u,v) area is a grid cell or more and exceeds its area in "
               "space as unintended (paper §6 intends only folds well below s), in the rounded map and after the "
               "repair, and ask the repair to unflip it (experimental)");
  app.add_flag("--ascii", c.ascii, "Write ASCII PLY instead of binary little-endian");
}

void check_options(const ParamCli& c) {
  if (c.s_opt->count() && !(c.s > 0 && std::isfinite(c.s))) throw InputError("--target-edge-length must be positive");
  if (c.options.stiffening_iterations < 0) throw InputError("--stiffening must be non-negative");
  if (c.options.solver.variables_per_step < 1) throw InputError("--round-per-step must be at least 1");
}

// The feature edges the field aligned to go on integer iso-lines (paper §5, MIQ constraints),
// and those of --feature-edges.
void collect_feature_edges(ParamCli& c, const TriMesh& mesh, const CrossField& field, cli::ToolContext& ctx) {
  for (size_t e = 0; e < field.feature_edge.size(); ++e)
    if (field.feature_edge[e]) {
      const auto h = mesh.halfedge_handle(EdgeHandle(int(e)), 0);
      c.options.feature_edges.emplace_back(mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx());
    }
  if (!c.features.empty()) {
    const cli::CurrentFile reading(ctx, c.features);
    for (const auto& e : formats::read_edge_list(c.features)) c.options.feature_edges.emplace_back(e[0], e[1]);
  }
}

nlohmann::json param_parameters(const ParamCli& c, const nlohmann::json& up) {
  const ParamOptions& options = c.options;
  nlohmann::json params = up;
  params["target_edge_length"] = options.edge_length;
  params["param"] = {{"target_edge_length", options.edge_length}, {"stiffening", options.stiffening_iterations},
                     {"feature_edges_file", c.features}, {"feature_edges", options.feature_edges.size()}, {"boundary_alignment", options.align_boundary},
                     {"round_per_step", options.solver.variables_per_step}, {"repair", options.repair},
                     {"separate_cones", options.separate_cones}, {"fold_aware_rounding", options.fold_aware_rounding},
                     {"branch_points_invalid", options.branch_points_invalid},
                     {"repair_parts", options.repair_options.separate_parts},
                     {"repair_reject_branch_points", options.repair_options.reject_branch_points},
                     {"repair_converge", options.repair_options.converging_schedule},
                     {"keep_handle_periods", options.keep_handle_periods},
                     {"handle_loops", options.report_handle_loops},
                     {"refuse_large_folds", options.refuse_large_folds},
                     {"sizing", options.sizing.size() > 0}};
  return params;
}

void run(ParamCli& c, cli::ToolContext& ctx) {
  formats::check_writable(c.output);
  check_options(c);
  ctx.current_file = c.input;
  const formats::FieldStage in = formats::read_field_stage(c.input, ctx.warning_sink());
  const TriMesh& mesh = in.mesh;
  const CrossField& field = in.field;
  const nlohmann::json up = in.source.parameters();
  ParamOptions& options = c.options;
  options.edge_length = c.s_opt->count() ? c.s : up.value("target_edge_length", 0.0);
  options.sizing = in.sizing;
  if (!(options.edge_length > 0) && options.sizing.size() == 0)
    throw InputError("no target edge length: the sidecar records none; give --target-edge-length");
  collect_feature_edges(c, mesh, field, ctx);
  const size_t features_given = options.feature_edges.size();
  FeatureParametrization solved = parametrize_with_features(mesh, field, options, ctx.progress());
  for (const std::string& w : solved.warnings) ctx.warn(w);
  options.feature_edges = std::move(solved.feature_edges);
  const ParamStats& stats = solved.stats;

  const formats::StageFile file = formats::param_stage_file(mesh, field.normals, solved.param, options.sizing);
  nlohmann::json side = formats::new_sidecar(formats::kParamSchema.text(), ctx.tool(), ctx.argv(), param_parameters(c, up));
  formats::add_input(side, c.input);
  if (!c.features.empty()) formats::add_input(side, c.features);
  if (in.source.sidecar.is_object() && in.source.sidecar.contains("stats"))
    side["field_stats"] = {{"singularity_count", in.source.sidecar["stats"].value("singularity_count", -1)},
                           {"index_sum", in.source.sidecar["stats"].value("index_sum", 0.0)}};
  side["stats"] = formats::param_stats_json(stats);
  side["stats"]["feature_edges_given"] = features_given;
  side["stats"]["feature_edges_kept"] = options.feature_edges.size();
  side["stats"]["feature_fold_retries"] = solved.fold_retries;
  side["stats"]["feature_fold_aware_tried"] = solved.fold_aware_tried;
  side["stats"]["feature_rounding_fold_aware"] = solved.rounded_fold_aware;
  for (const std::string& w : stats.warnings) ctx.warn_result(w);
  formats::write_stage(c.output, file, side, c.ascii, ctx.warnings());
  ctx.info(std::to_string(stats.integer_variables) + " integer variables, " + std::to_string(stats.flipped) +
           " flipped (" + std::to_string(stats.flipped_intended) + " intended), residual " +
           std::to_string(stats.max_constraint_residual) + ", " + std::to_string(stats.seconds) + " s");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-param", {argv, argv + argc});
  CLI::App app{"Integer-grid map guided by the cross field, measured in the filtered tangent planes (paper §5). "
               "Reads a field stage file (lq.field/1), writes OUT (lq.param/1) and its .json sidecar."};
  ParamCli c;
  add_options(app, c);
  cli::add_common_flags(app, ctx);
  return cli::run_tool(app, argc, argv, ctx, [&] { run(c, ctx); });
}
