// lq-relax: element quality by relaxation on the input surface (issue 13). Reads
// NAME.quads.obj/.ply and its sidecar, writes NAME.relaxed.obj, NAME.relaxed.ply and
// NAME.relaxed.json (schema lq.relax/1): the same faces, vertices moved.
#include <filesystem>
#include <iostream>

#include "cli/run_tool.h"
#include "lq/formats/atomic_file.h"
#include "lq/relax/relax_quads.h"
#include "lq/util/errors.h"
#include "relax_inputs.h"
#include "relax_options.h"
#include "relax_outputs.h"

namespace {

std::string summary(const lq::tools::RelaxQuality& q, const lq::relax::RelaxStats& r) {
  return "min scaled Jacobian " + std::to_string(q.before.scaled_jacobian_min) + " -> " +
         std::to_string(q.after.scaled_jacobian_min) + ", inverted quads " + std::to_string(q.before.inverted_quads) +
         " -> " + std::to_string(q.after.inverted_quads) + ", angle deviation mean " +
         std::to_string(q.before.angle_deviation_mean_deg) + " -> " + std::to_string(q.after.angle_deviation_mean_deg) +
         " deg, " + std::to_string(r.seconds) + " s";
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
  tools::add_relax_options(app, options, feature_angle);
  app.add_flag("--ascii", ascii, "Write the .ply as ASCII instead of binary little-endian");
  cli::add_common_flags(app, ctx);

  return cli::run_tool(app, argc, argv, ctx, [&] {
    // Warnings go to stderr even with -q (and to stats.warnings).
    auto warn = [&](const std::string& m) {
      ctx.warn(m);
      if (ctx.quiet) std::cerr << ctx.tool() << ": warning: " << m << "\n";
    };
    if (std::filesystem::path(output).extension() != ".obj")
      throw InputError("--output must end in .obj (e.g. NAME.relaxed.obj)");
    formats::check_writable(output);

    ctx.info("reading " + input);
    const tools::RelaxInputs in = tools::read_relax_inputs(input, mesh_override, ctx.current_file);
    for (const auto& w : in.warnings) warn(w);
    options.feature_angle_deg = feature_angle != -1 ? feature_angle : in.feature_angle_deg;
    relax::RelaxStats stats;
    const QuadMesh relaxed = relax::relax_quads(in.quads, in.mesh.mesh, in.s, options, ctx.progress(), &stats, in.sizing);

    ctx.info("quality figures");
    const tools::RelaxQuality quality = tools::measure_quality(in, relaxed);
    if (quality.after.other_faces > 0)
      warn(std::to_string(quality.after.other_faces) + " faces are not quads: they are kept and their vertices did not move");
    if (quality.after.inverted_quads > 0)
      warn(std::to_string(quality.after.inverted_quads) + " quads are still inverted (scaled Jacobian <= 0) after relaxation");
    tools::write_relax_outputs(output, input, ascii, in, relaxed, options, stats, quality, ctx);
    ctx.info(summary(quality, stats));
  });
}
