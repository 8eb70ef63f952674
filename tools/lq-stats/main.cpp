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

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-stats", {argv, argv + argc});
  CLI::App app{"Quality of polygon meshes against their input triangle mesh: face counts by size, manifoldness, "
               "boundary edges, components, genus of input and output, valence histogram and irregular vertices, "
               "edge length / s, angle deviation from 90°, scaled Jacobian, sampled two-sided Hausdorff distance "
               "(fraction of the input's bounding-box diagonal). Writes JSON (schema lq.stats/1; an array for "
               "several candidates) or, with --table, one table row per candidate; to stdout or -o."};
  std::vector<std::string> candidates;
  std::string input, output, s_arg, table;
  int output_resolution = 4, input_resolution = 0;
  app.add_option("candidates", candidates, "Polygon meshes to score (.obj, .ply, .off; quads or any polygons)")
      ->required();
  app.add_option("--input", input, "The input triangle mesh the candidates were made from")->required();
  app.add_option("-s,--target-edge-length", s_arg,
                 "Target edge length s: model units, or N% of the input's bounding-box diagonal (default: the "
                 "candidate's sidecar, or NAME.normals.json beside NAME.quads.*, else its mean edge length)");
  app.add_option("-o,--output", output, "Write the report here (atomically) instead of stdout");
  app.add_option("--table", table, "md or csv: a table with one row per candidate instead of JSON")
      ->check(CLI::IsMember({"md", "csv"}));
  app.add_option("--output-samples", output_resolution,
                 "Distance samples per candidate triangle edge (default 4; faces are fan-triangulated)");
  app.add_option("--input-samples", input_resolution,
                 "Distance samples per input triangle edge (default 0: vertices and centroids)");
  cli::add_common_flags(app, ctx);

  return cli::run_tool(app, argc, argv, ctx, [&] {
    if (!output.empty()) formats::check_writable(output);
    if (output_resolution < 1 || input_resolution < 0)
      throw InputError("--output-samples must be >= 1 and --input-samples >= 0");
    if (!s_arg.empty()) tools::parse_length(s_arg);  // fail on a bad -s before reading anything
    ctx.current_file = input;
    const formats::InputMesh in = formats::read_mesh(input, {}, ctx.warning_sink());
    const double diagonal = bounding_box_diagonal(in.mesh);
    HausdorffOptions sampling;
    sampling.output_resolution = output_resolution;
    sampling.input_resolution = input_resolution;

    // Score everything first: a bad candidate fails the run before any output exists.
    nlohmann::json reports = nlohmann::json::array();
    std::vector<tools::TableRow> rows;
    for (const std::string& candidate : candidates) {
      const cli::CurrentFile scoring(ctx, candidate);
      const QuadMesh mesh = tools::polygon_mesh_from_soup(formats::read_polygon_soup(candidate));
      const tools::TargetEdgeLength s = tools::target_edge_length(s_arg, candidate, diagonal, mesh);
      if (s.source == "candidate mean edge length")
        ctx.warn(candidate + ": no target edge length known (give -s): edge lengths are relative to its own mean");
      const QualityReport r = quality_report(mesh, in.mesh, s.s, sampling);
      nlohmann::json report = formats::new_sidecar("lq.stats/1", ctx.tool(), ctx.argv(),
                                                   {{"target_edge_length", s.s},
                                                    {"target_edge_length_source", s.source},
                                                    {"output_samples", output_resolution},
                                                    {"input_samples", input_resolution}});
      formats::add_input(report, candidate);
      formats::add_input(report, input);
      report["stats"] = formats::quality_json(r, s.s, s.source);
      report["warnings"] = ctx.warnings();
      rows.push_back({candidate, report["stats"]});
      reports.push_back(std::move(report));
    }
    ctx.current_file.clear();
    std::string text;
    if (!table.empty())
      text = tools::report_table(rows, table == "csv" ? tools::TableFormat::Csv : tools::TableFormat::Markdown);
    else
      text = (reports.size() == 1 ? reports[0] : reports).dump(2) + "\n";
    if (output.empty()) {
      std::cout << text << std::flush;
      if (!std::cout) throw IoError(IoError::Kind::Write, "stdout", "cannot write the report");
    } else {
      formats::AtomicFile file(output);
      file.write(text);
      file.commit();
    }
  });
}
