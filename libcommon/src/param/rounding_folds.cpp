#include "lq/param/rounding_folds.h"

namespace lq {

FoldCheck unintended_fold_check(const CutMesh& cut, const ProjectedCross& cross,
                                const std::vector<char>& degenerate, int rings) {
  FoldCheck check;
  check.rings = rings;
  const size_t nf = cut.corner_copy.size() / 3;
  for (size_t f = 0; f < nf; ++f) {
    if (cross.reversed[f] || degenerate[f]) continue;
    std::array<int, 6> t;
    for (int k = 0; k < 3; ++k) {
      t[2 * k] = 2 * cut.corner_copy[3 * f + k];
      t[2 * k + 1] = t[2 * k] + 1;
    }
    check.positive.push_back(t);
  }
  return check;
}

}  // namespace lq
