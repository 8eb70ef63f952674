// lq-smooth: explicit Laplacian smoothing of a triangle mesh, the pre-smoothing baseline of paper
// §7 Fig. 10 (its output feeds the σ = 0 pipeline, i.e. stock Mixed-Integer Quadrangulation).
#include <map>

#include "cli/option_names.h"
#include "cli/run_tool.h"
#include "lq/formats/atomic_file.h"
#include "lq/formats/read_mesh.h"
#include "lq/formats/write_triangle_mesh.h"
#include "lq/mesh/mesh_from_soup.h"
#include "lq/smooth/laplacian_smoothing.h"
#include "lq/util/errors.h"

namespace {

const std::map<std::string, lq::LaplacianSmoothingOptions::Weights>& weight_names() {
  using Weights = lq::LaplacianSmoothingOptions::Weights;
  static const std::map<std::string, Weights> names{{"uniform", Weights::Uniform}, {"cotan", Weights::Cotan}};
  return names;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-smooth", {argv, argv + argc});
  CLI::App app{"Explicit Laplacian smoothing (x_i += λ (weighted one-ring mean − x_i), all vertices at once), "
               "boundary vertices fixed: the pre-smoothing baseline of paper Fig. 10. Writes OUT as OBJ or PLY "
               "(by its extension), same vertices and faces as the validated input, new positions."};
  std::string input, output;
  bool ascii = false;
  // Each option is bound to its LaplacianSmoothingOptions member, so the default --help shows is the struct's.
  LaplacianSmoothingOptions options;
  app.add_option("input", input, "Input triangle mesh (.obj, .ply, .off, .stl)")->required();
  app.add_option("-o,--output", output, "Output mesh, .obj or .ply")->required();
  app.add_option("--iterations", options.iterations, "Number of smoothing steps (>= 0; 0 copies the validated input)")
      ->required();
  cli::add_enum_option(app, "--weights", options.weights, weight_names(),
                       "uniform (umbrella) or cotan (clamped cotangent weights, recomputed each step)");
  app.add_option("--lambda", options.lambda, "Step size λ in (0, 1]")->capture_default_str();
  cli::add_clearing_flag(app, "--move-boundary", options.fix_boundary,
                         "Smooth boundary vertices too (default: they stay fixed)");
  app.add_flag("--ascii", ascii, "Write ASCII PLY instead of binary little-endian (PLY output only)");
  cli::add_common_flags(app, ctx);

  return cli::run_tool(app, argc, argv, ctx, [&] {
    // Validate everything before reading or creating anything.
    const formats::MeshFormat format = formats::mesh_format_for(output);
    formats::check_writable(output);
    if (options.iterations < 0) throw InputError("--iterations must be >= 0");
    if (!(options.lambda > 0 && options.lambda <= 1)) throw InputError("--lambda must be in (0, 1]");

    ctx.current_file = input;
    const formats::InputMesh in = formats::read_mesh(input, {}, ctx.warning_sink());
    LaplacianSmoothingStats r;
    const Eigen::MatrixX3d positions = laplacian_smoothing(in.mesh, options, ctx.progress(), &r);

    const std::string weights = cli::name_of(weight_names(), options.weights);
    const std::string comment = "lq-smooth " + std::to_string(options.iterations) + " iterations, " + weights +
                                " weights, lambda " + std::to_string(options.lambda) + ", from " + input;
    formats::AtomicFile file(output);
    file.write(formats::triangle_mesh_bytes(positions, face_indices(in.mesh), format, ascii, comment));
    file.commit();
    ctx.info(std::to_string(r.iterations) + " iterations (" + weights + "), " + std::to_string(r.fixed_vertices) +
             " boundary vertices fixed, mean displacement " + std::to_string(r.mean_displacement) + ", max " +
             std::to_string(r.max_displacement) + ", " + std::to_string(r.seconds) + " s");
  });
}
