#include "lq/field/compute_cross_field.h"

#include <chrono>
#include <cmath>
#include <string>

#include "lq/field/boundary_turning.h"
#include "lq/field/cone_spacing.h"
#include "lq/field/gaussian_curvature.h"
#include "lq/field/miq_field.h"
#include "lq/field/period_jumps.h"
#include "lq/field/reference_frames.h"
#include "lq/field/singularity_index.h"
#include "lq/field/smoothest_field.h"
#include "lq/field/transport_angle.h"
#include "lq/mesh/face_geometry.h"
#include "lq/util/errors.h"

namespace lq {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int count_boundary_loops(const TriMesh& mesh) {
  std::vector<char> seen(mesh.n_halfedges(), 0);
  int loops = 0;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || seen[h.idx()]) continue;
    ++loops;
    for (HalfedgeHandle g = h; !seen[g.idx()]; g = mesh.next_halfedge_handle(g)) seen[g.idx()] = 1;
  }
  return loops;
}

// Refuses what the field cannot use (InputError); returns the number of isolated vertices. The
// curvature and index walks need one fan of faces per vertex; OpenMesh admits vertices with
// several boundary fans (lq::formats::read_mesh refuses or splits them).
int check_input(const TriMesh& mesh, const Eigen::MatrixX3d& filtered_normals,
                const FieldOptions& options) {
  const int nf = static_cast<int>(mesh.n_faces());
  if (nf == 0) throw InputError("cross field: the mesh has no faces");
  if (filtered_normals.rows() != nf)
    throw InputError("cross field: " + std::to_string(filtered_normals.rows()) +
                     " filtered normals for " + std::to_string(nf) + " faces");
  if (!(options.sigma >= 0) || !std::isfinite(options.sigma))
    throw InputError("cross field: sigma must be finite and >= 0");
  int isolated = 0;
  for (auto v : mesh.vertices()) {
    if (mesh.is_isolated(v)) {
      ++isolated;
      continue;
    }
    int boundary_out = 0;
    for (auto h : mesh.voh_range(v)) boundary_out += mesh.is_boundary(h) ? 1 : 0;
    if (boundary_out > 1)
      throw InputError("cross field: vertex " + std::to_string(v.idx()) + " is non-manifold (" +
                       std::to_string(boundary_out) + " fans of faces)");
  }
  return isolated;
}

Eigen::MatrixX3d unit_normals(const Eigen::MatrixX3d& filtered_normals) {
  const int nf = static_cast<int>(filtered_normals.rows());
  Eigen::MatrixX3d normals(nf, 3);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d n = filtered_normals.row(f).transpose();
    const double len = n.norm();
    if (!std::isfinite(len) || len < 1e-12)
      throw InputError("cross field: filtered normal of face " + std::to_string(f) +
                       " is zero or not finite");
    normals.row(f) = (n / len).transpose();
  }
  return normals;
}

void record_alignment(const AlignmentConstraints& align, FieldStats& st) {
  st.boundary_faces = align.boundary_faces;
  st.feature_faces = align.feature_faces;
  st.curvature_faces = align.curvature_faces;
  st.curvature_yielded = align.curvature_yielded;
  st.curvature_small_patch = align.curvature_small_patch;
  st.constrained_faces = align.boundary_faces + align.feature_faces + align.curvature_faces;
  for (char c : align.feature_edge) st.feature_edges += c ? 1 : 0;
  st.feature_spurs = align.spurs.spurs;
  st.feature_spur_edges = align.spurs.edges_dropped;
  st.feature_wedges_left = align.spurs.wedges_left;
  st.feature_spurs_trimmed = align.spurs.trimmed;
}

