// lq-smooth: explicit Laplacian smoothing of a triangle mesh, the pre-smoothing baseline of paper
// §7 Fig. 10 (its output feeds the σ = 0 pipeline, i.e. stock Mixed-Integer Quadrangulation).
#include "cli/run_tool.h"
#include "lq/formats/atomic_file.h"
#include "lq/formats/read_mesh.h"
#include "lq/formats/write_triangle_mesh.h"
#include "lq/mesh/mesh_from_soup.h"
#include "lq/smooth/laplacian_smoothing.h"
#include "lq/util/errors.h"

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-smooth", {argv, argv + argc});
  CLI::App app{"Explicit Laplacian smoothing (x_i += λ (weighted one-ring mean − x_i), all vertices at once), "
               "boundary vertices fixed: the pre-smoothing baseline of paper Fig. 10. Writes OUT as OBJ or PLY "
               "(by its extension), same vertices and faces as the validated input, new positions."};
  std::string input, output, weights = "uniform";
  int iterations = 0;
  double lambda = 0.5;
  bool ascii = false, move_boundary = false;
  app.add_option("input", input, "Input triangle mesh (.obj, .ply, .off, .stl)")->required();
  app.add_option("-o,--output", output, "Output mesh, .obj or .ply")->required();
  app.add_option("--iterations", iterations, "Number of smoothing steps (>= 0; 0 copies the validated input)")
      ->required();
  app.add_option("--weights", weights, "uniform (umbrella) or cotan (clamped cotangent weights, recomputed each step)")
      ->check(CLI::IsMember({"uniform", "cotan"}));
  app.add_option("--lambda", lambda, "Step size λ in (0, 1] (default 0.5)");
  app.add_flag("--move-boundary", move_boundary, "Smooth boundary vertices too (default: they stay fixed)");
  app.add_flag("--ascii", ascii, "Write ASCII PLY instead of binary little-endian (PLY output only)");
  cli::add_common_flags(app, ctx);

  return cli::run_tool(app, argc, argv, ctx, [&] {
    // Validate everything before reading or creating anything.
    const formats::MeshFormat format = formats::mesh_format_for(output);
    formats::check_writable(output);
    if (iterations < 0) throw InputError("--iterations must be >= 0");
    if (!(lambda > 0 && lambda <= 1)) throw InputError("--lambda must be in (0, 1]");

    ctx.current_file = input;
    const formats::InputMesh in = formats::read_mesh(input, {}, ctx.warning_sink());
    LaplacianSmoothingOptions options;
    options.iterations = iterations;
    options.lambda = lambda;
    options.weights = weights == "cotan" ? LaplacianSmoothingOptions::Weights::Cotan
                                         : LaplacianSmoothingOptions::Weights::Uniform;
    options.fix_boundary = !move_boundary;
    const LaplacianSmoothingResult r = laplacian_smoothing(in.mesh, options, ctx.progress());

    const std::string comment = "lq-smooth " + std::to_string(iterations) + " iterations, " + weights +
                                " weights, lambda " + std::to_string(lambda) + ", from " + input;
    formats::AtomicFile file(output);
    file.write(formats::triangle_mesh_bytes(r.positions, face_indices(in.mesh), format, ascii, comment));
    file.commit();
    ctx.info(std::to_string(r.iterations) + " iterations (" + weights + "), " + std::to_string(r.fixed_vertices) +
             " boundary vertices fixed, mean displacement " + std::to_string(r.mean_displacement) + ", max " +
             std::to_string(r.max_displacement) + ", " + std::to_string(r.seconds) + " s");
  });
}
