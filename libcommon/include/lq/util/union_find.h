#pragma once
//! \file union_find.h
//! \brief Disjoint sets over 0..n-1 with path halving: mesh components, corner classes of a
//! soup, classes of coordinates tied by iso-line equalities.

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace lq {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n = 0) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }

  //! \brief The root of x's class.
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  //! \brief Join the classes of a and b; b's root becomes the root of both.
  //! \return false if a and b were already in one class.
  bool unite(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent_[a] = b;
    return true;
  }
  //! \brief Join the classes of a and b under the smaller of their roots, so that each class's
  //! root is its smallest element whatever the order of the unions.
  bool unite_keep_smallest(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent_[std::max(a, b)] = std::min(a, b);
    return true;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace lq
