#pragma once
// A per-element 0/1 vector as a PLY column of `n` rows (zeros past the vector's end, so an
// empty vector writes all zeros).
#include <vector>

#include <Eigen/Core>

namespace lq::formats {

inline Eigen::VectorXd flag_column(const std::vector<char>& v, Eigen::Index n) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  for (size_t k = 0; k < v.size() && Eigen::Index(k) < n; ++k) out[Eigen::Index(k)] = v[k];
  return out;
}

}  // namespace lq::formats
