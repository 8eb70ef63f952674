#include "lq/relax/sample_cells.h"

#include <algorithm>
#include <array>
#include <numeric>

#include <Eigen/Geometry>

namespace lq::relax {

SampleCells::SampleCells(std::vector<Eigen::Vector3d> points, Function f)
    : points_(std::move(points)), f_(std::move(f)), order_(points_.size()) {
  std::iota(order_.begin(), order_.end(), 0);
  if (!points_.empty()) make_cell(0, int(points_.size()));
}

// The member nearest to the bounding box's centre represents the part: the radius around it is
// at most the box's diagonal.
int SampleCells::make_cell(int begin, int end) {
  Eigen::AlignedBox3d box;
  for (int k = begin; k < end; ++k) box.extend(points_[size_t(order_[size_t(k)])]);
  const Eigen::Vector3d mid = box.center();
  SampleCell c;
  c.begin = begin;
  c.end = end;
  double best = -1;
  for (int k = begin; k < end; ++k) {
    const double d = (points_[size_t(order_[size_t(k)])] - mid).squaredNorm();
    if (best < 0 || d < best) best = d, c.representative = order_[size_t(k)];
  }
  const Eigen::Vector3d& rep = points_[size_t(c.representative)];
  for (int k = begin; k < end; ++k) c.radius = std::max(c.radius, (points_[size_t(order_[size_t(k)])] - rep).norm());
  std::tie(c.value, c.label) = f_(rep);
  cells_.push_back(c);
  return int(cells_.size()) - 1;
}

void SampleCells::split(int i) {
  if (cells_[size_t(i)].children > 0 || size(cells_[size_t(i)]) <= 1) return;
  const int begin = cells_[size_t(i)].begin, end = cells_[size_t(i)].end;
  Eigen::AlignedBox3d box;
  for (int k = begin; k < end; ++k) box.extend(points_[size_t(order_[size_t(k)])]);
  const Eigen::Vector3d mid = box.center();
  const auto octant = [&](int p) {
    const Eigen::Vector3d& x = points_[size_t(p)];
    return int(x.x() >= mid.x()) | int(x.y() >= mid.y()) << 1 | int(x.z() >= mid.z()) << 2;
  };
  // Counting sort by octant (stable: the members keep their order within each octant).
  std::array<int, 9> start{};
  for (int k = begin; k < end; ++k) ++start[size_t(octant(order_[size_t(k)])) + 1];
  for (size_t o = 1; o < start.size(); ++o) start[o] += start[o - 1];
  std::vector<int> sorted(size_t(end - begin));
  std::array<int, 8> next{};
  for (size_t o = 0; o < 8; ++o) next[o] = start[o];
  for (int k = begin; k < end; ++k) sorted[size_t(next[size_t(octant(order_[size_t(k)]))]++)] = order_[size_t(k)];
  std::copy(sorted.begin(), sorted.end(), order_.begin() + begin);
  std::vector<std::pair<int, int>> ranges;
  for (size_t o = 0; o < 8; ++o)
    if (start[o + 1] > start[o]) ranges.emplace_back(begin + start[o], begin + start[o + 1]);
  // Points the octants cannot tell apart (a box too thin for its centre to separate them).
  if (ranges.size() == 1) {
    ranges.clear();
    for (int k = begin; k < end; ++k) ranges.emplace_back(k, k + 1);
  }
  const int first = int(cells_.size());
  for (const auto& [b, e] : ranges) make_cell(b, e);
  cells_[size_t(i)].first_child = first;
  cells_[size_t(i)].children = int(ranges.size());
}

double SampleCells::max_value() {
  if (cells_.empty()) return 0;
  double best = cells_[0].value;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    if (!(cells_[size_t(i)].value + cells_[size_t(i)].radius > best)) continue;
    split(i);
    for (int k = 0; k < cells_[size_t(i)].children; ++k) {
      const int child = cells_[size_t(i)].first_child + k;
      best = std::max(best, cells_[size_t(child)].value);
      stack.push_back(child);
    }
  }
  return best;
}

std::vector<int> SampleCells::select(const std::function<Decision(const SampleCell&)>& decide) {
  std::vector<int> kept, stack;
  if (!cells_.empty()) stack.push_back(0);
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const Decision d = decide(cells_[size_t(i)]);
    if (d == Decision::Drop) continue;
    if (d == Decision::Split) split(i);
    if (d == Decision::Keep || cells_[size_t(i)].children == 0) {
      kept.push_back(i);
      continue;
    }
    for (int k = cells_[size_t(i)].children - 1; k >= 0; --k) stack.push_back(cells_[size_t(i)].first_child + k);
  }
  return kept;
}

}  // namespace lq::relax
