#include "lq/field/alignment_constraints.h"

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "lq/field/feature_edges.h"
#include "lq/field/principal_curvature.h"
#include "lq/field/smoothest_field.h"
#include "lq/field/transport_angle.h"
#include "lq/mesh/face_geometry.h"
#include "lq/util/errors.h"

namespace lq {
namespace {

// Angle from a to b modulo a quarter turn, in [-pi/4, pi/4).
double cross_angle(double a, double b) {
  const double q = M_PI / 2;
  double d = std::fmod(b - a + M_PI / 4, q);
  if (d < 0) d += q;
  return d - M_PI / 4;
}

}  // namespace

const char* to_string(FieldAlignment alignment) {
  switch (alignment) {
    case FieldAlignment::None: return "none";
    case FieldAlignment::Curvature: return "curvature";
    case FieldAlignment::Features: return "features";
    case FieldAlignment::Both: return "both";
  }
  return "?";
}

namespace {

void check_options(const AlignmentOptions& options) {
  if (!(options.anisotropy_threshold >= 0 && options.anisotropy_threshold <= 1))
    throw InputError("anisotropy threshold must be in [0, 1], got " +
                     std::to_string(options.anisotropy_threshold));
  if (!(options.min_curvature >= 0) || !std::isfinite(options.min_curvature))
    throw InputError("min curvature must be finite and >= 0");
  if (!(options.curvature_yield_deg >= 0) || !std::isfinite(options.curvature_yield_deg))
    throw InputError("curvature yield angle must be finite and >= 0");
  if (!(options.spur_keep_distance >= 0) || !std::isfinite(options.spur_keep_distance))
    throw InputError("feature spur keep distance must be finite and >= 0");
}

// The feature edges (detected or given), without the spurs no map keeps as iso-lines.
void mark_features(const TriMesh& mesh, const AlignmentOptions& options, double sigma, bool features,
                   AlignmentConstraints& out) {
  if (features) {
    out.feature_edge = options.feature_edges.empty()
                           ? sharp_edges(mesh, options.feature_angle_deg)
                           : edges_from_vertex_pairs(mesh, options.feature_edges);
    out.spurs = drop_feature_spurs(mesh, out.feature_edge, 45.0, options.spur_keep_distance * 2 * sigma);
  } else if (!options.feature_edges.empty()) {
    edges_from_vertex_pairs(mesh, options.feature_edges);  // still validate what the user gave
  }
}

// Edge constraints: the longest boundary or feature edge of each face decides.
void constrain_by_edges(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const Eigen::MatrixX3d& reference,
                        const AlignmentOptions& options, const Eigen::VectorXd* boundary_rotation,
                        AlignmentConstraints& out) {
  const int nf = static_cast<int>(mesh.n_faces());
  std::vector<double> best_length(nf, -1.0);
  std::vector<char> by_boundary(nf, 0);
  for (auto e : mesh.edges()) {
    const bool boundary = mesh.is_boundary(e);
    if (!(boundary && options.boundary) && !out.feature_edge[e.idx()]) continue;
    const HalfedgeHandle h0 = mesh.halfedge_handle(e, 0);
    const Eigen::Vector3d t = to_eigen(mesh.point(mesh.to_vertex_handle(h0)) -
                                       mesh.point(mesh.from_vertex_handle(h0)));
    for (int s = 0; s < 2; ++s) {
      const FaceHandle f = mesh.face_handle(mesh.halfedge_handle(e, s));
      if (!f.is_valid()) continue;
      const Eigen::Vector3d n = normals.row(f.idx()).transpose();
      Eigen::Vector3d p = t - n.dot(t) * n;
      if (p.norm() <= 1e-6 * t.norm() || t.norm() <= best_length[f.idx()]) continue;
      if (boundary && boundary_rotation) {
        const double a = (*boundary_rotation)[e.idx()];
        p = std::cos(a) * p + std::sin(a) * n.cross(p);
      }
      best_length[f.idx()] = t.norm();
      out.constrained[f.idx()] = 1;
      by_boundary[f.idx()] = boundary;
      out.theta[f.idx()] = signed_angle(reference.row(f.idx()).transpose(), p, n);
    }
  }
  for (int f = 0; f < nf; ++f)
    if (out.constrained[f]) (by_boundary[f] ? out.boundary_faces : out.feature_faces)++;
}

// Frees the curvature-constrained faces (curvature[f]) of every patch, connected across interior
// edges, whose area is below min_area: a patch smaller than a grid cell twists the crosses where
// no integer iso-line can follow.
void drop_small_curvature_patches(const TriMesh& mesh, std::vector<char>& curvature, double min_area,
                                  AlignmentConstraints& out) {
  const Eigen::VectorXd area = face_areas(mesh);
  std::vector<int> patch(mesh.n_faces(), -1);
  for (auto f0 : mesh.faces()) {
    if (!curvature[f0.idx()] || patch[f0.idx()] >= 0) continue;
    std::vector<int> members{f0.idx()}, stack{f0.idx()};
    patch[f0.idx()] = f0.idx();
    double total = 0;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      total += area[f];
      for (auto g : mesh.ff_range(mesh.face_handle(f)))
        if (curvature[g.idx()] && patch[g.idx()] < 0) {
          patch[g.idx()] = f0.idx();
          members.push_back(g.idx());
          stack.push_back(g.idx());
        }
    }
    if (total >= min_area) continue;
    for (int f : members) {
      curvature[f] = 0;
      out.constrained[f] = 0;
      --out.curvature_faces;
      ++out.curvature_small_patch;
    }
  }
}

// Principal curvature directions on the faces no edge constrains, where clearly anisotropic.
void constrain_by_curvature(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const Eigen::MatrixX3d& reference,
                            const AlignmentOptions& options, double sigma, const Progress& progress,
                            AlignmentConstraints& out) {
  const int nf = static_cast<int>(mesh.n_faces());
  const double radius = options.curvature_radius >= 0 ? options.curvature_radius : 2.0 * sigma;
  const PrincipalCurvature pc = principal_curvature(mesh, normals, radius, progress);
  const double diag = bounding_box_diagonal(mesh);
  // Near a feature the crosses follow the feature: a curvature direction there (the fillet of a
  // CAD edge, the corner where three features meet) would fight it within one grid cell.
  const Eigen::VectorXd to_feature = distance_to_edges(mesh, out.feature_edge, radius);
  // Farther away, a principal direction that disagrees with the field the features (and
  // boundaries) impose on their patch would twist the field between the two, and the
  // features' integer iso-lines cannot follow the twist: the features decide there too.
  Eigen::VectorXd edge_field;
  const bool yield = out.feature_faces > 0 && options.curvature_yield_deg < 45;
  if (yield) {
    const Eigen::VectorXd kappa = transport_angles(mesh, normals, reference);
    edge_field = smoothest_field(mesh, kappa, Eigen::VectorXd::Ones(mesh.n_edges()), face_areas(mesh),
                                 out.constrained, out.theta, progress);
  }
  const double tolerance = options.curvature_yield_deg * M_PI / 180;
  std::vector<char> by_curvature(nf, 0);
  for (int f = 0; f < nf; ++f) {
    if (out.constrained[f]) continue;
    bool near_feature = false;
    for (auto v : mesh.fv_range(mesh.face_handle(f))) near_feature |= std::isfinite(to_feature[v.idx()]);
    if (near_feature) continue;
    if (pc.anisotropy[f] < options.anisotropy_threshold) continue;
    if (std::abs(pc.eigenvalues(f, 0)) * diag < options.min_curvature) continue;
    const double theta = signed_angle(reference.row(f).transpose(), pc.direction.row(f).transpose(),
                                      normals.row(f).transpose());
    if (yield && std::abs(cross_angle(edge_field[f], theta)) > tolerance) {
      ++out.curvature_yielded;
      continue;
    }
    out.constrained[f] = 1;
    out.theta[f] = theta;
    by_curvature[f] = 1;
    ++out.curvature_faces;
  }
  if (options.curvature_min_patch > 0)
    drop_small_curvature_patches(mesh, by_curvature, options.curvature_min_patch * 4 * sigma * sigma, out);
}

}  // namespace

AlignmentConstraints alignment_constraints(const TriMesh& mesh, const Eigen::MatrixX3d& normals,
                                           const Eigen::MatrixX3d& reference,
                                           const AlignmentOptions& options, double sigma,
                                           const Progress& progress,
                                           const Eigen::VectorXd* boundary_rotation) {
  check_options(options);
  const int nf = static_cast<int>(mesh.n_faces());
  AlignmentConstraints out;
  out.constrained.assign(nf, 0);
  out.theta = Eigen::VectorXd::Zero(nf);
  out.feature_edge.assign(mesh.n_edges(), 0);
  const bool features = options.mode == FieldAlignment::Features || options.mode == FieldAlignment::Both;
  const bool curvature = options.mode == FieldAlignment::Curvature || options.mode == FieldAlignment::Both;
  mark_features(mesh, options, sigma, features, out);
  constrain_by_edges(mesh, normals, reference, options, boundary_rotation, out);
  if (curvature) constrain_by_curvature(mesh, normals, reference, options, sigma, progress, out);
  return out;
}

}  // namespace lq
