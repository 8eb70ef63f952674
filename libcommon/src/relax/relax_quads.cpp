#include "lq/relax/relax_quads.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "lq/relax/corner_energy.h"
#include "lq/relax/coverage_guard.h"
#include "lq/relax/feature_curves.h"
#include "lq/relax/quad_quality.h"
#include "lq/relax/input_surface.h"
#include "lq/relax/shape_solve.h"
#include "lq/relax/square_fit.h"
#include "lq/relax/tangent_newton.h"
#include "lq/util/errors.h"
#include "vertex_roles.h"

namespace lq::relax {
namespace {

constexpr int kHalvings = 12;              // line search: step, step/2, ... step/2^11
constexpr double kEpsilonMin = 1e-3;       // untangling regularization floor (D of a square corner is 1)
constexpr double kMinEdgeFraction = 0.05;  // of s: no edge is shortened below this (vertices never merge)
constexpr double kStillFraction = 1e-3;    // of s: a vertex moving less than this did not move
constexpr double kMaxStepFraction = 0.25;  // of s: one Newton step is at most this long
constexpr double kLowJacobian = 0.2;
constexpr double kRoundOff = 1e-9;         // of s: distances to the input below this are 0       // RelaxStats::low_quads counts quads below this
constexpr double kPolishStart = 0.1;       // of s: the compass search's first step
constexpr double kPolishEnd = 0.005;       // of s: and its last
constexpr double kPolishGain = 1e-6;       // smallest rise of the scaled Jacobian that counts
constexpr int kPolishSteps = 40;           // moves per vertex and pass, at most
constexpr int kNewtonHalvings = 8;         // line search of the global Newton step: t, t/2, ... t/2^7
// Levenberg shift of the global Newton system, relative to its mean diagonal: the projected
// corner Hessians leave rigid motions of a free patch without curvature.
constexpr double kNewtonDamping = 1e-3;

// A quad corner the vertex belongs to: quad q, corner slot (0..3) of the vertex in it.
struct Incidence {
  int quad, slot;
};

class Relaxer {
 public:
  Relaxer(const QuadMesh& quads, const TriMesh& input, double s, const RelaxOptions& o, const Eigen::VectorXd* sizing);
  QuadMesh run(const Progress& progress, RelaxStats& stats);

 private:
  void build_incidence();
  void count_roles(RelaxStats& stats) const;
  Eigen::Vector3d corner_point(int q, int slot, int v, const Eigen::Vector3d& x) const {
    const int w = quads_.faces[size_t(q)][size_t(slot & 3)];
    return w == v ? x : pos_[size_t(w)];
  }
  double quad_jacobian_with(int q, int v, const Eigen::Vector3d& x) const;
  void freeze_quad_normals();
  bool has_folded_corner(int v) const;
  int count_folded_corners() const;
  CornerEnergyParameters corner_parameters(double eps) const;
  // The targets of the corner at slot j of quad q (its vertex's edge length and angle) in p.
  void aim_at_corner(int q, int j, CornerEnergyParameters& p) const {
    const int corner = quads_.faces[size_t(q)][size_t(j & 3)];
    const double l = target_length_[size_t(corner)];
    p.inverse_length2 = 1.0 / (l * l);
    p.target_cos = target_cos_[size_t(corner)];
  }
  double local_energy(int v, const Eigen::Vector3d& x, double eps, Eigen::Vector3d* grad) const;
  double local_hessian(int v, double eps, Eigen::Vector3d& grad, Eigen::Matrix3d& hess) const;
  bool acceptable(int v, const Eigen::Vector3d& y, double bound);
  Eigen::Vector3d project(int v, const Eigen::Vector3d& y, double reach, int* segment, SurfacePoint* where) const;
  bool center_within_limit(int q, int v, const Eigen::Vector3d& x, SurfacePoint& hint) const;
  int tangent_basis(int v, Eigen::Matrix<double, 3, 2>& basis) const;
  Eigen::Vector3d newton_direction(int v, double eps, const Eigen::Matrix<double, 3, 2>& basis, int dims, double* e0) const;
  bool relax_vertex(int v, double eps, bool over);
  void move_vertex(int v, const Eigen::Vector3d& y, int segment, const SurfacePoint& where);
  double incident_jacobian(int v, const Eigen::Vector3d& x) const;
  bool polish_vertex(int v);
  void polish_jacobians(RelaxStats& stats);
  bool try_step(int v, const Eigen::Vector3d& d, double bound, double eps, double e0, bool over);
  std::vector<char> low_quad_region() const;
  bool sweep(const std::vector<char>& active, const std::vector<char>& near_low, double eps, std::vector<char>& next,
             RelaxStats& stats);
  void sweeps(const Progress& progress, RelaxStats& stats);
  void count_low_quads(RelaxStats& stats) const;
  void shape_iterations(RelaxStats& stats);
  double shape_step(const ShapeSolve& solver, const std::vector<int>& quad_face, RelaxStats& stats);
  bool quad_acceptable(int q, const std::vector<Eigen::Vector3d>& x, SurfacePoint& center) const;
  double quad_energy(int q, const std::vector<Eigen::Vector3d>& x) const;
  bool newton_free(int v, const std::vector<char>& valid) const;
  double newton_step(RelaxStats& stats);
  void newton_iterations(RelaxStats& stats);
  double commit(const std::vector<Eigen::Vector3d>& x, const std::vector<char>& moved, const std::vector<SurfacePoint>& where,
                const std::vector<int>& segment, const std::vector<SurfacePoint>& center);
  void take_back(const std::vector<int>& quads, std::vector<Eigen::Vector3d>& x, std::vector<char>& moved,
                 std::vector<SurfacePoint>& center, RelaxStats& stats) const;

