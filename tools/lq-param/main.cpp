// lq-param: the scale-aware integer-grid parametrization (paper §5). Reads NAME.field.ply, writes
// NAME.param.ply (+ per-corner uv, flipped flags, seams) and NAME.param.json.
#include <algorithm>
#include <cmath>
#include <iostream>

#include "cli/run_tool.h"
#include "lq/formats/atomic_file.h"
#include "lq/formats/read_edge_list.h"
#include "lq/formats/stage_io.h"
#include "lq/param/compute_parametrization.h"
#include "lq/param/feature_constraints.h"
#include "lq/util/errors.h"

namespace {

//! The cross field of a field stage file, in the core's terms: w0 becomes the reference (θ = 0).
lq::CrossField field_from_stage(const lq::formats::StageFile& file, const lq::TriMesh& mesh) {
  using lq::formats::Element;
  lq::CrossField field;
  field.normals = file.columns(Element::Face, {"lq_nx", "lq_ny", "lq_nz"});
  field.reference = file.columns(Element::Face, {"lq_cross_x", "lq_cross_y", "lq_cross_z"});
  field.theta = Eigen::VectorXd::Zero(mesh.n_faces());
  for (Eigen::Index f = 0; f < field.reference.rows(); ++f) {
    const Eigen::Vector3d w = field.reference.row(f), n = field.normals.row(f);
    if (!(std::abs(w.norm() - 1) < 1e-6 && std::abs(w.dot(n)) < 1e-6))
      throw lq::InputError("face " + std::to_string(f) + ": the cross is not a unit vector in the filtered tangent plane");
  }
  const Eigen::MatrixX2i pairs = file.edges();
  if (pairs.rows() != Eigen::Index(mesh.n_edges()))
    throw lq::InputError("edge element has " + std::to_string(pairs.rows()) + " edges, the mesh has " +
                         std::to_string(mesh.n_edges()));
  std::vector<char> reversed;
  const std::vector<int> edge = lq::formats::match_edges(mesh, pairs, reversed, "");
  const Eigen::VectorXd jumps = file.columns(Element::Edge, {"lq_period_jump"});
  field.period_jump.assign(mesh.n_edges(), 0);
  for (size_t k = 0; k < edge.size(); ++k) field.period_jump[edge[k]] = reversed[k] ? -int(jumps[k]) : int(jumps[k]);
  const Eigen::VectorXd index = file.columns(Element::Vertex, {"lq_index"});
  for (Eigen::Index v = 0; v < index.size(); ++v)
    if (index[v] != 0) field.singularities.push_back({int(v), int(index[v])});
  if (file.has(Element::Edge, "lq_feature")) {
    const Eigen::VectorXd feature = file.columns(Element::Edge, {"lq_feature"});
    field.feature_edge.assign(mesh.n_edges(), 0);
    for (size_t k = 0; k < edge.size(); ++k) field.feature_edge[edge[k]] = feature[k] != 0;
  }
  field.constrained.assign(mesh.n_faces(), 0);
  if (file.has(Element::Face, "lq_constrained")) {
    const Eigen::VectorXd c = file.columns(Element::Face, {"lq_constrained"});
    for (Eigen::Index f = 0; f < c.size(); ++f) field.constrained[f] = c[f] != 0;
  }
  return field;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lq;
  cli::ToolContext ctx("lq-param", {argv, argv + argc});
  CLI::App app{"Integer-grid map guided by the cross field, measured in the filtered tangent planes (paper §5). "
               "Reads a field stage file (lq.field/1), writes OUT (lq.param/1) and its .json sidecar."};
  std::string input, output, features;
  double s = 0;
  int stiffening = 0, per_step = 1;
  bool ascii = false, no_boundary = false, no_repair = false, separate_cones = false;
  app.add_option("input", input, "Field stage file NAME.field.ply (from lq-field)")->required();
  app.add_option("-o,--output", output, "Output stage file, e.g. NAME.param.ply")->required();
  auto* s_opt = app.add_option("-s,--target-edge-length", s,
                               "Target edge length s, model units: one integer step of (u,v) (default: the s "
                               "lq-normals recorded; a sizing field in the input overrides it per face)");
  app.add_option("--stiffening", stiffening,
                 "Iterations of Bommes 2009's stiffening (re-weighting distorted faces) against fold-overs the "
                 "filtering did not ask for (default 0, as in the paper)");
  app.add_option("--feature-edges", features,
                 "File of feature edges, one '<vertex> <vertex>' pair (0-based) a line, put on integer iso-lines");
  app.add_flag("--no-boundary-alignment", no_boundary, "Do not put boundary edges on integer iso-lines");
  app.add_flag("--no-repair", no_repair,
               "Skip the injectivity repair after rounding (untangling of the faces not in their target "
               "orientation, with the integers fixed): write the rounded map as it is");
  app.add_option("--round-per-step", per_step, "Integer variables rounded per greedy step (default 1)");
  app.add_flag("--separate-cones", separate_cones,
               "Keep nearby singular vertices off one integer point while rounding (each such pair's "
               "last integers rounded jointly to the cheapest point apart; experimental: it avoids "
               "most collisions, but the repair does not always recover the folds it adds)");
  app.add_flag("--ascii", ascii, "Write ASCII PLY instead of binary little-endian");
  cli::add_common_flags(app, ctx);

  return cli::run_tool(app, argc, argv, ctx, [&] {
    formats::check_writable(output);
    if (s_opt->count() && !(s > 0 && std::isfinite(s))) throw InputError("--target-edge-length must be positive");
    if (stiffening < 0) throw InputError("--stiffening must be non-negative");
    if (per_step < 1) throw InputError("--round-per-step must be at least 1");

    ctx.current_file = input;
    const formats::LoadedStage in = formats::read_stage(input, "lq.field", 1, ctx.warning_sink());
    const TriMesh mesh = formats::stage_mesh(in.file);
    const CrossField field = field_from_stage(in.file, mesh);
    const nlohmann::json up = in.parameters();
    ParamOptions options;
    options.edge_length = s_opt->count() ? s : up.value("target_edge_length", 0.0);
    if (in.file.has(formats::Element::Face, "lq_sizing"))
      options.sizing = in.file.columns(formats::Element::Face, {"lq_sizing"}).col(0);
    if (!(options.edge_length > 0) && options.sizing.size() == 0)
      throw InputError("no target edge length: the sidecar records none; give --target-edge-length");
    options.stiffening_iterations = stiffening;
    options.align_boundary = !no_boundary;
    options.repair = !no_repair;
    options.solver.variables_per_step = per_step;
    options.separate_cones = separate_cones;
    // The feature edges the field aligned to go on integer iso-lines (paper §5, MIQ constraints).
    for (size_t e = 0; e < field.feature_edge.size(); ++e)
      if (field.feature_edge[e]) {
        const auto h = mesh.halfedge_handle(EdgeHandle(int(e)), 0);
        options.feature_edges.emplace_back(mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx());
      }
    if (!features.empty()) {
      ctx.current_file = features;
      for (const auto& e : formats::read_edge_list(features)) options.feature_edges.emplace_back(e[0], e[1]);
      ctx.current_file = input;
    }
    // Drop only the feature edges whose iso-lines conflict, each with its reason.
    const size_t features_given = options.feature_edges.size();
    for (const DroppedFeatureEdge& d :
         conflicting_feature_edges(mesh, field, options.feature_edges, options.min_cosine, options.align_boundary)) {
      ctx.warn("feature edge (" + std::to_string(d.from) + "," + std::to_string(d.to) + ") dropped: " + d.reason);
      options.feature_edges.erase(std::remove_if(options.feature_edges.begin(), options.feature_edges.end(),
                                                 [&](const std::pair<int, int>& p) {
                                                   return (p.first == d.from && p.second == d.to) ||
                                                          (p.first == d.to && p.second == d.from);
                                                 }),
                                  options.feature_edges.end());
    }
    ParamStats stats;
    Parametrization param;
    try {
      param = compute_parametrization(mesh, field, options, ctx.progress(), &stats);
    } catch (const SolverError& e) {
      // Feature iso-line constraints can contradict the seams' integer translations (e.g. two
      // feature lines meeting at a non-singular corner); the map without them is still useful.
      if (options.feature_edges.empty()) throw;
      ctx.warn(std::string("feature edges could not all be put on integer iso-lines (") + e.what() +
               "); solved again without feature constraints");
      options.feature_edges.clear();
      stats = ParamStats();
      param = compute_parametrization(mesh, field, options, ctx.progress(), &stats);
    }

    formats::StageFile file("lq.param/1", mesh);
    file.add_columns(formats::Element::Face, {"lq_nx", "lq_ny", "lq_nz"}, field.normals, formats::PlyType::Float64);
    file.add_list(formats::Element::Face, "lq_corner_uv", param.corner_uv, formats::PlyType::Float64);
    // Forwarded so that lq-extract can compare each quad edge with the length asked where it lies.
    if (options.sizing.size())
      file.add_columns(formats::Element::Face, {"lq_sizing"}, options.sizing, formats::PlyType::Float64);
    Eigen::VectorXd flipped(mesh.n_faces()), seam(mesh.n_edges());
    for (Eigen::Index f = 0; f < flipped.size(); ++f) flipped[f] = param.flipped[f];
    for (Eigen::Index e = 0; e < seam.size(); ++e) seam[e] = param.seam[e];
    file.add_columns(formats::Element::Face, {"lq_flipped"}, flipped, formats::PlyType::UInt8);
    file.set_edges(formats::edge_vertex_pairs(mesh));
    file.add_columns(formats::Element::Edge, {"lq_seam"}, seam, formats::PlyType::UInt8);

    nlohmann::json params = up;
    params["target_edge_length"] = options.edge_length;
    params["param"] = {{"target_edge_length", options.edge_length}, {"stiffening", stiffening},
                       {"feature_edges_file", features}, {"feature_edges", options.feature_edges.size()}, {"boundary_alignment", !no_boundary}, {"round_per_step", per_step}, {"repair", !no_repair}, {"separate_cones", separate_cones},
                       {"sizing", options.sizing.size() > 0}};
    nlohmann::json side = formats::new_sidecar("lq.param/1", ctx.tool(), ctx.argv(), params);
    formats::add_input(side, input);
    if (!features.empty()) formats::add_input(side, features);
    if (in.sidecar.is_object() && in.sidecar.contains("stats"))
      side["field_stats"] = {{"singularity_count", in.sidecar["stats"].value("singularity_count", -1)},
                             {"index_sum", in.sidecar["stats"].value("index_sum", 0.0)}};
    side["stats"] = {{"feature_edges_given", features_given}, {"feature_edges_kept", options.feature_edges.size()},
                     {"vertex_copies", stats.vertex_copies}, {"seam_edges", stats.seam_edges},
                     {"cut_edges", stats.cut_edges}, {"seam_chains", stats.seam_chains},
                     {"singularities", stats.singularities}, {"integer_variables", stats.integer_variables},
                     {"constraints", stats.constraints}, {"rounding_steps", stats.rounding_steps},
                     {"full_solves", stats.full_solves}, {"energy", stats.energy},
                     {"relative_energy", stats.relative_energy}, {"relaxed_energy", stats.relaxed_energy},
                     {"flipped", stats.flipped}, {"flipped_intended", stats.flipped_intended},
                     {"flipped_other", stats.flipped_other}, {"reversed_crosses", stats.reversed_crosses},
                     {"max_constraint_residual", stats.max_constraint_residual}, {"uv_extent", stats.uv_extent},
                     {"stiffening_done", stats.stiffening_done}, {"degenerate", stats.degenerate},
                     {"degenerate_faces", stats.degenerate_faces}, {"pinned_variables", stats.pinned_variables},
                     {"nearby_cone_pairs", stats.nearby_cone_pairs}, {"cones_on_one_point", stats.cones_on_one_point},
                     {"cone_rejections", stats.cone_rejections}, {"cones_kept_apart", stats.cones_kept_apart}, {"warnings", stats.warnings},
                     {"seconds_setup", stats.seconds_setup}, {"seconds_solve", stats.seconds_solve},
                     {"seconds", stats.seconds},
                     {"repair_accepted", stats.repair.accepted}, {"repair_bad_before", stats.repair.bad_before},
                     {"repair_bad_after", stats.repair.bad_after},
                     {"repair_flipped_other_before", stats.repair.unintended_before},
                     {"repair_flipped_other_after", stats.repair.unintended_after},
                     {"repair_rounds", stats.repair.rounds}, {"repair_outer_iterations", stats.repair.outer_iterations},
                     {"repair_newton_iterations", stats.repair.newton_iterations},
                     {"repair_region_vertices", stats.repair.region_vertices}, {"repair_epsilon", stats.repair.epsilon},
                     {"repair_seconds", stats.repair.seconds}};
    // A broken result is said even with -q: the figures prove it, and exit 0 would hide it.
    for (const std::string& w : stats.warnings) std::cerr << ctx.tool() << ": warning: " << w << "\n";
    formats::write_stage(output, file, side, ascii, ctx.warnings());
    ctx.info(std::to_string(stats.integer_variables) + " integer variables, " + std::to_string(stats.flipped) +
             " flipped (" + std::to_string(stats.flipped_intended) + " intended), residual " +
             std::to_string(stats.max_constraint_residual) + ", " + std::to_string(stats.seconds) + " s");
  });
}
