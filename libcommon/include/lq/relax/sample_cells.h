#pragma once
//! \file sample_cells.h
//! \brief A point set split in octants, each part represented by one of its own points: what
//! lets a bound on a 1-Lipschitz function of the points (a distance to a surface) be checked on
//! a few representatives instead of every point. For a part of radius r around its
//! representative c (every member within r of c), f(x) <= f(c) + r for all members.
//!
//! Parts are split lazily, on the first call that needs their children: by the octants of their
//! bounding box's centre, or into single points when the octants do not separate them.

#include <functional>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace lq::relax {

//! \brief One part: members order[begin, end), its representative, radius and value there.
struct SampleCell {
  int begin = 0, end = 0;
  int representative = -1;  //!< a member (index into the points)
  double radius = 0;        //!< largest distance of a member from the representative
  double value = 0;         //!< f at the representative
  int label = -1;           //!< what f reported with it (e.g. the nearest element)
  int first_child = -1, children = 0;  //!< after splitting: cells [first_child, first_child + children)
};

class SampleCells {
 public:
  //! f(x) and a label of the caller's choice (e.g. the element of a mesh nearest to x).
  using Function = std::function<std::pair<double, int>(const Eigen::Vector3d&)>;
  //! What to do with a part: leave it out, keep it as it is, or look at its children.
  enum class Decision { Drop, Keep, Split };

  //! \param[in] points at least one point.
  SampleCells(std::vector<Eigen::Vector3d> points, Function f);

  //! \brief The exact maximum of f over all points: parts are split only while their bound
  //! f(c) + r exceeds the largest value found so far.
  double max_value();
  //! \brief The parts `decide` keeps, found from the whole set down; a single point (radius 0)
  //! asked to split is kept.
  std::vector<int> select(const std::function<Decision(const SampleCell&)>& decide);

  const SampleCell& cell(int i) const { return cells_[size_t(i)]; }
  const Eigen::Vector3d& point(int i) const { return points_[size_t(i)]; }
  int size(const SampleCell& c) const { return c.end - c.begin; }
  //! \brief The points of part c (indices into the points).
  std::vector<int> members(const SampleCell& c) const { return {order_.begin() + c.begin, order_.begin() + c.end}; }

 private:
  int make_cell(int begin, int end);
  void split(int i);

  std::vector<Eigen::Vector3d> points_;
  Function f_;
  std::vector<int> order_;
  std::vector<SampleCell> cells_;
};

}  // namespace lq::relax
