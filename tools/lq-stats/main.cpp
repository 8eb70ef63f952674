// lq-stats: scores polygon meshes (ours or another tool's OBJ/PLY/OFF) against their input
// triangle mesh with the figures of lq-extract (metrics module): JSON by default, a Markdown or
// CSV table over many candidates with --table.
#include <iostream>

#include "cli/run_tool.h"
#include "lq/formats/atomic_file.h"
#include "lq/formats/quality_json.h"
#include "lq/formats/read_mesh.h"
#include "lq/formats/stage_io.h"
#include "lq/mesh/face_geometry.h"
#include "lq/metrics/quality_report.h"
#include "lq/util/errors.h"
#include "stats_report.h"

namespace {
using namespace lq;

struct StatsCli {
  std::vector<std::string> candidates;
  std::string input, output, s_arg, table;
  // The sampling options are bound to their HausdorffOptions members, so the default --help shows is the struct's.
  HausdorffOptions sampling;
};

void add_options(CLI::App& app, StatsCli& c) {
  app.add_option("candidates", c.candidates, "Polygon meshes to score (.obj, .ply, .off; quads or any polygons)")
      ->required();
  app.add_option("--input", c.input, "The input triangle mesh the candidates were made from")->required();
  app.add_option("-s,--target-edge-length", c.s_arg,
                 "Target edge length s: model units, or N% of the input's bounding-box diagonal (default: the "
                 "candidate's sidecar, or NAME.normals.json beside NAME.quads.*, else its mean edge length)");
  app.add_option("-o,--output", c.output, "Write the report here (atomically) instead of stdout");
  app.add_option("--table", c.table, "md or csv: a table with one row per candidate instead of JSON")
      ->check(CLI::IsMember({"md", "csv"}));
  app.add_option("--output-samples", c.sampling.output_resolution,
                 "Distance samples per candidate triangle edge (faces are fan-triangulated)")
      ->capture_default_str();
  app.add_option("--input-samples", c.sampling.input_resolution,
                 "Distance samples per input triangle edge (0: vertices and centroids)")
      ->capture_default_str();
}

void check_options(const StatsCli& c) {
  if (!c.output.empty()) formats::check_writable(c.output);
  if (c.sampling.output_resolution < 1 || c.sampling.input_resolution < 0)
    throw InputError("--output-samples must be >= 1 and --input-samples >= 0");
  if (!c.s_arg.empty()) tools::parse_length(c.s_arg);  // fail on a bad -s before reading anything
}

// One candidate's lq.stats/1 report; a candidate without a known s says so in a warning.
nlohmann::json candidate_report(const StatsCli& c, const std::string& candidate, const formats::InputMesh& in,
                                double diagonal, cli::ToolContext& ctx) {
  const cli::CurrentFile scoring(ctx, candidate);
  const QuadMesh mesh = tools::polygon_mesh_from_soup(formats::read_polygon_soup(candidate));
  const tools::TargetEdgeLength s = tools::target_edge_length(c.s_arg, candidate, diagonal, mesh);
  if (s.source == "candidate mean edge length")
    ctx.warn(candidate + ": no target edge length known (give -s): edge lengths are relative to its own mean");
  const QualityReport r = quality_report(mesh, in.mesh, s.s, c.sampling);
  nlohmann::json report = formats::new_sidecar("lq.stats/1", ctx.tool(), ctx.argv(),
                                               {{"target_edge_length", s.s},
                                                {"target_edge_length_source", s.source},
                                                {"output_samples", c.sampling.output_resolution},
                                                {"input_samples", c.sampling.input_resolution}});
  formats::add_input(report, candidate);
  formats::add_input(report, c.input);
  report["stats"] = formats::quality_json(r, s.s, s.source);
  report["warnings"] = ctx.warnings();
  return report;
}

// The reports as JSON (one object, or an array for several) or as a table, to stdout or -o.
void write_reports(const StatsCli& c, const nlohmann::json& reports) {
  std::string text;
  if (!c.table.empty()) {
    std::vector<tools::TableRow> rows;
    for (size_t i = 0; i < reports.size(); ++i) rows.push_back({c.candidates[i], reports[i]["stats"]});
    text = tools::report_table(rows, c.table == "csv" ? tools::TableFormat::Csv : tools::TableFormat::Markdown);
  } else {
    text = (reports.size() == 1 ? reports[0] : reports).dump(2) + "\n";
  }
  if (c.output.empty()) {
    std::cout << text << std::flush;
    if (!std::cout) throw IoError(IoError::Kind::Write, "stdout", "cannot write the report");
  } else {
    formats::AtomicFile file(c.output);
    file.write(text);
    file.commit();
  }
}

void run(const StatsCli& c, cli::ToolContext& ctx) {
  check_options(c);
  const formats::InputMesh in = [&] {
    const cli::CurrentFile reading(ctx, c.input);
    return formats::read_mesh(c.input, {}, ctx.warning_sink());
  }();
  const double diagonal = bounding_box_diagonal(in.mesh);
  // Score everything first: a bad candidate fails the run before any output exists.
  nlohmann::json reports = nlohmann::json::array();
  for (const std::string& candidate : c.candidates) reports.push_back(candidate_report(c, candidate, in, diagonal, ctx));
  write_reports(c, reports);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-stats", {argv, argv + argc});
  CLI::App app{"Quality of polygon meshes against their input triangle mesh: face counts by size, manifoldness, "
               "boundary edges, components, genus of input and output, valence histogram and irregular vertices, "
               "edge length / s, angle deviation from 90°, scaled Jacobian, sampled two-sided Hausdorff distance "
               "(fraction of the input's bounding-box diagonal). Writes JSON (schema lq.stats/1; an array for "
               "several candidates) or, with --table, one table row per candidate; to stdout or -o."};
  StatsCli c;
  add_options(app, c);
  cli::add_common_flags(app, ctx);
  return cli::run_tool(app, argc, argv, ctx, [&] { run(c, ctx); });
}
