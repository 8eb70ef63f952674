#include "lq/param/map_validity.h"

#include <cmath>
#include <string>

#include "lq/param/cut_mesh.h"
#include "lq/util/errors.h"

namespace lq {
namespace {

//! Twice the signed (u,v) area at or below which a face has no orientation (the flip counts'
//! threshold, grid units²).
constexpr double kNoOrientationArea = 1e-10;

double twice_area(const Eigen::MatrixXd& uv, Eigen::Index f) {
  return (uv(f, 2) - uv(f, 0)) * (uv(f, 5) - uv(f, 1)) - (uv(f, 4) - uv(f, 0)) * (uv(f, 3) - uv(f, 1));
}

//! Signed angle at corner k of face f between its two edges, in (−π, π].
double corner_angle(const Eigen::MatrixXd& uv, Eigen::Index f, int k) {
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  const double ax = uv(f, 2 * a) - uv(f, 2 * k), ay = uv(f, 2 * a + 1) - uv(f, 2 * k + 1);
  const double bx = uv(f, 2 * b) - uv(f, 2 * k), by = uv(f, 2 * b + 1) - uv(f, 2 * k + 1);
  return std::atan2(ax * by - ay * bx, ax * bx + ay * by);
}

}  // namespace

std::vector<int> vertex_quarters(const TriMesh& mesh, const std::vector<Singularity>& singularities) {
  std::vector<int> q(mesh.n_vertices(), 0);
  for (const Singularity& s : singularities) {
    if (s.vertex < 0 || size_t(s.vertex) >= q.size())
      throw InputError("map validity: singularity at vertex " + std::to_string(s.vertex) + " of a mesh of " +
                       std::to_string(q.size()) + " vertices");
    q[size_t(s.vertex)] = s.quarters;
  }
  return q;
}

VertexWindings vertex_windings(const TriMesh& mesh, const Eigen::MatrixXd& corner_uv,
                               const std::vector<int>& quarters, const std::vector<char>& no_orientation,
                               bool boundary_aligned) {
  const size_t nv = mesh.n_vertices(), nf = mesh.n_faces();
  if (size_t(corner_uv.rows()) != nf || corner_uv.cols() != 6)
    throw InputError("map validity: corner (u,v) of another mesh");
  if ((!quarters.empty() && quarters.size() != nv) || (!no_orientation.empty() && no_orientation.size() != nf))
    throw InputError("map validity: indices or degenerate flags of another mesh");
  std::vector<char> oriented(nf);
  for (size_t f = 0; f < nf; ++f)
    oriented[f] = twice_area(corner_uv, Eigen::Index(f)) > kNoOrientationArea &&
                  (no_orientation.empty() || !no_orientation[f]);
  VertexWindings w;
  w.excess_quarters.assign(nv, 0);
  w.judged.assign(nv, 0);
  for (auto v : mesh.vertices()) {
    const bool boundary = mesh.is_boundary(v);
    if (boundary && !boundary_aligned) continue;
    double angle = 0;
    bool ok = true, any = false;
    for (auto f : mesh.vf_range(v)) {
      any = true;
      if (!oriented[size_t(f.idx())]) {
        ok = false;
        break;
      }
      angle += corner_angle(corner_uv, f.idx(), corner_index(mesh, f, v));
    }
    if (!any) continue;
    if (!ok) {
      ++w.unjudged;
      continue;
    }
    const int q = quarters.empty() ? 0 : quarters[size_t(v.idx())];
    const double expected = (boundary ? M_PI : 2 * M_PI) - q * M_PI / 2;
    const int excess = int(std::lround((angle - expected) / (M_PI / 2)));
    w.judged[size_t(v.idx())] = 1;
    w.excess_quarters[size_t(v.idx())] = excess;
    // Inside a legitimate excess is a multiple of 4 quarters, on an aligned boundary of 2; half a
    // turn off is not round-off.
    if (std::abs(excess) >= 2) {
      w.branch.push_back(v.idx());
      w.boundary_branch += boundary;
    }
  }
  return w;
}

}  // namespace lq
