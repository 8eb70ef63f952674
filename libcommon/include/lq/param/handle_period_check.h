#pragma once
//! \file handle_period_check.h
//! \brief A rounding check that keeps the period of every short handle loop (handle_loops.h)
//! next to its relaxed value: each coordinate of a loop's integer translation must end on the
//! floor or the ceiling of the relaxed one, never a whole unit or more away.
//!
//! Why: the greedy rounding fixes the translations one after another, each at the integer its
//! current conditional mean rounds to; the roundings before it (cone positions, other chains) can
//! pull that mean a unit or more from the relaxed period. Around a thin handle one unit is a
//! large part of its circumference, and a period pulled towards 0 collapses the ring of quads
//! around it. Only loops without holonomy rotation are watched: with a rotation the translation
//! depends on the origin of the chart and says nothing about the loop's size.

#include <vector>

#include "lq/param/handle_loops.h"
#include "lq/solver/mixed_integer_solver.h"

namespace lq {

//! \brief The check over the given loops' forms (loop_form); loops with a rotation are skipped.
RoundingCheck handle_period_check(const std::vector<LoopForm>& loops);

//! \brief Coordinates of the non-rotating loops' periods in x that lie a unit or more from
//! their value in `relaxed_x` (what the check counts, for the figures).
int handle_periods_moved(const std::vector<LoopForm>& loops, const Eigen::VectorXd& relaxed_x,
                         const Eigen::VectorXd& x);

//! \brief Both checks at once: their watched forms side by side, violations added, apart pairs
//! kept (b's renumbered), both told the relaxed optimum. An inactive check is left out.
RoundingCheck combine_checks(const RoundingCheck& a, const RoundingCheck& b);

}  // namespace lq
