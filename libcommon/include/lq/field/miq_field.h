#pragma once
//! \file miq_field.h
//! \brief The mixed-integer smoothest cross field of paper §4.1 and §4.4 (MIQ, Bommes et al. 2009):
//! continuous angles theta and integer period jumps p minimizing E_smooth.

#include <vector>

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"
#include "lq/solver/mixed_integer_solver.h"
#include "lq/util/progress.h"

namespace lq {

//! \brief Result of miq_field.
struct MiqFieldResult {
  Eigen::VectorXd theta;        //!< #F radians
  std::vector<int> period_jump; //!< #E quarter turns (convention of lq/field/cross_field.h)
  int integer_variables = 0;    //!< period jumps left to the solver (edges off the dual forest)
  int fixed_jumps = 0;          //!< jumps fixed between two constrained faces
  int tree_jumps = 0;           //!< jumps fixed to 0 on the dual spanning forest
  int anchor_faces = 0;         //!< faces fixed to theta = 0 in components without constraints
  bool angles_reduced = false;  //!< the free angles were reduced to [-pi/4, pi/4) (see miq_field)
  MixedIntegerResult solver;    //!< figures of solve_mixed_integer
};

//! \brief Minimize E_smooth = sum_e w_e (theta_i + kappa_e + pi/2 p_e - theta_j)^2 over the free
//! angles and the integer jumps, with solve_mixed_integer (greedy rounding).
//!
//! Unknowns (the standard MIQ set-up): theta of every face that is neither constrained nor an
//! anchor (one face per component without constraints, fixed to 0 to remove the free global
//! rotation), and p_e of every interior edge outside the dual spanning forest of
//! lq/field/period_jumps.h grown from the constrained faces. Forest edges carry p = 0; an edge
//! between two fixed faces gets the p its two angles imply (round((theta_j - theta_i - kappa)/(pi/2))).
//! The solver's angles may wander by whole quarter turns along the long paths of the forest of a
//! large mesh (tens of thousands of faces deep), which the jumps then compensate; the field is
//! the same for any such representative, but a stage file stores a jump in 8 bits. When a jump
//! would not fit (|p| > kMaxStoredPeriodJump), every free angle is reduced to [-pi/4, pi/4)
//! (reduce_free_angles) and angles_reduced is set; otherwise the solver's result is returned as is.
//! \param[in] kappa #E radians. \param[in] weights #E. \param[in] constrained #F flags.
//! \param[in] theta_fixed #F radians, read where constrained.
//! \throw SolverError, Cancelled from the solver.
MiqFieldResult miq_field(const TriMesh& mesh, const Eigen::VectorXd& kappa,
                         const Eigen::VectorXd& weights, const std::vector<char>& constrained,
                         const Eigen::VectorXd& theta_fixed, const MixedIntegerOptions& options,
                         const Progress& progress = {});

//! \brief The largest |period jump| a stage file holds (lq.field/1 stores int8).
constexpr int kMaxStoredPeriodJump = 127;

//! \brief Reduce theta of every face with movable[f] to [-pi/4, pi/4) by whole quarter turns k_f
//! and move each interior edge's jump by k_i - k_j (i, j the faces of its halfedges 0 and 1), so
//! that theta_i + kappa + pi/2 p - theta_j, and with it the field and its singularities, stays
//! the same (to round-off).
void reduce_free_angles(const TriMesh& mesh, const std::vector<char>& movable,
                        Eigen::VectorXd& theta, std::vector<int>& period_jump);

}  // namespace lq
