#pragma once
// Internal to libcommon/src/extract: the state of one extraction (extract_quads.h) and its steps,
// one file per step: extract_sanitize.cpp (charts, transitions, exact (u,v)), extract_grid_points.cpp,
// extract_trace.cpp (iso-lines through folds and seams), extract_faces.cpp (fold copies, face
// cycles), extract_quads.cpp (the order of the steps).

#include <unordered_map>
#include <vector>

#include "copy_merging.h"
#include "extract_types.h"
#include "lq/extract/extract_quads.h"
#include "lq/mesh/mesh_types.h"

namespace lq::extract_detail {

class Extractor {
 public:
  Extractor(const TriMesh& mesh, const Parametrization& param, const ExtractOptions& options,
            const Progress& progress, ExtractStats& stats)
      : mesh_(mesh), param_(param), options_(options), progress_(progress), st_(stats) {}

  QuadMesh run();

 private:
  const TriMesh& mesh_;
  const Parametrization& param_;
  const ExtractOptions& options_;
  const Progress& progress_;
  ExtractStats& st_;

  std::vector<FaceRec> faces_;
  std::vector<std::array<double, 6>> raw_;  // input corner uv per face
  std::vector<int> vertex_corner_face_, vertex_corner_k_;  // one corner per vertex
  std::vector<int> vertex_gp_;
  std::vector<char> vertex_singular_;  // the transitions around the vertex compose to a rotation
  std::vector<GridPoint> gps_;
  std::vector<Slot> slots_;
  std::unordered_map<Key, int, KeyHash> point_index_;

  void mark_points_on_cones();

  // The model length of one grid unit: the median over non-degenerate faces of the ratio of
  // 3-D to (u,v) edge length (square root of the area ratio), robust to a few folded faces.
  double estimated_grid_unit() const;

  // ----- setup -------------------------------------------------------------------------------
  void build_faces();

  int corner_of(int f, int v) const;

  // The rotation by a multiple of 90 degrees and the integer translation mapping f's side of the
  // edge onto g's side (edge a->b is local edge kf of f, b->a local edge kg of g).
  Tr raw_transition(int f, int kf, int g, int kg);

  // Corners of the fan around the vertex at corner (f,k), counter-clockwise. For a boundary
  // vertex the fan starts right after the boundary. Calls visit(face, corner, Tr first->face).
  template <class Visit>
  void walk_fan(int f, int k, Visit&& visit) const {
    // Rewind clockwise to the boundary, if any.
    int sf = f, sk = k, steps = 0;
    const int limit = int(faces_.size()) + 1;
    while (faces_[sf].opp[sk] >= 0 && steps++ < limit) {
      const int g = faces_[sf].opp[sk], gk = (faces_[sf].opp_k[sk] + 1) % 3;
      if (g == f && gk == k) break;  // interior vertex: full circle
      sf = g, sk = gk;
    }
    const bool interior = faces_[sf].opp[sk] >= 0;
    if (interior) sf = f, sk = k;
    Tr acc;
    int cf = sf, ck = sk;
    steps = 0;
    while (steps++ < limit) {
      visit(cf, ck, acc);
      const int ke = (ck + 2) % 3;  // incoming edge of the corner; next corner is across it
      const int g = faces_[cf].opp[ke];
      if (g < 0) break;
      acc = compose(faces_[cf].tr[ke], acc);
      ck = faces_[cf].opp_k[ke];
      cf = g;
      if (cf == sf && ck == sk) break;
    }
  }

  // Does the next non-degenerate corner counter-clockwise around the vertex of corner (f,k) (resp.
  // the previous one, clockwise) start at the same ray as this corner ends (resp. starts)? If not
  // (mesh boundary, or a flat degenerate (u,v) triangle turned the ray around), nobody else owns
  // the ray and this corner keeps it closed. Degenerate triangles own no direction.
  bool ray_taken_after(int f, int k) const;
  bool ray_taken_before(int f, int k) const;

  // Snap all corner (u,v) to fixed point and make both sides of each edge agree exactly by
  // propagating one value per vertex through the transitions (QEx's sanitization, simplified).
  void sanitize();
  // stats.branch_vertices: regular interior vertices whose (u,v) 1-ring winds around them twice.
  void count_branch_vertices();

  void count_valences(const QuadMesh& q);
  void keep_manifold_and_count(QuadMesh& q);

  // ----- grid points -------------------------------------------------------------------------
  // Is axis direction d in the sector swept from direction A towards B (angle < 180 degrees, or
  // the half-plane B = -A) in sense s (the face's orientation)? Sectors are half-open in the
  // counter-clockwise sense of (u,v): a positive corner holds A but not B, a negative (flipped) one
  // B but not A. Then a direction along an edge between two corners is counted once with the
  // winding number, also across a fold (+1 - 1 = 0). Rays on the mesh boundary are closed
  // (close_a, close_b) since no neighbour takes them.
  static bool in_sector(P2 A, P2 B, int s, int d, bool half_plane, bool close_a = false, bool close_b = false);