// The angles and period jumps of the field by the chosen solver.
void solve_angles(const TriMesh& mesh, const Eigen::VectorXd& kappa, const Eigen::VectorXd& weights,
                  const AlignmentConstraints& align, const FieldOptions& options,
                  const Progress& progress, CrossField& field, FieldStats& st) {
  switch (options.solver) {
    case FieldSolver::Miq: {
      MiqFieldResult r = miq_field(mesh, kappa, weights, align.constrained, align.theta,
                                   options.rounding, progress);
      field.theta = std::move(r.theta);
      field.period_jump = std::move(r.period_jump);
      st.integer_variables = r.integer_variables;
      st.fixed_jumps = r.fixed_jumps;
      st.rounding_steps = r.solver.rounding_steps;
      st.rounding_full_solves = r.solver.full_solves;
      break;
    }
    case FieldSolver::Smoothest: {
      SmoothestFieldInfo info;
      field.theta = smoothest_field(mesh, kappa, weights, face_areas(mesh), align.constrained,
                                    align.theta, progress, &info);
      field.period_jump = round_period_jumps(mesh, field.theta, kappa);
      st.solver_iterations = info.iterations;
      break;
    }
  }
}

// The vertex indices of the field, after the cone spacing step when it is on (which may move the
// field's angles and jumps).
VertexIndices field_indices(const TriMesh& mesh, const Eigen::VectorXd& kappa,
                            const Eigen::VectorXd& weights, const AlignmentConstraints& align,
                            const BoundaryTurning& turning, const Eigen::VectorXd& K, bool move_unforced,
                            const Progress& progress, CrossField& field, FieldStats& st) {
  VertexIndices idx = vertex_indices(mesh, field.normals, field.reference, field.theta, kappa,
                                     field.period_jump, K, &turning.filtered);
  if (st.spacing > 0) {
    report(progress, 0.92, "field: cone spacing");
    ConeSpacingOptions spacing;
    spacing.spacing = st.spacing;
    spacing.move_unforced = move_unforced;
    const ConeSpacingResult r = cancel_close_cone_pairs(mesh, kappa, weights, align.constrained, idx.quarters,
                                                        field.theta, field.period_jump, spacing, &K);
    st.cones_moved_unforced = r.unforced_moved;
    st.cone_pairs_found = r.pairs_found;
    st.cones_cancelled = 2 * r.pairs_cancelled;
    st.cones_moved = r.cones_moved;
    if (r.pairs_cancelled > 0 || r.cones_moved > 0)
      idx = vertex_indices(mesh, field.normals, field.reference, field.theta, kappa, field.period_jump, K,
                           &turning.filtered);
  }
  return idx;
}

// Cones closer than the spacing to their nearest cone whose pair with it is not forced.
int count_unforced_crowded_cones(const TriMesh& mesh, const std::vector<Singularity>& cones,
                                 const std::vector<ClosePair>& pairs) {
  int n = 0;
  for (const Singularity& c : cones) {
    const ClosePair* nearest = nullptr;
    double best = 0;
    for (const ClosePair& p : pairs) {
      if (p.a != c.vertex && p.b != c.vertex) continue;
      const auto q = mesh.point(VertexHandle(p.a == c.vertex ? p.b : p.a)) - mesh.point(VertexHandle(c.vertex));
      if (!nearest || q.norm() < best) { nearest = &p; best = q.norm(); }
    }
    n += nearest && !nearest->forced ? 1 : 0;
  }
  return n;
}