  const QuadMesh& quads_;
  const TriMesh& input_;
  double s_;
  RelaxOptions options_;
  InputSurface surface_;
  FeatureCurves curves_;
  CornerEnergyParameters energy_;
  VertexRoles roles_;
  CoverageGuard coverage_;
  std::vector<Eigen::Vector3d> original_, pos_;
  std::vector<double> target_length_;            // per vertex: the edge length its corner aims at
  std::vector<double> target_cos_;               // per vertex: cosine of the angle its corners aim at
  std::vector<std::vector<Incidence>> incident_;
  std::vector<double> start_jacobian_;           // per face (quads only): the input's
  std::vector<double> jacobian_floor_;           // per face: the least scaled Jacobian it may reach
  std::vector<Eigen::Vector3d> normal_;          // per face: the corners' reference normal, frozen for a sweep
  std::vector<Eigen::Vector3d> surface_normal_;  // per face: input normals at its vertices, averaged
  std::vector<SurfacePoint> where_;              // per vertex: its closest input point (search hint)
  std::vector<SurfacePoint> center_where_;       // per face: closest input point of its centre
  std::vector<double> deviation_limit_;          // per face: how far its centre may be from the surface
  std::vector<SurfacePoint> trial_center_;       // per incident quad of the vertex being moved
};

Relaxer::Relaxer(const QuadMesh& quads, const TriMesh& input, double s, const RelaxOptions& o,
                 const Eigen::VectorXd* sizing)
    : quads_(quads), input_(input), s_(s), options_(o), surface_(input),
      curves_(feature_curves(input, o.feature_angle_deg)),
      coverage_(quads, input, o.hausdorff_growth, o.max_displacement * s) {
  const double l = o.reference_length > 0 ? o.reference_length : s;
  energy_.inverse_length2 = 1.0 / (l * l);
  energy_.size_weight = o.size_weight;
  energy_.aspect_weight = o.aspect_weight;
  original_.resize(size_t(quads.vertices.rows()));
  for (size_t v = 0; v < original_.size(); ++v) original_[v] = quads.vertices.row(Eigen::Index(v)).transpose();
  pos_ = original_;
  // One tree search per vertex: its foot point is the walks' first hint and decides its role.
  where_.resize(pos_.size());
  for (size_t v = 0; v < pos_.size(); ++v) where_[v] = surface_.closest(pos_[v]);
  roles_ = classify_vertices(quads, input, where_, curves_, 1e-6 * s);
  build_incidence();
  // Right corners, except at interior vertices of k != 4 quads when asked: 360 / k degrees there.
  target_cos_.assign(pos_.size(), 0.0);
  if (o.valence_targets)
    for (size_t v = 0; v < pos_.size(); ++v) {
      const size_t k = incident_[v].size();
      if (roles_.role[v] == VertexRole::Surface && k >= 3 && k != 4) target_cos_[v] = std::cos(2 * M_PI / double(k));
    }
  // The sizing field at the input face under each vertex, else the reference length.
  target_length_.assign(pos_.size(), l);
  if (sizing && sizing->size() > 0)
    for (size_t v = 0; v < pos_.size(); ++v) target_length_[v] = (*sizing)[Eigen::Index(where_[v].face)];
}

void Relaxer::build_incidence() {
  const size_t nf = quads_.faces.size();
  incident_.assign(pos_.size(), {});
  start_jacobian_.assign(nf, 1.0);
  surface_normal_.assign(nf, Eigen::Vector3d::Zero());
  normal_.assign(nf, Eigen::Vector3d::Zero());
  center_where_.assign(nf, SurfacePoint{});
  deviation_limit_.assign(nf, 0.0);
  std::vector<Eigen::Vector3d> input_normal(pos_.size());
  for (size_t v = 0; v < pos_.size(); ++v) input_normal[v] = surface_.normal(where_[v].face);
  double worst = 0;
  for (size_t q = 0; q < nf; ++q) {
    const auto& f = quads_.faces[q];
    if (f.size() != 4) continue;
    Eigen::Vector3d p[4];
    for (int i = 0; i < 4; ++i) {
      p[i] = pos_[size_t(f[size_t(i)])];
      incident_[size_t(f[size_t(i)])].push_back({int(q), i});
      // The input's own orientation, whatever the quad's folds: the reference where they disagree.
      surface_normal_[q] += input_normal[size_t(f[size_t(i)])];
    }
    start_jacobian_[q] = quad_jacobian(p);
    if (surface_normal_[q].squaredNorm() > 0) surface_normal_[q].normalize();
    center_where_[q] = surface_.closest(0.25 * (p[0] + p[1] + p[2] + p[3]));
    deviation_limit_[q] = (center_where_[q].position - 0.25 * (p[0] + p[1] + p[2] + p[3])).norm();
    worst = std::max(worst, deviation_limit_[q]);
  }
  // Round-off of the distances never counts (quads flat on a flat input are at 0 only up to it).
  for (double& d : deviation_limit_) d = std::max(d, options_.deviation_share * worst) + kRoundOff * s_;
  // A quad may lose quality down to keep_jacobian, but never below its own input value nor below
  // the input's worst quad: the mesh's minimum never decreases.
  double sj_min = 1;
  for (size_t q = 0; q < nf; ++q)
    if (quads_.faces[q].size() == 4) sj_min = std::min(sj_min, start_jacobian_[q]);
  jacobian_floor_.assign(nf, 0.0);
  for (size_t q = 0; q < nf; ++q)
    jacobian_floor_[q] = std::min(start_jacobian_[q], std::max(options_.keep_jacobian, sj_min));
}

void Relaxer::count_roles(RelaxStats& stats) const {
  for (VertexRole r : roles_.role)
    (r == VertexRole::Surface ? stats.surface_vertices : r == VertexRole::Curve ? stats.curve_vertices
                                                                                : stats.fixed_vertices)++;
}

double Relaxer::quad_jacobian_with(int q, int v, const Eigen::Vector3d& x) const {
  Eigen::Vector3d p[4];
  for (int i = 0; i < 4; ++i) p[i] = corner_point(q, i, v, x);
  return quad_jacobian(p);
}

// A quad's corners are measured about its own Newell normal when that agrees with the input's
// orientation, else about the input's: a quad folded over as a whole counts as folded.
void Relaxer::freeze_quad_normals() {
  for (size_t q = 0; q < quads_.faces.size(); ++q) {
    const auto& f = quads_.faces[q];
    if (f.size() != 4) continue;
    Eigen::Vector3d p[4];
    for (int i = 0; i < 4; ++i) p[i] = pos_[size_t(f[size_t(i)])];
    const Eigen::Vector3d n = quad_normal(p);
    normal_[q] = n.dot(surface_normal_[q]) > 0 ? Eigen::Vector3d(n.normalized()) : surface_normal_[q];
  }
}

bool Relaxer::has_folded_corner(int v) const {
  for (const Incidence& in : incident_[size_t(v)])
    for (int d = -1; d <= 1; ++d) {
      const int j = in.slot + 4 + d;
      const Eigen::Vector3d a = corner_point(in.quad, j, -1, {}), b = corner_point(in.quad, j + 1, -1, {}),
                            c = corner_point(in.quad, j + 3, -1, {});
      if (!((b - a).cross(c - a).dot(normal_[size_t(in.quad)]) > 0)) return true;
    }
  return false;
}

int Relaxer::count_folded_corners() const {
  int folded = 0;
  for (size_t q = 0; q < quads_.faces.size(); ++q) {
    if (quads_.faces[q].size() != 4) continue;
    for (int j = 0; j < 4; ++j) {
      const Eigen::Vector3d a = corner_point(int(q), j, -1, {}), b = corner_point(int(q), j + 1, -1, {}),
                            c = corner_point(int(q), j + 3, -1, {});
      if (!((b - a).cross(c - a).dot(normal_[q]) > 0)) ++folded;
    }
  }
  return folded;
}

// The corner energy's parameters: eps > 0 while untangling, the smoothing weights otherwise.
CornerEnergyParameters Relaxer::corner_parameters(double eps) const {
  CornerEnergyParameters p = energy_;
  p.epsilon = eps;
  // The size term helps untangling find room; shape improvement mostly asks for right angles.
  if (!(eps > 0)) p.size_weight = options_.smoothing_size_weight;
  if (!(eps > 0)) p.robust_delta = options_.robust_angles;
  return p;
}

// The energy of the corners that contain v (its own corner and the two next to it in each quad)
// with v at x, and its gradient with respect to x.
double Relaxer::local_energy(int v, const Eigen::Vector3d& x, double eps, Eigen::Vector3d* grad) const {
  CornerEnergyParameters p = corner_parameters(eps);
  double e = 0;
  if (grad) grad->setZero();
  for (const Incidence& in : incident_[size_t(v)]) {
    const Eigen::Vector3d& n = normal_[size_t(in.quad)];
    for (int d = -1; d <= 1; ++d) {
      const int j = in.slot + 4 + d;
      const Eigen::Vector3d a = corner_point(in.quad, j, v, x), b = corner_point(in.quad, j + 1, v, x),
                            c = corner_point(in.quad, j + 3, v, x);
      Eigen::Vector3d g1, g2;
      aim_at_corner(in.quad, j, p);
      const double f = corner_energy(b - a, c - a, n, p, grad ? &g1 : nullptr, grad ? &g2 : nullptr);
      if (!std::isfinite(f)) return f;
      e += f;
      if (!grad) continue;
      if (d == 0) *grad -= g1 + g2;  // v is the corner: both edges start at it
      else if (d == -1) *grad += g1;  // v is the next vertex of the corner before it
      else *grad += g2;               // v is the previous vertex of the corner after it
    }
  }
  return e;
}

// The same energy at v's position with its exact gradient and Hessian with respect to v
// (corner_energy_hessian: the blocks of the corner's edges that v's position enters).
double Relaxer::local_hessian(int v, double eps, Eigen::Vector3d& grad, Eigen::Matrix3d& hess) const {
  CornerEnergyParameters p = corner_parameters(eps);
  const Eigen::Vector3d x = pos_[size_t(v)];
  double e = 0;
  grad.setZero();
  hess.setZero();
  Eigen::Matrix<double, 6, 1> g;
  Eigen::Matrix<double, 6, 6> H;
  for (const Incidence& in : incident_[size_t(v)]) {
    const Eigen::Vector3d& n = normal_[size_t(in.quad)];
    for (int d = -1; d <= 1; ++d) {
      const int j = in.slot + 4 + d;
      const Eigen::Vector3d a = corner_point(in.quad, j, v, x), b = corner_point(in.quad, j + 1, v, x),
                            c = corner_point(in.quad, j + 3, v, x);
      aim_at_corner(in.quad, j, p);
      const double f = corner_energy_hessian(b - a, c - a, n, p, g, H);
      if (!std::isfinite(f)) return f;
      e += f;
      if (d == 0) {  // v is the corner: e1 = b - x, e2 = c - x
        grad -= g.head<3>() + g.tail<3>();
        hess += H.topLeftCorner<3, 3>() + H.topRightCorner<3, 3>() + H.bottomLeftCorner<3, 3>() +
                H.bottomRightCorner<3, 3>();
      } else if (d == -1) {  // v is the next vertex of the corner before it: e1 = x - a
        grad += g.head<3>();
        hess += H.topLeftCorner<3, 3>();
      } else {  // v is the previous vertex of the corner after it: e2 = x - a
        grad += g.tail<3>();
        hess += H.bottomRightCorner<3, 3>();
      }
    }
  }
  return e;
}

// Whether the centre of quad q, with v at x, is within the quad's deviation limit. The face that
// was closest to the centre before bounds the distance without a search; only when that bound
// is over the limit does the tree decide.
bool Relaxer::center_within_limit(int q, int v, const Eigen::Vector3d& x, SurfacePoint& hint) const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) c += 0.25 * corner_point(q, i, v, x);
  hint = center_where_[size_t(q)];
  if (surface_.distance_to_face(c, hint) <= deviation_limit_[size_t(q)]) return true;
  hint = surface_.closest_near(c, hint);
  return (hint.position - c).norm() <= deviation_limit_[size_t(q)];
}