  // Append the directions of one sector in sweep order.
  void add_sector_slots(int gp, int f, P2 start, int entry, P2 A, P2 B, bool half_plane, int hr,
                        bool close_a, bool close_b);

  int new_point(GpType type, int elem, int host, P2 uv);

  Eigen::Vector3d point3(int v) const { return to_eigen(mesh_.point(VertexHandle(v))); }

  void find_grid_points();

  static I64 floor_div(I64 x) { return x >= 0 ? x / kOne : -((-x + kOne - 1) / kOne); }
  static I64 ceil_div(I64 x) { return -floor_div(-x); }

  // Integer points strictly inside segment ab.
  template <class F>
  static void enumerate_segment(P2 a, P2 b, F&& emit) {
    if (a == b) return;
    const bool by_x = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
    const I64 lo = by_x ? std::min(a.x, b.x) : std::min(a.y, b.y);
    const I64 hi = by_x ? std::max(a.x, b.x) : std::max(a.y, b.y);
    I64 i0 = floor_div(lo) + 1, i1 = ceil_div(hi) - 1;
    for (I64 i = i0; i <= i1; ++i) {
      const I64 s = i * kOne;  // strictly between lo and hi
      const double t = double(s - (by_x ? a.x : a.y)) / double(by_x ? (b.x - a.x) : (b.y - a.y));
      const double other = to_d(by_x ? a.y : a.x) + t * to_d(by_x ? (b.y - a.y) : (b.x - a.x));
      const I64 j = I64(std::llround(other));
      for (I64 jj = j - 1; jj <= j + 1; ++jj) {
        const P2 p = by_x ? P2{s, jj * kOne} : P2{jj * kOne, s};
        if (orient(a, b, p) == 0) {
          emit(p);
          break;
        }
      }
    }
  }

  void add_edge_point(int e, int f, int k, P2 p);

  Eigen::Vector3d barycentric(int f, P2 p) const;

  // ----- tracing -----------------------------------------------------------------------------
  bool in_closed(int f, P2 q) const;

  // The grid point at integer q inside closed face f, and which local element holds it.
  int locate(int f, P2 q, int& where) const;

  // The slot of grid point q pointing in direction a of face f's chart; hq receives the rotation
  // of the chart map f -> host chart of q.
  int arrival_slot(int q, int f, int a, int where, int& hq) const;
  // The same for a trace that arrives at vertex grid point q in corner k of f when neither f nor
  // its two neighbours around the vertex own the reverse direction (degenerate or folded corners
  // between): the nearest corner of the fan, either way round, whose slot points along it.
  int arrival_slot_in_fan(int q, int f, int a, int k, int& hq) const;

  // Where a trace stands: face, direction in its chart, entry element, chart rotation from the
  // start face, orientation of the last non-degenerate face, the start point in f's chart.
  struct TraceState {
    int f, d, entry, acc, cur_sign;
    P2 A;
    bool start;  // still in the start face
  };
  // The corners of a face relative to the traced line through A in direction d: which side
  // (left +), and the coordinates along and perpendicular to it.
  struct LineFrame {
    int side[3];
    double along[3], perp[3];
    double edge_x(int k) const;  // where the line crosses local edge k, along it
  };
  static LineFrame line_frame(const FaceRec& fr, P2 A, int d);
  int trace_step_limit() const;
  // The next grid point on the line inside the closed face: records the arrival in sl (or counts
  // a lost grid point). False if the line leaves the face first.
  bool arrive_in_face(Slot& sl, const TraceState& t, const LineFrame& lf);
  // The element through which the line leaves the face: the farthest along, other than the entry.
  static int exit_element(const LineFrame& lf, int entry);
  // Continue across local edge k into the neighbour (reversing the direction across a fold);
  // false at the mesh boundary.
  bool cross_edge(TraceState& t, int k) const;

  // Step 3: follow the iso-line of slot si to the next grid point.
  void trace(int si);

  bool pass_vertex(int& f, int k, P2& A, int& d, int& acc, int& entry, int& cur_sign) const;

  void trace_all();

  // ----- faces -------------------------------------------------------------------------------
  // Both ends of a mesh edge that the map collapses onto one integer point are one grid point:
  // e.g. two adjacent +1/4 cones that the rounding put on the same grid point (together a +1/2
  // point). No trace joins them, since a zero-length edge lies in no direction, so without this
  // each end keeps only the few directions its (degenerate) corners happen to own and the
  // quad loop around the point gets two dangling edges (a non-quad face).
  void unite_collapsed_edges(CopyMerger& merger);
  // A triangle whose (u,v) image is a segment (its three corners on one line, e.g. a long thin
  // triangle between two cones that the rounding put on one iso-line) covers no area: every integer
  // point of the segment is one point of the cancelled map, reached through the triangle from each
  // of its edges. So the grid points of its edges and corners at one (u,v) are copies, however far
  // apart in 3-D the flattening put them. Without this the grid points on the long edge keep only
  // the directions of the face on its other side and the face cycles there stay open (a hole).
  void unite_across_flat_faces(CopyMerger& merger);
  // The grid point of face f's corner or edge element at integer point q of f's chart (-1 if
  // none), and the rotation of the chart map host(grid point) -> f.
  int grid_point_on_element(int f, int element, P2 q, int& r_host_to_f) const;
  // Two traces that end in the same slot of a grid point reached one ray of it from two grid
  // points at the same (u,v): the map squashed the surface between them (zero-area triangles
  // around two cones that the rounding put on one integer point, or a fold whose corners at the
  // target have no angle). They are copies of one point, joined when they are close in 3-D.
  void unite_shared_arrivals(CopyMerger& merger);
  // Rotation of the chart map from the host face of vertex v's grid point (the first face of its
  // fan) to face f of the fan.
  int chart_rotation(int v, int f) const;

