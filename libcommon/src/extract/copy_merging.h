#pragma once
// Internal to libcommon/src/extract: unifying the copies of one grid point that a fold-over of the
// map produced (paper §6, Fig. 8; QEx §4.3), step 4 of extract_quads.h.
//
// A copy set is a union-find set of grid points with, per member, the quarter-turn rotation of its
// host chart relative to the set's root. Two kinds of joins exist:
// - exact joins: a trace that crossed a fold and came back to the same (u,v) (zero length), or a
//   mesh edge that the map collapses onto one integer point; both ends are the same point of the
//   cancelled map by construction;
// - fold joins (Stallings folding): two traced edges that leave one copy set with the same label
//   end at the same (u,v), so their ends are copies too. That reasoning holds only where the
//   labels are reliable and the two ends are on one fold: it is false inside the flipped fans
//   around cones, and a join made there feeds further wrong joins across the surface.
// A third kind, close joins (join_copies), unites two grid points whose traces end in one slot of
// a third point; it is guarded by max_distance only.
// Exact joins are copies by construction (a path on the surface maps to one (u,v) point), however
// far apart the fold put them. Fold joins are guarded: no member of the one set may be farther
// than max_distance in 3-D from a member of the other (a true copy lies within the fold, inside
// one grid cell; judging the two ends only would let joins chain copies across the surface); a member must lie on a flipped sheet or on the fold line, the source set
// must hold no cone (around a cone the labels say nothing about which ends coincide), and the source set at most max_fold_depth fold joins away from an exact join (so no chain
// can run across the mesh).

#include <vector>

#include "extract_types.h"

namespace lq::extract_detail {

//! Guards of the copy merging.
struct CopyMergeLimits {
  double max_distance = 0.0;      //!< model units; no two members of a set farther apart
  int max_fold_depth = 3;         //!< fold joins that may build on each other
  int max_rounds = 16;            //!< rounds of fold joining before it counts as runaway
  double max_fold_share = 0.03;   //!< fold-joined points / all grid points before it counts as runaway
};

//! What the copy merging did.
struct CopyMergeReport {
  int exact_joins = 0;         //!< exact joins made
  int close_joins = 0;         //!< join_copies joins made
  int fold_joins = 0;          //!< fold joins made (0 after a fall-back)
  int rejected_far = 0;        //!< fold joins refused: the ends are farther apart than max_distance
  int rejected_cone = 0;       //!< copy sets not folded from: a member is a cone
  int rejected_unflipped = 0;  //!< fold joins refused: no member on a flipped sheet or fold line
  int rejected_depth = 0;      //!< fold joins refused: the source set is max_fold_depth deep
  int rounds = 0;              //!< rounds of fold joining run
  bool capped = false;         //!< max_rounds reached while joins were still being made
  bool too_many = false;       //!< fold joins exceeded max_fold_share of the grid points
  bool fell_back = false;      //!< fold joins were undone (capped or too_many)
  double max_join_distance = 0.0;  //!< largest 3-D distance between the two ends of a fold join
};

class CopyMerger {
 public:
  CopyMerger(const std::vector<GridPoint>& gps, const std::vector<Slot>& slots, const CopyMergeLimits& limits);

  //! \brief Join the copies p and q given the rotation of the chart map q host -> p host.
  //! \return true if joined (false: already one set).
  bool join_exact(int p, int q, int r_qp);
  //! \brief The same for copies that are only likely ones: refused (counted in rejected_far) when
  //! p and q are farther apart than max_distance in 3-D.
  bool join_copies(int p, int q, int r_qp);
  //! \brief Stallings-style folding, guarded as the file comment says; undone when it runs away.
  void fold_same_label_edges();

  //! \brief Root of x's set; r receives the rotation of the chart map x host -> root host.
  int find(int x, int& r);
  int find(int x) {
    int r;
    return find(x, r);
  }
  const CopyMergeReport& report() const { return report_; }

 private:
  bool unite(int p, int q, int r_qp, int depth, bool guarded);
  bool any_member(int root, bool (*pred)(const GridPoint&)) const;
  // The largest 3-D distance between a member of set a and a member of set b (roots): a guarded
  // join is judged on it, not on the two grid points that prompted it, so that joins cannot chain
  // copies farther apart than max_distance into one set.
  double farthest_apart(int a, int b) const;

  const std::vector<GridPoint>& gps_;
  const std::vector<Slot>& slots_;
  CopyMergeLimits limits_;
  CopyMergeReport report_;
  std::vector<int> parent_, prot_, depth_;
  std::vector<std::vector<int>> members_;  // per root
};

}  // namespace lq::extract_detail
