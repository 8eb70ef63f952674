// lq-extract: fold-over tolerant quad extraction (paper §6). Reads NAME.param.ply (or an OBJ with
// per-corner texture coordinates in grid units), writes NAME.quads.obj, NAME.quads.ply and
// NAME.quads.json (the quality figures).
#include <chrono>

#include "cli/run_tool.h"
#include "load_parametrization.h"
#include "lq/extract/extract_quads.h"
#include "lq/extract/extraction_warnings.h"
#include "lq/formats/atomic_file.h"
#include "lq/formats/edge_length_by_sizing_json.h"
#include "lq/formats/extract_stats_json.h"
#include "lq/formats/quality_json.h"
#include "lq/formats/quads_stage.h"
#include "lq/formats/stage_io.h"
#include "lq/formats/stage_properties.h"
#include "lq/metrics/edge_length_by_sizing.h"
#include "lq/metrics/quality_report.h"
#include "lq/util/errors.h"

namespace lq {
namespace {

struct ExtractCli {
  std::string input, output;
  bool ascii = false, quads_only = false, no_merge = false;
  ExtractOptions options;
  double grid_unit = 0.0;
};

void add_options(CLI::App& app, ExtractCli& c) {
  app.add_option("input", c.input, "NAME.param.ply (from lq-param), or NAME.obj with texture coordinates")->required();
  app.add_option("-o,--output", c.output, "Output quad mesh NAME.quads.obj (the .ply and .json are written beside it)")
      ->required();
  app.add_flag("--quads-only", c.quads_only, "Fail (exit 1, no output) if any face of the result is not a quad");
  app.add_flag("--no-merge-fold-copies", c.no_merge,
               "Keep grid points that folds duplicated instead of unifying them, and the even faces around "
               "branch points of the map unsplit (the raw traces, for debugging)");
  app.add_option("--grid-unit", c.grid_unit,
                 "Model length of one grid unit (default: the param sidecar's target_edge_length; for an OBJ "
                 "input estimated from the map)")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-copy-distance", c.options.max_copy_distance,
                 "Largest 3-D distance between two unified copies of a grid point, in grid units")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--ascii", c.ascii, "Write the .ply as ASCII instead of binary little-endian");
}

// The quality figures of the result, timed (they are a stage phase of their own in the sidecar).
struct TimedQuality {
  QualityReport report;
  double seconds = 0;
};
TimedQuality timed_quality(const QuadMesh& quads, const TriMesh& mesh, double s, cli::ToolContext& ctx) {
  const auto t0 = std::chrono::steady_clock::now();
  ctx.info("quality figures");
  TimedQuality q{quality_report(quads, mesh, s)};
  q.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return q;
}

nlohmann::json quads_sidecar(const ExtractCli& c, const LoadedParametrization& in, const QuadMesh& quads,
                             const ExtractStats& stats, const TimedQuality& quality,
                             const std::vector<std::string>& verdict, cli::ToolContext& ctx) {
  const double s = stats.grid_unit;
  nlohmann::json side = formats::new_sidecar(formats::kQuadsSchema.text(), ctx.tool(), ctx.argv(), in.upstream);
  side["parameters"]["target_edge_length"] = s;
  side["parameters"]["extract"] = {{"quads_only", c.quads_only}, {"merge_fold_copies", !c.no_merge},
                                   {"grid_unit", s}, {"max_copy_distance", c.options.max_copy_distance},
                                   {"input_kind", is_uv_obj(c.input) ? "uv obj" : "param stage"}};
  formats::add_input(side, c.input);
  const char* s_source = in.s > 0 ? (c.grid_unit > 0 ? "--grid-unit" : "param sidecar") : "estimated from the map";
  side["stats"] = formats::quality_json(quality.report, s, s_source);
  side["stats"]["extraction"] = formats::extract_stats_json(stats);
  if (in.sizing.size()) {
    const EdgeLengthBySizing by_sizing = edge_length_by_sizing(quads, in.mesh, in.sizing);
    side["stats"]["edge_length_by_sizing"] = formats::edge_length_by_sizing_json(by_sizing);
    side["stats"]["edge_length_achieved_over_asked_mean"] = by_sizing.achieved_over_asked_mean;
  }
  side["stats"]["seconds_quality"] = quality.seconds;
  side["stats"]["seconds"] = stats.seconds;
  side["stats"]["warnings"] = verdict;
  return side;
}

void run(ExtractCli& c, cli::ToolContext& ctx) {
  formats::quads_paths(c.output);  // refuses an output that does not end in .obj
  formats::check_writable(c.output);

  ctx.current_file = c.input;
  const LoadedParametrization in = load_parametrization(c.input, c.grid_unit, ctx.warning_sink());
  c.options.merge_fold_copies = !c.no_merge;
  c.options.split_even_faces = !c.no_merge;
  c.options.grid_unit = in.s;
  ExtractStats stats;
  const QuadMesh quads = extract_quads(in.mesh, in.param, c.options, ctx.progress(), &stats);
  if (quads.faces.empty()) throw SolverError("the parametrization induces no quad (is s larger than the mesh?)");

  const TimedQuality quality = timed_quality(quads, in.mesh, stats.grid_unit, ctx);
  const QualityReport& q = quality.report;
  if (c.quads_only && q.other_faces > 0)
    throw SolverError(std::to_string(q.other_faces) + " of " + std::to_string(quads.faces.size()) +
                      " faces are not quads (--quads-only)");
  const std::vector<std::string> verdict = extraction_warnings(
      stats, {int(quads.faces.size()), q.other_faces, q.output.boundary_edges, q.output.manifold, q.input.genus,
              q.output.genus, q.input.closed});
  for (const auto& w : verdict) ctx.warn_result(w);

  const nlohmann::json side = quads_sidecar(c, in, quads, stats, quality, verdict, ctx);
  formats::write_quads_stage(c.output, quads, side, c.ascii,
                             "lodquad lq-extract " + std::string(LQ_VERSION) + " from " + c.input, ctx.warnings());
  ctx.info(std::to_string(q.quads) + " quads, " + std::to_string(q.other_faces) + " other faces, genus " +
           std::to_string(q.input.genus) + " -> " + std::to_string(q.output.genus) + ", " +
           std::to_string(q.output.irregular_vertices) + " irregular vertices, " + std::to_string(stats.seconds) +
           " s");
}

}  // namespace
}  // namespace lq

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-extract", {argv, argv + argc});
  CLI::App app{"Extract the quad mesh induced by the integer grid of a parametrization, tolerant of fold-overs "
               "(paper §6, QEx). Reads a param stage file (lq.param/1) or, for a .obj input, a triangle OBJ with "
               "per-corner texture coordinates (f v/vt) in grid units as another program wrote it; writes OUT "
               "(.quads.obj), the same mesh as .quads.ply, and the quality figures in the .json sidecar. Signs of "
               "a broken result are printed as warnings (also with -q) and listed in stats.warnings."};
  ExtractCli c;
  add_options(app, c);
  cli::add_common_flags(app, ctx);
  return cli::run_tool(app, argc, argv, ctx, [&] { run(c, ctx); });
}