bool Relaxer::acceptable(int v, const Eigen::Vector3d& y, double bound) {
  if ((y - original_[size_t(v)]).norm() > bound) return false;
  const auto& inc = incident_[size_t(v)];
  for (const Incidence& in : inc) {
    if (quad_jacobian_with(in.quad, v, y) < jacobian_floor_[size_t(in.quad)]) return false;
    for (int d : {1, 3}) {
      const Eigen::Vector3d& w = pos_[size_t(quads_.faces[size_t(in.quad)][size_t((in.slot + d) & 3)])];
      const double now = (pos_[size_t(v)] - w).norm();
      if ((y - w).norm() < std::min(now, kMinEdgeFraction * s_)) return false;
    }
  }
  const auto at = [&](int w) { return w == v ? y : pos_[size_t(w)]; };
  for (const Incidence& in : inc)
    if (!coverage_.quad_covered(in.quad, at)) return false;
  trial_center_.resize(inc.size());
  for (size_t k = 0; k < inc.size(); ++k)
    if (!center_within_limit(inc[k].quad, v, y, trial_center_[k])) return false;
  return true;
}

Eigen::Vector3d Relaxer::project(int v, const Eigen::Vector3d& y, double reach, int* segment, SurfacePoint* where) const {
  if (roles_.role[size_t(v)] == VertexRole::Curve) {
    const FeatureCurve& c = curves_.curves[size_t(roles_.curve[size_t(v)])];
    const CurvePoint p = closest_on_curve(c, roles_.segment[size_t(v)], reach, y);
    *segment = p.segment;
    *where = SurfacePoint{};
    return p.position;
  }
  *where = surface_.closest_near(y, where_[size_t(v)]);
  return where->position;
}

