#include "lq/param/intended_folds.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "lq/util/errors.h"

namespace lq {
namespace {

//! Twice the signed (u,v) area at or below which a face counts as flipped (ParamStats' threshold
//! is 1e-10 on twice the area, grid units²).
constexpr double kFlippedTwiceArea = -1e-10;

double twice_uv_area(const Eigen::MatrixXd& uv, Eigen::Index f) {
  return (uv(f, 2) - uv(f, 0)) * (uv(f, 5) - uv(f, 1)) - (uv(f, 4) - uv(f, 0)) * (uv(f, 3) - uv(f, 1));
}

double area_in_space(const TriMesh& mesh, FaceHandle f) {
  auto it = mesh.cfv_iter(f);
  const Eigen::Vector3d p0 = to_eigen(mesh.point(*it++));
  const Eigen::Vector3d p1 = to_eigen(mesh.point(*it++));
  const Eigen::Vector3d p2 = to_eigen(mesh.point(*it));
  return 0.5 * (p1 - p0).cross(p2 - p0).norm();
}

}  // namespace

IntendedFolds classify_folds(const TriMesh& mesh, const ProjectedCross& cross, const Eigen::VectorXd& target_length,
                             const Eigen::MatrixXd& corner_uv, const std::vector<char>& no_orientation) {
  const size_t nf = mesh.n_faces();
  if (size_t(corner_uv.rows()) != nf || corner_uv.cols() != 6 || cross.reversed.size() != nf ||
      size_t(target_length.size()) != nf || (!no_orientation.empty() && no_orientation.size() != nf))
    throw InputError("fold classification: arrays of another mesh");
  std::vector<char> in_fold(nf, 0);
  for (size_t f = 0; f < nf; ++f)
    in_fold[f] = cross.reversed[f] && (no_orientation.empty() || !no_orientation[f]) &&
                 twice_uv_area(corner_uv, Eigen::Index(f)) < kFlippedTwiceArea;
  IntendedFolds out;
  out.refused.assign(nf, 0);
  std::vector<char> seen(nf, 0);
  std::vector<int> stack, members;
  for (size_t start = 0; start < nf; ++start) {
    if (!in_fold[start] || seen[start]) continue;
    ++out.folds;
    members.clear();
    stack.assign(1, int(start));
    seen[start] = 1;
    double uv_cells = 0, space_cells = 0;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      members.push_back(f);
      const double S = target_length[f];
      uv_cells += -0.5 * twice_uv_area(corner_uv, f);
      space_cells += area_in_space(mesh, FaceHandle(f)) / (S * S);
      for (auto g : mesh.ff_range(FaceHandle(f)))
        if (in_fold[size_t(g.idx())] && !seen[size_t(g.idx())]) {
          seen[size_t(g.idx())] = 1;
          stack.push_back(g.idx());
        }
    }
    // One grid cell: the smallest image the extraction could not hide inside one quad; its own area
    // in space: the most the energy ever asks of it (see the file comment).
    if (uv_cells >= 1.0 && uv_cells > space_cells) {
      ++out.refused_folds;
      out.refused_faces += int(members.size());
      out.largest_refused_cells = std::max(out.largest_refused_cells, uv_cells);
      for (int f : members) out.refused[size_t(f)] = 1;
    }
  }
  return out;
}

ProjectedCross withdraw_refused_reversals(const ProjectedCross& cross, const IntendedFolds& folds) {
  ProjectedCross out = cross;
  for (size_t f = 0; f < folds.refused.size(); ++f)
    if (folds.refused[f]) {
      out.w1.row(Eigen::Index(f)) *= -1;
      out.reversed[f] = 0;
    }
  return out;
}

}  // namespace lq
