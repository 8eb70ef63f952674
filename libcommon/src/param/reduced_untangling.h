#pragma once
//! \file reduced_untangling.h
//! \brief The untangling energy of the repair (repair_injectivity.h) over the reduced variables:
//! x = P y + q solves the map's constraints with the integers and every vertex outside the region
//! pinned, and E(y) = Σ_f w_f f_ε(G_f u_f(x)) over the faces whose corners move.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "lq/mesh/mesh_types.h"
#include "lq/param/cut_mesh.h"
#include "lq/param/projected_cross.h"

namespace lq::repair {

//! \brief Per face f: J_f = G_f u_f, u_f = (u0 v0 u1 v1 u2 v2) of its corners, J in the target
//! frame (reflected where a reversed cross must stay unflipped), and the weight A(f̂)/S(f)².
struct FaceFrames {
  std::vector<Eigen::Matrix<double, 4, 6>> G;
  Eigen::VectorXd weight;  //!< 0 for faces without energy (zero area)
  //! 1 where the frame is reflected (a reversed cross the map left unflipped): there J = Id is not
  //! the map E_orient asks for, so the rotation term leaves the face out.
  std::vector<char> reflected;
};

//! \brief The frames of every face (orientation_energy.h's frame_jacobians, so that J is exactly
//! the Jacobian E_orient measures). \param[in] flip see repair_region.h's flip_targets
FaceFrames face_frames(const TriMesh& mesh, const ProjectedCross& cross, const Eigen::VectorXd& target_length,
                       const std::vector<char>& flip);

//! \brief The reduced problem of one region.
class ReducedUntangling {
 public:
  //! \throw SolverError if the pinned rows contradict C (x0 does not satisfy C x = d).
  ReducedUntangling(const CutMesh& cut, const FaceFrames& frames, const Eigen::SparseMatrix<double>& C,
                    const Eigen::VectorXd& d, const std::vector<int>& fixed,
                    const std::vector<char>& movable_vertex, const Eigen::VectorXd& x0);

  //! The reduced variables of x0.
  const Eigen::VectorXd& y0() const { return y0_; }
  Eigen::Index size() const { return y0_.size(); }
  //! Faces whose energy depends on y.
  size_t faces() const { return face_.size(); }
  //! The full map x = P y + q (of the whole problem only, not of a part from split()).
  Eigen::VectorXd map(const Eigen::VectorXd& y) const { return P_ * y + q_; }

  //! \brief The independent parts: the moving faces grouped so that no two groups share a reduced
  //! variable, each a problem of its own over its variables (E is their sum, and the Hessian is
  //! block diagonal over them). A part's y is `y_whole(part.variables())`. With `separate` false,
  //! one part: the whole problem in the same form.
  std::vector<ReducedUntangling> split(bool separate = true) const;
  //! The variables of a part from split() among the whole problem's.
  const std::vector<int>& variables() const { return variables_; }
  //! Mesh face of moving face k.
  int face(size_t k) const { return face_[k]; }
  //! Twice the signed (u,v) area of every moving face, in the order of face(k).
  Eigen::VectorXd signed_areas(const Eigen::VectorXd& y) const;

  //! E(y) = Σ_f w_f [f_ε(J_f) + ρ ‖J_f − Id‖²]: the untangling energy plus, with rotation ρ > 0,
  //! E_orient's own term, which unlike f_ε tells a rotated face from an aligned one (a ring that
  //! winds twice round a vertex has faces rotated up to a full turn). Reflected frames get no ρ term.
  double energy(const Eigen::VectorXd& y, double epsilon, double lambda, double rotation = 0) const;
  //! min det J over the faces that move.
  double min_det(const Eigen::VectorXd& y) const;
  //! E(y) with its gradient and the sum of the per-face projected Hessians, Pᵀ H P (both triangles).
  //! The Hessian's pattern is the same on every call (every entry any face can reach, and the whole
  //! diagonal, stored even when zero), so a factorization can keep its symbolic analysis.
  double assemble(const Eigen::VectorXd& y, double epsilon, double lambda, double rotation,
                  Eigen::VectorXd& gradient, Eigen::SparseMatrix<double>& hessian) const;

 private:
  ReducedUntangling() = default;
  Eigen::Matrix<double, 6, 1> corner_values(const Eigen::VectorXd& xl, size_t k) const;
  void build_hessian_scatter();

  //! One term of Pᵀ H P: entry `pos` of the Hessian's value array gets coeff · (H_f)_{ab}.
  struct Scatter {
    int pos;
    int ab;  // a * 6 + b
    double coeff;
  };

  Eigen::SparseMatrix<double> P_;   // n by n_free
  Eigen::VectorXd q_;               // n
  Eigen::SparseMatrix<double> Pl_;  // the rows of P the moving faces read, m by n_free
  Eigen::VectorXd ql_;              // m
  Eigen::VectorXd y0_;
  std::vector<int> face_;                   // moving faces
  std::vector<std::array<int, 6>> local_;   // their coordinates' rows in Pl
  std::vector<Eigen::Matrix<double, 4, 6>> G_;
  std::vector<double> w_;
  std::vector<char> keeps_frame_;           // 1: the ρ term applies
  std::vector<int> variables_;              // of a part: its variables in the whole problem
  Eigen::SparseMatrix<double> hessian_pattern_;  // n_free by n_free, values 0
  std::vector<Scatter> scatter_;                 // face k's terms: [scatter_begin_[k], scatter_begin_[k+1])
  std::vector<size_t> scatter_begin_;
};

}  // namespace lq::repair
