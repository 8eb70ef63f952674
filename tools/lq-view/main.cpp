// lq-view: one self-contained HTML page showing the stages of a run (input mesh, filtered normals,
// cross field and singularities, parametrization checkerboard, quad mesh and irregular vertices).
#include "cli/run_tool.h"
#include "lq/formats/atomic_file.h"
#include "view_page.h"

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-view", {argv, argv + argc});
  CLI::App app{"Write one self-contained HTML page (three.js inlined, no network needed) showing the layers of a "
               "run, each toggled in the page, with orbit controls: the input mesh, the filtered normals, the "
               "cross field with singularities coloured by index, the parametrization as a checkerboard with "
               "flipped triangles in red, the quad mesh with irregular vertices. Every layer is optional; the "
               "stage files must be of one run (same mesh). scripts/render-png turns the page into a PNG."};
  view::ViewInputs in;
  std::string output, three_dir;
  app.add_option("--input", in.input, "Input triangle mesh (.obj .ply .off .stl) or any stage .ply");
  app.add_option("--normals", in.normals, "NAME.normals.ply (lq-normals)");
  app.add_option("--field", in.field, "NAME.field.ply (lq-field)");
  app.add_option("--param", in.param, "NAME.param.ply (lq-param)");
  app.add_option("--quads", in.quads, "NAME.quads.obj or .ply (lq-extract, or any polygon mesh)");
  app.add_option("-o,--output", output, "Output page, e.g. NAME.view.html")->required();
  app.add_option("--title", in.title, "Page title (default: the first file's name)");
  app.add_option("--max-glyphs", in.max_glyphs,
                 "Draw at most this many normal / cross glyphs; beyond it faces are subsampled")
      ->capture_default_str();
  app.add_option("--three-dir", three_dir,
                 "The three npm package folder (default: $LQ_THREE_DIR, else scripts/viewer/node_modules/three "
                 "of this checkout, installed by scripts/install-viewer-deps)");
  cli::add_common_flags(app, ctx);

  return cli::run_tool(app, argc, argv, ctx, [&] {
    formats::check_writable(output);
    const view::ViewAssets assets = view::load_assets(view::find_three_dir(three_dir));
    const std::string page = view::view_page(in, assets, ctx.warning_sink(), ctx.current_file);
    formats::AtomicFile file(output);
    file.write(page);
    file.commit();
    ctx.info("wrote " + output + " (" + std::to_string(page.size() / 1024) + " KiB)");
  });
}