// Energy, deviation, the singularities and their spacing figures.
void record_singularities(const TriMesh& mesh, const Eigen::VectorXd& kappa,
                          const Eigen::VectorXd& weights, const Eigen::VectorXd& K, const VertexIndices& idx,
                          CrossField& field, FieldStats& st) {
  const Eigen::VectorXd gamma = field_deviation(mesh, field.theta, kappa, field.period_jump);
  for (auto e : mesh.edges()) {
    st.energy += weights[e.idx()] * gamma[e.idx()] * gamma[e.idx()];
    st.max_deviation = std::max(st.max_deviation, std::abs(gamma[e.idx()]));
  }
  for (auto v : mesh.vertices()) {
    const int q = idx.quarters[v.idx()];
    st.index_sum_quarters += q;
    if (q == 0) continue;
    field.singularities.push_back({v.idx(), q});
    st.singularities_by_quarters[q]++;
    if (mesh.is_boundary(v)) ++st.boundary_singularities;
  }
  st.singularities = static_cast<int>(field.singularities.size());
  if (st.unit > 0) {
    const NearestConeDistances nd = nearest_cone_distances(mesh, field.singularities, st.unit,
                                                            st.spacing > 0 ? st.spacing : st.unit);
    st.nearest_cone_min = nd.min;
    st.nearest_cone_median = nd.median;
    st.cones_below_spacing = nd.below;
    st.close_pairs = close_cone_pairs(mesh, K, field.singularities, st.unit, st.spacing > 0 ? st.spacing : st.unit);
    st.cones_below_spacing_unforced = count_unforced_crowded_cones(mesh, field.singularities, st.close_pairs);
  }
  st.worst_index_deviation = idx.worst_deviation;
}
}  // namespace

const char* to_string(FieldSolver solver) {
  switch (solver) {
    case FieldSolver::Miq: return "miq";
    case FieldSolver::Smoothest: return "smoothest";
  }
  return "?";
}

CrossField compute_cross_field(const TriMesh& mesh, const Eigen::MatrixX3d& filtered_normals,
                               const FieldOptions& options, const Progress& progress,
                               FieldStats* stats) {
  const auto t_total = Clock::now();
  const int isolated = check_input(mesh, filtered_normals, options);
  const int nf = static_cast<int>(mesh.n_faces());
  FieldStats st;
  CrossField field;
  field.normals = unit_normals(filtered_normals);

  report(progress, 0.0, "field: setup");
  auto t = Clock::now();
  field.reference = reference_directions(mesh, field.normals);
  const Eigen::VectorXd kappa = transport_angles(mesh, field.normals, field.reference);
  const Eigen::VectorXd weights = smoothness_weights(mesh, field.normals, options.weights);
  st.seconds_setup = since(t);

  t = Clock::now();
  const double boundary_sigma = options.boundary_sigma >= 0 ? options.boundary_sigma : options.sigma;
  const BoundaryTurning turning = boundary_turning(mesh, field.normals, boundary_sigma);
  st.boundary_corners = turning.corners;
  const AlignmentConstraints align = alignment_constraints(mesh, field.normals, field.reference, options.alignment,
                                                           options.sigma, progress, &turning.edge_rotation);
  field.constrained = align.constrained;
  field.feature_edge = align.feature_edge;
  record_alignment(align, st);
  st.seconds_alignment = since(t);

  t = Clock::now();
  solve_angles(mesh, kappa, weights, align, options, progress, field, st);
  st.seconds_solve = since(t);

  report(progress, 0.9, "field: singularities");
  t = Clock::now();
  const Eigen::VectorXd K = gaussian_curvature(mesh, field.normals, &turning.filtered);
  st.unit = options.edge_length > 0 ? options.edge_length : 2 * options.sigma;
  st.spacing = options.cone_spacing * st.unit;
  const VertexIndices idx = field_indices(mesh, kappa, weights, align, turning, K, options.move_unforced_cones,
                                         progress, field, st);
  record_singularities(mesh, kappa, weights, K, idx, field, st);
  st.effective_euler_characteristic = K.sum() / (2.0 * M_PI);
  st.seconds_index = since(t);

  st.vertices = static_cast<int>(mesh.n_vertices()) - isolated;  // isolated ones are no surface
  st.edges = static_cast<int>(mesh.n_edges());
  st.faces = nf;
  st.euler_characteristic = st.vertices - st.edges + st.faces;
  st.boundary_loops = count_boundary_loops(mesh);
  st.seconds = since(t_total);
  report(progress, 1.0, "field: done");
  if (stats) *stats = st;
  return field;
}

}  // namespace lq