// Directions v may move in: the tangent plane (2) or the curve's current segment (1); 0 if none.
int Relaxer::tangent_basis(int v, Eigen::Matrix<double, 3, 2>& basis) const {
  if (roles_.role[size_t(v)] == VertexRole::Curve) {
    const FeatureCurve& c = curves_.curves[size_t(roles_.curve[size_t(v)])];
    const int i = roles_.segment[size_t(v)];
    const Eigen::Vector3d t = c.points[size_t(i + 1) % c.points.size()] - c.points[size_t(i)];
    if (!(t.norm() > 0)) return 0;
    basis.col(0) = t.normalized();
    return 1;
  }
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const Incidence& in : incident_[size_t(v)]) n += normal_[size_t(in.quad)];
  if (!(n.norm() > 0)) return 0;
  n.normalize();
  const Eigen::Vector3d any = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  basis.col(0) = n.cross(any).normalized();
  basis.col(1) = n.cross(basis.col(0));
  return 2;
}

// Newton direction in the basis, with the exact Hessian (local_hessian) and its eigenvalues
// clamped positive (a descent direction even where it is indefinite).
Eigen::Vector3d Relaxer::newton_direction(int v, double eps, const Eigen::Matrix<double, 3, 2>& basis, int dims,
                                          double* e0) const {
  Eigen::Vector3d g3;
  Eigen::Matrix3d H3;
  *e0 = local_hessian(v, eps, g3, H3);
  if (!std::isfinite(*e0)) return Eigen::Vector3d::Zero();
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  Eigen::Matrix2d H = Eigen::Matrix2d::Identity();
  for (int j = 0; j < dims; ++j) {
    g[j] = basis.col(j).dot(g3);
    for (int i = 0; i < dims; ++i) H(i, j) = basis.col(i).dot(H3 * basis.col(j));
  }
  Eigen::Vector2d step;
  if (dims == 1) {
    // Negative curvature along the curve: a gradient step, which the line search scales.
    step = Eigen::Vector2d(H(0, 0) > 0 ? -g[0] / H(0, 0) : -g[0] * s_ * s_, 0);
  } else {
    H = 0.5 * (H + H.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(H);
    Eigen::Vector2d lambda = es.eigenvalues();
    const double floor = std::max(1e-6 * std::abs(lambda.maxCoeff()), 1e-300);
    for (int i = 0; i < 2; ++i) lambda[i] = std::max(std::abs(lambda[i]), floor);
    step = -es.eigenvectors() * (lambda.cwiseInverse().asDiagonal() * (es.eigenvectors().transpose() * g));
  }
  Eigen::Vector3d d = basis.leftCols(dims) * step.head(dims);
  const double len = d.norm();
  if (len > kMaxStepFraction * s_) d *= kMaxStepFraction * s_ / len;
  return d;
}

// One damped Newton step of vertex v (over: an over-relaxed first trial allowed); true if it moved.
bool Relaxer::relax_vertex(int v, double eps, bool over) {
  Eigen::Matrix<double, 3, 2> basis;
  const int dims = tangent_basis(v, basis);
  if (dims == 0) return false;
  double e0 = 0;
  const Eigen::Vector3d d = newton_direction(v, eps, basis, dims, &e0);
  if (!(d.norm() > 0)) return false;
  // Untangling may need the whole bound; shape improvement of valid corners stays closer to the
  // extraction (the distance to the input is the extraction's).
  const double bound = (eps > 0 ? options_.max_displacement
                                : std::min(options_.max_displacement, options_.smoothing_displacement)) * s_;
  return try_step(v, d, bound, eps, e0, over);
}

// Move v along d until the projected position lowers the corner energy below e0 and is
// acceptable: steps of valid corners, when `over_relax`, try over_relaxation * d first
// (successive over-relaxation: the sweeps converge in fewer passes), then d, d/2, ... d/2^11;
// true if it moved.
bool Relaxer::try_step(int v, const Eigen::Vector3d& d, double bound, double eps, double e0, bool over_relax) {
  const Eigen::Vector3d x = pos_[size_t(v)];
  const bool over = over_relax && !(eps > 0) && options_.over_relaxation != 1.0;
  double t = over ? options_.over_relaxation : 1.0;
  for (int k = over ? -1 : 0; k < kHalvings; ++k, t = k == 0 ? 1.0 : 0.5 * t) {
    int segment = roles_.segment[size_t(v)];
    SurfacePoint where;
    const Eigen::Vector3d y = project(v, x + t * d, 2 * t * d.norm() + kStillFraction * s_, &segment, &where);
    if (!(local_energy(v, y, eps, nullptr) < e0) || !acceptable(v, y, bound)) continue;
    move_vertex(v, y, segment, where);
    return true;
  }
  return false;
}

// v goes to y, a position acceptable() has just accepted (its quads' centre foot points are in
// trial_center_), on curve segment `segment` or at input point `where`.
void Relaxer::move_vertex(int v, const Eigen::Vector3d& y, int segment, const SurfacePoint& where) {
  pos_[size_t(v)] = y;
  coverage_.update(v, [&](int w) { return pos_[size_t(w)]; });
  roles_.segment[size_t(v)] = segment;
  if (where.face >= 0) where_[size_t(v)] = where;
  for (size_t k = 0; k < incident_[size_t(v)].size(); ++k)
    center_where_[size_t(incident_[size_t(v)][k].quad)] = trial_center_[k];
}

// The smallest scaled Jacobian of v's quads with v at x.
double Relaxer::incident_jacobian(int v, const Eigen::Vector3d& x) const {
  double j = 1;
  for (const Incidence& in : incident_[size_t(v)]) j = std::min(j, quad_jacobian_with(in.quad, v, x));
  return j;
}

// Compass search of v's position for the largest smallest scaled Jacobian of its quads: trial
// steps in 8 tangent directions (2 along a curve) of kPolishStart * s, halved down to
// kPolishEnd * s; the best trial that raises it and passes every bound is taken, and the
// search goes on at that step length (at most kPolishSteps moves). The energy is not asked: this
// serves the worst quads only.
// True if v moved.
bool Relaxer::polish_vertex(int v) {
  Eigen::Matrix<double, 3, 2> basis;
  const int dims = tangent_basis(v, basis);
  if (dims == 0) return false;
  const int directions = dims == 2 ? 8 : 2;
  const double bound = options_.max_displacement * s_;
  double best = incident_jacobian(v, pos_[size_t(v)]);
  bool moved = false;
  int taken_steps = 0;
  for (double t = kPolishStart * s_; t >= kPolishEnd * s_ && taken_steps < kPolishSteps;) {
    struct Trial {
      double jacobian;
      Eigen::Vector3d y;
      int segment;
      SurfacePoint where;
    };
    std::vector<Trial> trials;
    for (int k = 0; k < directions; ++k) {
      const double angle = 2 * M_PI * k / directions;
      const Eigen::Vector3d d = dims == 2 ? Eigen::Vector3d(std::cos(angle) * basis.col(0) + std::sin(angle) * basis.col(1))
                                          : Eigen::Vector3d((k == 0 ? 1.0 : -1.0) * basis.col(0));
      Trial trial;
      trial.segment = roles_.segment[size_t(v)];
      trial.y = project(v, pos_[size_t(v)] + t * d, 2 * t + kStillFraction * s_, &trial.segment, &trial.where);
      trial.jacobian = incident_jacobian(v, trial.y);
      if (trial.jacobian > best + kPolishGain) trials.push_back(trial);
    }
    std::sort(trials.begin(), trials.end(), [](const Trial& a, const Trial& b) { return a.jacobian > b.jacobian; });
    bool taken = false;
    for (const Trial& trial : trials) {
      if (!acceptable(v, trial.y, bound)) continue;
      move_vertex(v, trial.y, trial.segment, trial.where);
      best = trial.jacobian;
      taken = moved = true;
      ++taken_steps;
      break;
    }
    if (!taken) t *= 0.5;
  }
  return moved;
}

// After the sweeps, up to jacobian_polish_passes passes of polish_vertex() over the vertices of
// the quads still below keep_jacobian: the smallest scaled Jacobian is what the sweeps' energy
// only asks for on average.
void Relaxer::polish_jacobians(RelaxStats& stats) {
  freeze_quad_normals();
  for (int pass = 0; pass < options_.jacobian_polish_passes; ++pass) {
    ++stats.polish_passes;
    std::vector<char> visit(pos_.size(), 0);
    for (size_t q = 0; q < quads_.faces.size(); ++q) {
      if (quads_.faces[q].size() != 4 || quad_jacobian_with(int(q), -1, {}) >= options_.keep_jacobian) continue;
      for (int w : quads_.faces[q]) visit[size_t(w)] = roles_.role[size_t(w)] != VertexRole::Fixed;
    }
    bool any = false;
    for (size_t v = 0; v < pos_.size(); ++v)
      if (visit[v] && polish_vertex(int(v))) {
        any = true;
        ++stats.polish_moves;
      }
    if (!any) break;
  }
}

// Quads left below the reporting threshold, and of those the ones whose connectivity or
// constraints leave no freedom: a fixed vertex, or a vertex in at most two faces (two edges of
// a valence-2 vertex cannot both be at right angles to a smooth surface's two neighbours).
void Relaxer::count_low_quads(RelaxStats& stats) const {
  std::vector<int> faces_at(pos_.size(), 0);
  for (const auto& f : quads_.faces)
    for (int w : f) ++faces_at[size_t(w)];
  for (size_t q = 0; q < quads_.faces.size(); ++q) {
    if (quads_.faces[q].size() != 4 || quad_jacobian_with(int(q), -1, {}) >= kLowJacobian) continue;
    ++stats.low_quads;
    bool forced = false;
    for (int w : quads_.faces[q]) forced = forced || roles_.role[size_t(w)] == VertexRole::Fixed || faces_at[size_t(w)] <= 2;
    if (forced) ++stats.low_quads_forced;
  }
}

// Whether quad q with its corners at x keeps its scaled Jacobian floor, no edge shorter than
// min(its current length, 5% of s), the watched input samples it covers still covered (coverage_guard.h)
// and its centre within the deviation limit (`center` gets the centre's foot point).
bool Relaxer::quad_acceptable(int q, const std::vector<Eigen::Vector3d>& x, SurfacePoint& center) const {
  const auto& f = quads_.faces[size_t(q)];
  Eigen::Vector3d p[4];
  for (int i = 0; i < 4; ++i) p[i] = x[size_t(f[size_t(i)])];
  if (quad_jacobian(p) < jacobian_floor_[size_t(q)]) return false;
  for (int i = 0; i < 4; ++i) {
    const double now = (pos_[size_t(f[size_t(i)])] - pos_[size_t(f[size_t((i + 1) & 3)])]).norm();
    if ((p[i] - p[(i + 1) & 3]).norm() < std::min(now, kMinEdgeFraction * s_)) return false;
  }
  const auto at = [&](int w) { return x[size_t(w)]; };
  if (!coverage_.quad_covered(q, at)) return false;
  const Eigen::Vector3d c = 0.25 * (p[0] + p[1] + p[2] + p[3]);
  center = center_where_[size_t(q)];
  if (surface_.distance_to_face(c, center) <= deviation_limit_[size_t(q)]) return true;
  center = surface_.closest_near(c, center);
  return (center.position - c).norm() <= deviation_limit_[size_t(q)];
}

// One local/global step: the best-fitting square of every quad in its plane (local), all movable
// vertices placed at once (global), each projected back onto the input (or its curve). Then the
// moves that break a bound are taken back: a vertex beyond its displacement bound, and every
// vertex of a quad that falls below its scaled Jacobian floor, gets a too short edge or a centre
// too far from the input, until no quad does (taking back moves only returns quads to a state
// that was acceptable). Returns the largest move kept (model units).
double Relaxer::shape_step(const ShapeSolve& solver, const std::vector<int>& quad_face, RelaxStats& stats) {
  freeze_quad_normals();
  std::vector<std::array<Eigen::Vector3d, 4>> offsets(quad_face.size());
  for (size_t k = 0; k < quad_face.size(); ++k) {
    const int q = quad_face[k];
    const auto& f = quads_.faces[size_t(q)];
    Eigen::Vector3d p[4];
    double length = 0;
    for (int i = 0; i < 4; ++i) {
      p[i] = pos_[size_t(f[size_t(i)])];
      length += 0.25 * target_length_[size_t(f[size_t(i)])];
    }
    best_fitting_square(p, normal_[size_t(q)], length, options_.shape_size_weight, offsets[k].data());
  }
  const std::vector<Eigen::Vector3d> solved = solver.solve(pos_, offsets);
  const double bound = std::min(options_.max_displacement, options_.smoothing_displacement) * s_;
  std::vector<Eigen::Vector3d> x = pos_;
  std::vector<SurfacePoint> where = where_;
  std::vector<int> segment = roles_.segment;
  std::vector<char> moved(pos_.size(), 0);
  for (size_t v = 0; v < pos_.size(); ++v) {
    if (roles_.role[v] == VertexRole::Fixed || incident_[v].empty()) continue;
    const double step = (solved[v] - pos_[v]).norm();
    if (!(step > 0)) continue;
    const Eigen::Vector3d y = project(int(v), solved[v], 2 * step + kStillFraction * s_, &segment[v], &where[v]);
    if ((y - original_[v]).norm() > bound) continue;
    x[v] = y;
    moved[v] = 1;
  }
  std::vector<SurfacePoint> center = center_where_;
  take_back(quad_face, x, moved, center, stats);
  return commit(x, moved, where, segment, center);
}

// Every vertex of a quad (of `quads`) that breaks a bound with the vertices at x goes back to
// where it was, until no quad does (taking back moves only returns quads to a state that was
// acceptable). `center` gets the accepted quads' centre foot points.
void Relaxer::take_back(const std::vector<int>& quads, std::vector<Eigen::Vector3d>& x, std::vector<char>& moved,
                        std::vector<SurfacePoint>& center, RelaxStats& stats) const {
  for (bool again = true; again;) {
    again = false;
    for (int q : quads) {
      const auto& f = quads_.faces[size_t(q)];
      if (!(moved[size_t(f[0])] || moved[size_t(f[1])] || moved[size_t(f[2])] || moved[size_t(f[3])])) continue;
      if (quad_acceptable(q, x, center[size_t(q)])) continue;
      for (int w : f)
        if (moved[size_t(w)]) {
          moved[size_t(w)] = 0;
          x[size_t(w)] = pos_[size_t(w)];
          ++stats.shape_taken_back;
        }
      center[size_t(q)] = center_where_[size_t(q)];
      again = true;
    }
  }
}

// The moved vertices go to x (with their curve segments and foot points); returns the largest move.
double Relaxer::commit(const std::vector<Eigen::Vector3d>& x, const std::vector<char>& moved,
                       const std::vector<SurfacePoint>& where, const std::vector<int>& segment,
                       const std::vector<SurfacePoint>& center) {
  double largest = 0;
  for (size_t v = 0; v < pos_.size(); ++v) {
    if (!moved[v]) continue;
    largest = std::max(largest, (x[v] - pos_[v]).norm());
    pos_[v] = x[v];
    roles_.segment[v] = segment[v];
    if (where[v].face >= 0) where_[v] = where[v];
  }
  center_where_ = center;
  for (size_t v = 0; v < pos_.size(); ++v)
    if (moved[v]) coverage_.update(int(v), [&](int w) { return pos_[size_t(w)]; });
  return largest;
}

// The smoothing energy (eps = 0) of quad q's four corners with the vertices at x: +infinity when
// a corner is folded about the quad's reference normal.
double Relaxer::quad_energy(int q, const std::vector<Eigen::Vector3d>& x) const {
  CornerEnergyParameters p = corner_parameters(0.0);
  const auto& f = quads_.faces[size_t(q)];
  double e = 0;
  for (int j = 0; j < 4; ++j) {
    const int corner = f[size_t(j)];
    const Eigen::Vector3d& a = x[size_t(corner)];
    const double l = target_length_[size_t(corner)];
    p.inverse_length2 = 1.0 / (l * l);
    p.target_cos = target_cos_[size_t(corner)];
    e += corner_energy(x[size_t(f[size_t((j + 1) & 3)])] - a, x[size_t(f[size_t((j + 3) & 3)])] - a,
                       normal_[size_t(q)], p);
  }
  return e;
}

// Whether the global step may move v: it moves, and every quad around it has all corners valid.
bool Relaxer::newton_free(int v, const std::vector<char>& valid) const {
  if (roles_.role[size_t(v)] == VertexRole::Fixed || incident_[size_t(v)].empty()) return false;
  for (const Incidence& in : incident_[size_t(v)])
    if (!valid[size_t(in.quad)]) return false;
  return true;
}

// One global projected Newton step (tangent_newton.h) of the vertices whose quads are all valid,
// then a line search on the step's length: every trial position projected back onto the input
// (or the curve), the moves that break a bound taken back as in the shape step, and the trial
// kept only if the energy of the quads it touches decreases. Returns the largest move kept.
double Relaxer::newton_step(RelaxStats& stats) {
  freeze_quad_normals();
  const size_t nf = quads_.faces.size();
  std::vector<char> valid(nf, 0);
  for (size_t q = 0; q < nf; ++q) valid[q] = quads_.faces[q].size() == 4 && std::isfinite(quad_energy(int(q), pos_));
  TangentNewton system(int(pos_.size()));
  std::vector<char> free(pos_.size(), 0);
  for (size_t v = 0; v < pos_.size(); ++v) {
    if (!newton_free(int(v), valid)) continue;
    Eigen::Matrix<double, 3, 2> basis;
    const int dims = tangent_basis(int(v), basis);
    if (dims == 0) continue;
    system.set_basis(int(v), basis, dims);
    free[v] = 1;
  }
  std::vector<int> touched;
  CornerEnergyParameters p = corner_parameters(0.0);
  Eigen::Matrix<double, 6, 1> g;
  Eigen::Matrix<double, 6, 6> H;
  for (size_t q = 0; q < nf; ++q) {
    if (!valid[q]) continue;
    const auto& f = quads_.faces[q];
    if (!(free[size_t(f[0])] || free[size_t(f[1])] || free[size_t(f[2])] || free[size_t(f[3])])) continue;
    touched.push_back(int(q));
    for (int j = 0; j < 4; ++j) {
      const int a = f[size_t(j)], b = f[size_t((j + 1) & 3)], c = f[size_t((j + 3) & 3)];
      const double l = target_length_[size_t(a)];
      p.inverse_length2 = 1.0 / (l * l);
      p.target_cos = target_cos_[size_t(a)];
      corner_energy_hessian(pos_[size_t(b)] - pos_[size_t(a)], pos_[size_t(c)] - pos_[size_t(a)], normal_[q], p, g, H);
      system.add_corner(a, b, c, g, H);
    }
  }
  std::vector<Eigen::Vector3d> d = system.solve(kNewtonDamping);
  double longest = 0;
  for (const Eigen::Vector3d& dv : d) longest = std::max(longest, dv.norm());
  if (!(longest > kStillFraction * s_)) return 0;
  double e0 = 0;
  for (int q : touched) e0 += quad_energy(q, pos_);
  const double bound = std::min(options_.max_displacement, options_.smoothing_displacement) * s_;
  // Each vertex's step is clipped to kMaxStepFraction * s on its own: one vertex with a long step
  // (a nearly free direction) does not shorten everyone's.
  for (Eigen::Vector3d& dv : d)
    if (dv.norm() > kMaxStepFraction * s_) dv *= kMaxStepFraction * s_ / dv.norm();
  double t = 1.0;
  for (int k = 0; k < kNewtonHalvings; ++k, t *= 0.5) {
    std::vector<Eigen::Vector3d> x = pos_;
    std::vector<SurfacePoint> where = where_;
    std::vector<int> segment = roles_.segment;
    std::vector<char> moved(pos_.size(), 0);
    for (size_t v = 0; v < pos_.size(); ++v) {
      const double step = t * d[v].norm();
      if (!free[v] || !(step > 0)) continue;
      const Eigen::Vector3d y = project(int(v), pos_[v] + t * d[v], 2 * step + kStillFraction * s_, &segment[v], &where[v]);
      if ((y - original_[v]).norm() > bound) continue;
      x[v] = y;
      moved[v] = 1;
    }
    std::vector<SurfacePoint> center = center_where_;
    take_back(touched, x, moved, center, stats);
    double e1 = 0;
    for (int q : touched) e1 += quad_energy(q, x);
    if (!(e1 < e0)) continue;
    return commit(x, moved, where, segment, center);
  }
  return 0;
}

void Relaxer::newton_iterations(RelaxStats& stats) {
  for (int it = 0; it < options_.newton_iterations; ++it) {
    ++stats.newton_iterations;
    if (newton_step(stats) < kStillFraction * s_) break;
  }
}

void Relaxer::shape_iterations(RelaxStats& stats) {
  if (options_.shape_iterations <= 0) return;
  std::vector<std::array<int, 4>> quads;
  std::vector<int> quad_face;
  for (size_t q = 0; q < quads_.faces.size(); ++q) {
    const auto& f = quads_.faces[q];
    if (f.size() != 4) continue;
    quads.push_back({f[0], f[1], f[2], f[3]});
    quad_face.push_back(int(q));
  }
  std::vector<char> movable(pos_.size(), 0);
  for (size_t v = 0; v < pos_.size(); ++v) movable[v] = roles_.role[v] != VertexRole::Fixed && !incident_[v].empty();
  const ShapeSolve solver(quads, movable, options_.shape_damping);
  for (int it = 0; it < options_.shape_iterations; ++it) {
    ++stats.shape_iterations;
    if (shape_step(solver, quad_face, stats) < kStillFraction * s_) break;
  }
}

// Vertices of quads below the reporting threshold or with a folded corner, and every vertex
// sharing a quad with one of them: where the later sweeps still have work.
std::vector<char> Relaxer::low_quad_region() const {
  std::vector<char> low_vertex(pos_.size(), 0), region(pos_.size(), 0);
  for (size_t q = 0; q < quads_.faces.size(); ++q) {
    const auto& f = quads_.faces[q];
    if (f.size() != 4) continue;
    bool low = quad_jacobian_with(int(q), -1, {}) < kLowJacobian;
    for (int j = 0; j < 4 && !low; ++j) {
      const Eigen::Vector3d a = corner_point(int(q), j, -1, {}), b = corner_point(int(q), j + 1, -1, {}),
                            c = corner_point(int(q), j + 3, -1, {});
      low = !((b - a).cross(c - a).dot(normal_[q]) > 0);
    }
    if (low)
      for (int w : f) low_vertex[size_t(w)] = 1;
  }
  for (size_t v = 0; v < pos_.size(); ++v) {
    if (!low_vertex[v]) continue;
    for (const Incidence& in : incident_[v])
      for (int w : quads_.faces[size_t(in.quad)]) region[size_t(w)] = 1;
  }
  return region;
}

// One Gauss-Seidel sweep over the active vertices in index order; `next` gets the vertices to
// visit in the next sweep. Vertices near low quads take no over-relaxed steps: around a fold that
// is being undone, longer steps of its valid neighbours can close the room it needs. Returns
// whether any vertex moved.
bool Relaxer::sweep(const std::vector<char>& active, const std::vector<char>& near_low, double eps,
                    std::vector<char>& next, RelaxStats& stats) {
  std::fill(next.begin(), next.end(), 0);
  bool any = false;
  for (size_t v = 0; v < pos_.size(); ++v) {
    if (!active[v]) continue;
    const bool folded = has_folded_corner(int(v));
    const Eigen::Vector3d before = pos_[v];
    if (relax_vertex(int(v), folded ? eps : 0.0, !near_low[v])) ++stats.accepted_steps;
    else ++stats.rejected_steps;
    // Neighbours' energies depend on v: wake them when v moved; folded vertices stay awake.
    const bool moved = (pos_[v] - before).norm() > kStillFraction * s_;
    if (!moved && !folded) continue;
    any = any || moved;
    for (const Incidence& in : incident_[v])
      for (int w : quads_.faces[size_t(in.quad)]) next[size_t(w)] = roles_.role[size_t(w)] != VertexRole::Fixed;
  }
  return any;
}

// The sweeps: full_sweeps over every vertex that moved or has a neighbour that moved, then, up
// to max_sweeps, over those of them in the region of the low quads. The untangling
// regularization halves every sweep.
void Relaxer::sweeps(const Progress& progress, RelaxStats& stats) {
  std::vector<char> active(pos_.size(), 0), next(pos_.size(), 0);
  for (size_t v = 0; v < pos_.size(); ++v) active[v] = roles_.role[v] != VertexRole::Fixed && !incident_[v].empty();
  double eps = 1.0;
  for (int k = 0; k < options_.max_sweeps; ++k) {
    report(progress, double(k) / options_.max_sweeps, "relaxing");
    freeze_quad_normals();
    const std::vector<char> near_low = low_quad_region();
    if (k >= options_.full_sweeps) {
      for (size_t v = 0; v < active.size(); ++v) active[v] = active[v] && near_low[v];
      ++stats.local_sweeps;
    }
    const bool any = sweep(active, near_low, eps, next, stats);
    stats.sweeps = k + 1;
    std::swap(active, next);
    eps = std::max(kEpsilonMin, 0.5 * eps);
    if (!any) {
      stats.converged = true;
      break;
    }
  }
}

QuadMesh Relaxer::run(const Progress& progress, RelaxStats& stats) {
  count_roles(stats);
  stats.watched_samples = coverage_.watched_samples();
  stats.watched_cells = coverage_.watched_cells();
  freeze_quad_normals();
  stats.folded_corners_before = count_folded_corners();
  const std::clock_t c0 = std::clock();
  shape_iterations(stats);
  stats.shape_cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const std::clock_t c1 = std::clock();
  newton_iterations(stats);
  stats.newton_cpu_seconds = double(std::clock() - c1) / CLOCKS_PER_SEC;
  sweeps(progress, stats);
  polish_jacobians(stats);
  freeze_quad_normals();
  stats.folded_corners_after = count_folded_corners();
  count_low_quads(stats);
  QuadMesh out = quads_;
  for (size_t v = 0; v < pos_.size(); ++v) {
    out.vertices.row(Eigen::Index(v)) = pos_[v].transpose();
    stats.max_displacement = std::max(stats.max_displacement, (pos_[v] - original_[v]).norm() / s_);
  }
  report(progress, 1.0, "relaxing");
  return out;
}

void check_options(double s, const RelaxOptions& o) {
  if (!(s > 0) || !std::isfinite(s)) throw InputError("relax: the target edge length s must be positive");
  if (o.max_sweeps < 0 || o.full_sweeps < 0) throw InputError("relax: the numbers of sweeps must be >= 0");
  if (!(o.over_relaxation >= 1 && o.over_relaxation < 2)) throw InputError("relax: the over-relaxation must be in [1, 2)");
  if (!(o.max_displacement >= 0) || !(o.smoothing_displacement >= 0))
    throw InputError("relax: the displacement bounds must be >= 0");
  if (!(o.keep_jacobian >= -1 && o.keep_jacobian <= 1)) throw InputError("relax: keep_jacobian must be in [-1, 1]");
  if (!(o.size_weight >= 0) || !(o.smoothing_size_weight >= 0)) throw InputError("relax: the size weights must be >= 0");
  if (!(o.aspect_weight >= 0 && o.aspect_weight <= 1)) throw InputError("relax: the aspect weight must be in [0, 1]");
  if (!(o.deviation_share >= 0)) throw InputError("relax: the deviation share must be >= 0");
  if (!(o.feature_angle_deg > 0 && o.feature_angle_deg <= 180)) throw InputError("relax: the feature angle must be in (0, 180]");
  if (!(o.reference_length >= 0)) throw InputError("relax: the reference length must be >= 0");
  if (!(o.hausdorff_growth >= 0)) throw InputError("relax: the Hausdorff growth must be >= 0");
  if (o.shape_iterations < 0) throw InputError("relax: the number of shape iterations must be >= 0");
  if (!(o.shape_damping > 0)) throw InputError("relax: the shape step's damping must be > 0");
  if (!(o.shape_size_weight >= 0 && o.shape_size_weight <= 1)) throw InputError("relax: the shape size weight must be in [0, 1]");
  if (o.jacobian_polish_passes < 0) throw InputError("relax: the number of polish passes must be >= 0");
  if (o.newton_iterations < 0) throw InputError("relax: the number of Newton iterations must be >= 0");
}

}  // namespace

QuadMesh relax_quads(const QuadMesh& quads, const TriMesh& input, double s, const RelaxOptions& options,
                     const Progress& progress, RelaxStats* stats, const Eigen::VectorXd& face_sizing) {
  check_options(s, options);
  if (face_sizing.size() != 0) {
    if (face_sizing.size() != Eigen::Index(input.n_faces()))
      throw InputError("relax: the sizing field has " + std::to_string(face_sizing.size()) + " values for " +
                       std::to_string(input.n_faces()) + " faces");
    if (!(face_sizing.minCoeff() > 0) || !face_sizing.allFinite())
      throw InputError("relax: the sizing field must be positive and finite");
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  RelaxStats local;
  RelaxStats& st = stats ? *stats : local;
  st = RelaxStats{};
  Relaxer relaxer(quads, input, s, options, &face_sizing);
  st.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  st.setup_cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
  QuadMesh out = relaxer.run(progress, st);
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  st.cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return out;
}

}  // namespace lq::relax
