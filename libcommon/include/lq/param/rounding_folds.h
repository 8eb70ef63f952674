#pragma once
//! \file rounding_folds.h
//! \brief The parametrization's FoldCheck (lq/solver/mixed_integer_solver.h): the faces whose
//! rounding-time fold-overs count as unintended, as ParamStats::flipped_other and the injectivity
//! repair count them. A face with a reversed projected cross (projected_cross.h) may end either
//! way, a face without area in space has no orientation: both are left out; every other face must
//! keep a positive (u,v) area.

#include <vector>

#include "lq/param/cut_mesh.h"
#include "lq/param/projected_cross.h"
#include "lq/solver/mixed_integer_solver.h"

namespace lq {

//! \param[in] cut         vertex copies (u of copy c at x[2c], v at x[2c + 1], seamless_constraints.h)
//! \param[in] cross       projected crosses (#F)
//! \param[in] degenerate  #F, 1 for faces without area (OrientationEnergy::degenerate)
//! \param[in] rings       neighbourhood radius of the local update (FoldCheck::rings)
FoldCheck unintended_fold_check(const CutMesh& cut, const ProjectedCross& cross,
                                const std::vector<char>& degenerate, int rings = 3);

}  // namespace lq
