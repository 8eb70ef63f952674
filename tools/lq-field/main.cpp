// lq-field: the scale-aware cross field with integer period jumps (paper §4). Reads
// NAME.normals.ply, writes NAME.field.ply (+ crosses, period jumps, singularity indices) and .json.
#include <cmath>

#include "cli/run_tool.h"
#include "lq/field/compute_cross_field.h"
#include "lq/formats/atomic_file.h"
#include "lq/formats/read_edge_list.h"
#include "lq/formats/stage_io.h"
#include "lq/util/errors.h"

namespace {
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
}  // namespace

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-field", {argv, argv + argc});
  CLI::App app{"Cross field in the filtered tangent planes, with integer period jumps and singularities "
               "(paper §4). Reads a normals stage file (lq.normals/1), writes OUT (lq.field/1) and its .json sidecar."};
  std::string input, output, weights = "uniform", alignment = "none", solver = "miq", features;
  double feature_angle = 40, anisotropy = 0.5, min_curvature = 1.0, curvature_radius = -1, sigma = -1;
  double boundary_sigma = -1;
  lq::FieldOptions defaults;
  double cone_spacing = defaults.cone_spacing;
  int per_step = 1;
  double multiple_rounding = defaults.rounding.multiple_rounding_threshold;
  bool ascii = false, strict = false, no_boundary = false;
  app.add_option("input", input, "Normals stage file NAME.normals.ply (from lq-normals)")->required();
  app.add_option("-o,--output", output, "Output stage file, e.g. NAME.field.ply")->required();
  app.add_option("--weights", weights, "Smoothness weights: uniform (default, as in the paper) or cotan "
                                       "(projected dual cotangent weights, §4.2)")
      ->check(CLI::IsMember({"uniform", "cotan"}));
  app.add_option("--alignment", alignment,
                 "Alignment constraints (§4.3): none (default; boundaries still align), curvature, features or both")
      ->check(CLI::IsMember({"none", "curvature", "features", "both"}));
  app.add_option("--feature-angle", feature_angle, "Sharp feature edges: dihedral angle above this, degrees (default 40)");
  app.add_option("--feature-edges", features,
                 "File of feature edges, one '<vertex> <vertex>' pair (0-based) a line; replaces the dihedral test");
  app.add_option("--anisotropy", anisotropy,
                 "Curvature alignment where |k1-k2|/(|k1|+|k2|) of the shape operator is at least this, in [0,1] (default 0.5)");
  app.add_option("--min-curvature", min_curvature,
                 "... and the larger |k| times the bounding-box diagonal is at least this (default 1; flat areas stay free)");
  app.add_option("--curvature-radius", curvature_radius,
                 "Shape operator neighbourhood radius, model units (default 2σ, the normal filter's ball; 0 = one ring)")->check(cli::non_negative());
  app.add_option("--boundary-sigma", boundary_sigma,
                 "Scale of the boundary turning, model units (default σ: rims that zig-zag below s turn smoothly, "
                 "corners at scale s keep their cones; 0 = every polygon vertex's turn counts)")->check(cli::non_negative());
  app.add_option("--cone-spacing", cone_spacing,
                 "Cancel opposite-sign cone pairs closer than this many s (target edge length from the input's "
                 "sidecar); 0 = off")
      ->capture_default_str()->check(cli::non_negative());
  app.add_flag("--no-boundary-alignment", no_boundary, "Do not align the crosses of boundary faces to the boundary");
  app.add_option("--solver", solver, "miq (default: mixed-integer, greedy rounding, the paper's) or smoothest "
                                     "(globally smoothest field, Knöppel et al. 2013, jumps by rounding; faster)")
      ->check(CLI::IsMember({"miq", "smoothest"}));
  app.add_option("--round-per-step", per_step, "MIQ: period jumps rounded per greedy step (default 1)");
  app.add_option("--multiple-rounding", multiple_rounding,
                 "MIQ: each greedy step also rounds the next period jumps (greedy order) whose value is within "
                 "this of an integer, in [0, 0.5], e.g. 0.1; 0 = one greedy pick per step (classic MIQ)")
      ->capture_default_str();
  app.add_option("--sigma", sigma, "σ of the normals, model units (default: read from the input's sidecar)")->check(cli::non_negative());
  app.add_flag("--strict", strict, "Fail (exit 1) if at σ = 0 the index sum differs from the Euler characteristic");
  app.add_flag("--ascii", ascii, "Write ASCII PLY instead of binary little-endian");
  cli::add_common_flags(app, ctx);

  return cli::run_tool(app, argc, argv, ctx, [&] {
    formats::check_writable(output);
    if (!(feature_angle > 0 && feature_angle < 180)) throw InputError("--feature-angle must be in (0, 180)");
    if (!(anisotropy >= 0 && anisotropy <= 1)) throw InputError("--anisotropy must be in [0, 1]");
    if (per_step < 1) throw InputError("--round-per-step must be at least 1");
    if (!(multiple_rounding >= 0 && multiple_rounding <= 0.5)) throw InputError("--multiple-rounding must be in [0, 0.5]");
    if (!(cone_spacing >= 0) || !std::isfinite(cone_spacing)) throw InputError("--cone-spacing must be >= 0");

    ctx.current_file = input;
    const formats::LoadedStage in = formats::read_stage(input, "lq.normals", 1, ctx.warning_sink());
    const TriMesh mesh = formats::stage_mesh(in.file);
    const Eigen::MatrixX3d normals = in.file.columns(formats::Element::Face, {"lq_nx", "lq_ny", "lq_nz"});
    for (Eigen::Index f = 0; f < normals.rows(); ++f)
      if (!(std::abs(normals.row(f).norm() - 1) < 1e-6))
        throw InputError("face " + std::to_string(f) + ": filtered normal is not a unit vector");
    const nlohmann::json up = in.parameters();
    if (sigma < 0) sigma = up.value("sigma", 0.0);

    FieldOptions options;
    options.weights = weights == "cotan" ? FieldWeights::cotan : FieldWeights::uniform;
    options.solver = solver == "smoothest" ? FieldSolver::smoothest : FieldSolver::miq;
    options.sigma = sigma;
    options.boundary_sigma = boundary_sigma;
    options.edge_length = up.value("target_edge_length", 0.0);
    options.cone_spacing = cone_spacing;
    options.rounding.variables_per_step = per_step;
    options.rounding.multiple_rounding_threshold = multiple_rounding;
    auto& a = options.alignment;
    a.mode = alignment == "curvature" ? FieldAlignment::curvature
             : alignment == "features" ? FieldAlignment::features
             : alignment == "both"     ? FieldAlignment::both
                                       : FieldAlignment::none;
    a.boundary = !no_boundary;
    a.feature_angle_deg = feature_angle;
    a.anisotropy_threshold = anisotropy;
    a.min_curvature = min_curvature;
    a.curvature_radius = curvature_radius;
    if (!features.empty()) {
      ctx.current_file = features;
      a.feature_edges = formats::read_edge_list(features);
      if (a.mode == FieldAlignment::none) a.mode = FieldAlignment::features;
    }
    ctx.current_file = input;
    FieldStats stats;
    const CrossField field = compute_cross_field(mesh, normals, options, ctx.progress(), &stats);
    if (strict && sigma == 0 && stats.index_sum_quarters != 4 * stats.euler_characteristic)
      throw SolverError("index sum " + std::to_string(stats.index_sum_quarters / 4.0) +
                        " differs from the Euler characteristic " + std::to_string(stats.euler_characteristic));

    formats::StageFile file("lq.field/1", mesh);
    file.add_columns(formats::Element::Face, {"lq_nx", "lq_ny", "lq_nz"}, normals, formats::PlyType::Float64);
    if (in.file.has(formats::Element::Face, "lq_sizing"))
      file.add_columns(formats::Element::Face, {"lq_sizing"}, in.file.columns(formats::Element::Face, {"lq_sizing"}),
                       formats::PlyType::Float64);
    file.add_columns(formats::Element::Face, {"lq_cross_x", "lq_cross_y", "lq_cross_z"}, field.direction(),
                     formats::PlyType::Float64);
    Eigen::VectorXd constrained(mesh.n_faces());
    for (Eigen::Index f = 0; f < constrained.size(); ++f) constrained[f] = field.constrained.empty() ? 0 : field.constrained[f];
    file.add_columns(formats::Element::Face, {"lq_constrained"}, constrained, formats::PlyType::UInt8);
    Eigen::VectorXd index = Eigen::VectorXd::Zero(mesh.n_vertices());
    nlohmann::json singular = nlohmann::json::array();
    for (const Singularity& s : field.singularities) {
      index[s.vertex] = s.quarters;
      const auto p = mesh.point(VertexHandle(s.vertex));
      singular.push_back({{"vertex", s.vertex}, {"index", s.quarters / 4.0}, {"position", {p[0], p[1], p[2]}}});
    }
    file.add_columns(formats::Element::Vertex, {"lq_index"}, index, formats::PlyType::Int8);
    file.set_edges(formats::edge_vertex_pairs(mesh));
    Eigen::VectorXd jumps(mesh.n_edges());
    // Raw jumps, not reduced mod 4: the index formula (§4.5) sums them.
    for (Eigen::Index e = 0; e < jumps.size(); ++e) {
      if (std::abs(field.period_jump[e]) > 127) throw SolverError("period jump out of range on edge " + std::to_string(e));
      jumps[e] = field.period_jump[e];
    }
    file.add_columns(formats::Element::Edge, {"lq_period_jump"}, jumps, formats::PlyType::Int8);
    Eigen::VectorXd feature = Eigen::VectorXd::Zero(mesh.n_edges());
    for (size_t e = 0; e < field.feature_edge.size(); ++e) feature[Eigen::Index(e)] = field.feature_edge[e];
    file.add_columns(formats::Element::Edge, {"lq_feature"}, feature, formats::PlyType::UInt8);

    nlohmann::json params = up;  // forward the normals' parameters (s, σ, sizing) for later stages
    params["field"] = {{"weights", weights}, {"alignment", alignment}, {"feature_angle_deg", feature_angle},
                       {"feature_edges", features}, {"anisotropy", anisotropy}, {"min_curvature", min_curvature},
                       {"curvature_radius", curvature_radius}, {"boundary_alignment", !no_boundary},
                       {"solver", solver}, {"round_per_step", per_step},
                       {"multiple_rounding", multiple_rounding}, {"sigma", sigma},
                       {"boundary_sigma", boundary_sigma}, {"cone_spacing", cone_spacing}, {"strict", strict}};
    nlohmann::json side = formats::new_sidecar("lq.field/1", ctx.tool(), ctx.argv(), params);
    formats::add_input(side, input);
    if (!features.empty()) formats::add_input(side, features);
    nlohmann::json by_index = nlohmann::json::object();
    for (const auto& [q, n] : stats.singularities_by_quarters) by_index[std::to_string(q / 4.0)] = n;
    side["stats"] = {{"vertices", stats.vertices}, {"edges", stats.edges}, {"faces", stats.faces},
                     {"boundary_loops", stats.boundary_loops}, {"euler_characteristic", stats.euler_characteristic},
                     {"singularity_count", stats.singularities}, {"singularities_by_index", by_index},
                     {"boundary_singularities", stats.boundary_singularities},
                     {"boundary_corners", stats.boundary_corners},
                     {"index_sum", stats.index_sum_quarters / 4.0},
                     {"effective_euler_characteristic", stats.effective_euler_characteristic},
                     {"worst_index_deviation", stats.worst_index_deviation},
                     {"constrained_faces", stats.constrained_faces}, {"boundary_faces", stats.boundary_faces},
                     {"feature_faces", stats.feature_faces}, {"curvature_faces", stats.curvature_faces},
                     {"feature_edges", stats.feature_edges}, {"integer_variables", stats.integer_variables},
                     {"fixed_jumps", stats.fixed_jumps}, {"rounding_steps", stats.rounding_steps},
                     {"rounding_full_solves", stats.rounding_full_solves},
                     {"solver_iterations", stats.solver_iterations}, {"energy", stats.energy},
                     {"max_deviation_rad", stats.max_deviation}, {"seconds_setup", stats.seconds_setup},
                     {"seconds_alignment", stats.seconds_alignment}, {"seconds_solve", stats.seconds_solve},
                     {"seconds_index", stats.seconds_index}, {"seconds", stats.seconds_total},
                     {"cone_spacing_model_units", stats.spacing}, {"cone_pairs_found", stats.cone_pairs_found},
                     {"cones_cancelled", stats.cones_cancelled}, {"cones_moved", stats.cones_moved},
                     {"nearest_cone_min", stats.nearest_cone_min}, {"nearest_cone_median", stats.nearest_cone_median},
                     {"cones_below_spacing", stats.cones_below_spacing},
                     {"singularities", singular}};
    const std::vector<std::string> problems = field_problems(stats);
    for (const std::string& m : problems) {
      if (ctx.quiet) std::cerr << "lq-field: warning: " << m << "\n";  // a broken result says so even with -q
      ctx.warn(m);
    }
    side["stats"]["warnings"] = problems;
    if (sigma == 0 && stats.index_sum_quarters != 4 * stats.euler_characteristic)
      ctx.warn("index sum " + std::to_string(stats.index_sum_quarters / 4.0) + " differs from χ = " +
               std::to_string(stats.euler_characteristic) + " at σ = 0");
    formats::write_stage(output, file, side, ascii, ctx.warnings());
    ctx.info(std::to_string(stats.singularities) + " singularities, index sum " +
             std::to_string(stats.index_sum_quarters / 4.0) + " (χ = " + std::to_string(stats.euler_characteristic) +
             "), " + std::to_string(stats.seconds_total) + " s");
  });
}