  struct GSlot {
    int slot;  // member slot that realises this group slot
    bool gap_after;
    bool removed;
    int target_group = -1, target_index = -1;
  };

  Eigen::Vector3d face_normal3(int f) const;

  // Outgoing edges of a set of unified copies. Their quarter-turn labels are unreliable next to
  // singular vertices (a +1/4 and a -1/4 singularity folded onto each other are common in
  // least-squares maps), so the edges are ordered by the angle of their far end around the
  // surface normal, one edge per neighbouring group.
  void build_merged_slots(int G, const std::vector<int>& mem, const std::vector<int>& group, const std::vector<int>& rep,
                          std::vector<GSlot>& out) const;

  // Two neighbouring edges of a single grid point that end at one set of unified copies bound a
  // face that the unification collapsed (fold copies a grid step apart were joined): they are one
  // edge, so the later one is dropped (as a fold-internal one, which leaves no hole) and arrivals
  // at it go to the first.
  void join_parallel_slots(std::vector<GSlot>& list, const std::vector<int>& group,
                           const std::vector<std::vector<int>>& members, std::vector<int>& slot_gindex);

  CopyMergeLimits merge_limits() const;

  void merge_copies(CopyMerger& merger);

  void keep_unclosed_position(const std::vector<int>& cycle, const std::vector<int>& rep);

  // The sets of unified copies (groups) and the outgoing edges of each, built by build_mesh.
  struct CopyGroups {
    std::vector<int> group;                  // grid point -> group
    std::vector<std::vector<int>> members;   // group -> grid points
    std::vector<int> rep;                    // group -> the copy whose position the vertex takes
    std::vector<std::vector<GSlot>> slots;   // group -> outgoing edges, counter-clockwise
    std::vector<int> slot_gindex;            // single-point groups: member slot -> index in slots
    std::vector<char> merged;                // the group unifies several copies
  };
  // The half-edges of all groups in one numbering, and the face permutation over them.
  struct HalfEdges {
    std::vector<int> offset;           // group -> its first half-edge (size: groups + 1)
    std::vector<int> next;             // the next half-edge of the face cycle, -1 if none
    std::vector<char> crosses_boundary, crosses_removed;  // the turn to next passed a gap / a removed edge
    std::vector<int> group_of_half;
  };

  // The union-find sets of the merger as numbered groups, each with its best-oriented copy.
  CopyGroups group_copies(CopyMerger& merger);
  // The outgoing edges of a group of one grid point: its own slots (fold-internal and dead ones
  // marked removed), neighbouring edges to one copy set joined.
  void list_single_point_slots(int G, CopyGroups& cg);
  // The outgoing edges of a group of several copies (build_merged_slots), and its position.
  void list_unified_slots(int G, CopyGroups& cg);
  // The slot of group(q) that a trace from source_group arriving at member slot t of q takes.
  int group_slot_of_arrival(const CopyGroups& cg, int source_group, int t, int q) const;
  // Each group edge's target slot; edges whose target does not point back are removed.
  void match_reciprocal_slots(CopyGroups& cg);
  // next = the clockwise neighbour of the arriving slot at the target group.
  HalfEdges link_half_edges(const CopyGroups& cg) const;
  // The angular order of a unified point's edges (build_merged_slots) is wrong where the copies
  // sit off to one side of their neighbours or the neighbours lie on one side (cones rounded onto
  // adjacent integer points): the face cycles through it then pinch several quads into one. So
  // the other cyclic orders of such a point's edges are tried, and the first in which every face
  // cycle through it closes as a quad of four distinct points is kept (a complete disk of quads;
  // an order that closes only some of them could overlap faces elsewhere, so the angular order
  // stays then).
  void choose_unified_orders(const CopyGroups& cg, HalfEdges& he);
  // A unified point without boundary gap or removed edge, of 3 to 6 edges.
  bool order_is_free(const CopyGroups& cg, int G) const;
  // Face cycles through group G that close after four distinct groups.
  int quads_through(const CopyGroups& cg, const HalfEdges& he, int G) const;
  // Turn the arrivals at G according to the cyclic order of its slots.
  void apply_order(const CopyGroups& cg, HalfEdges& he, int G, const std::vector<int>& order) const;
  // Follow the face permutation; closed cycles become faces, the others are counted.
  QuadMesh emit_face_cycles(const CopyGroups& cg, const HalfEdges& he);

  // Step 4: unify copies, one edge per neighbour, face cycles.
  QuadMesh build_mesh();
};

}  // namespace lq::extract_detail
