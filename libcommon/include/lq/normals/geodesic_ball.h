#pragma once
//! \file geodesic_ball.h
//! \brief Geodesic neighbourhoods B_r(f) of a face barycenter on the input surface (paper §3):
//! the faces within geodesic distance r of c(f), the distance from c(f) to each of their
//! barycenters, and the area of the part of each face that lies inside the ball.
//!
//! Used by the normal filter (§3) and by the curvature estimation of lq-field (§4.3: shape operator
//! over a sigma-sized neighbourhood), so it is self-contained: build a GeodesicBallMesh once per
//! mesh (immutable, shareable between threads), then give each thread its own GeodesicBall
//! (the mutable workspace) and call compute() per source face.
//!
//! Method: a truncated front propagation from c(f) over the vertices in Dijkstra order, with the
//! planar-unfolding triangle update of fast marching (Kimmel & Sethian 1998, "virtual source"
//! form): a vertex k of triangle (i,j,k) whose other two vertices carry distances d_i, d_j gets
//! |p_k - s|, where s is the point of the unfolded plane at distance d_i from p_i and d_j from p_j
//! on the far side of edge ij, if the straight ray s->p_k crosses edge ij; otherwise the Dijkstra
//! value min(d_i + |ik|, d_j + |jk|). Label-correcting: an accepted vertex that a later triangle
//! improves is reopened (needed near the source, where the front is strongly curved). The source
//! face's vertices start with their exact Euclidean distance to c(f). The propagation accepts the
//! vertices within r plus the ring of their neighbours just outside (so that faces cut by the rim
//! see final corner distances) and stops there.
//! Face quantities, from the three corner distances d_i:
//! - distance(f') = sqrt(mean d_i² - mean |p_i - c(f')|²): for a planar point source the mean of
//!   |x - s|² over the corners is |c - s|² plus the corners' spread, so this is exact on a plane
//!   (capped by the vertex estimates d_i + |p_i - c(f')|);
//! - area(f') = full area if all corners are within r (|x - s| is convex), else
//!   area(f' ∩ disk(s, r)) computed exactly (circle/triangle intersection), s the virtual source
//!   through the edge of the two nearest corners (of the two mirror points, the one that matches
//!   the third corner's distance). Faces with no corner inside whose edge the circle cuts are
//!   included with their sliver.
//!
//! Accuracy (tested in tests/unit/normals/geodesic_ball_test.cpp):
//! - on a plane, distances of faces inside the ball and all partial areas are exact up to
//!   rounding (their sum is πr² to 1e-9); faces beyond r cut by the rim within 0.1%;
//! - on a sphere (icosphere, level 4) the barycenter distances are within 5% of the exact
//!   geodesic distance beyond two edge lengths;
//! - distances are measured along the surface: a point across a thin gap or fold is reached only
//!   around the connection (never by Euclidean shortcuts or edge hops);
//! - near saddle vertices and boundary corners, where the true geodesic bends around a vertex, the
//!   per-face disk model is an approximation (error of the order of one edge length at the rim).
//! Faces whose part inside the ball is empty are not listed. Faces the front reaches only through
//! degenerate (zero-area) faces are reached through their edges (Dijkstra update), never NaN.
//!
//! Cost: linear in the ball's faces (plus its rim ring), O(ball) memory traffic, no allocation
//! once the buffers are warm.

#include <limits>
#include <memory>
#include <vector>

#include "lq/mesh/mesh_types.h"

namespace lq {

//! \brief One face of a geodesic ball.
struct BallFace {
  int face = -1;        //!< face index (OpenMesh idx)
  double distance = 0;  //!< geodesic distance from the source barycenter c(f) to c(face), model units
  double area = 0;      //!< area of the part of `face` inside the ball, model units squared (> 0)
  int local = -1;       //!< position of `face` in GeodesicBallMesh::face_order() (for callers that
                        //!< keep per-face data in that cache-friendly order)
};

//! \brief Immutable compact copy of a mesh for geodesic propagation (flat arrays: face vertices,
//! face neighbours, vertex-face incidence, per-face 2-D unfoldings). Thread-safe to share.
class GeodesicBallMesh {
 public:
  //! \brief Build the compact arrays once (O(#F)).
  //! \param[in] mesh triangle mesh; may have boundaries, several components, degenerate faces.
  //! \pre mesh is a manifold triangle mesh (OpenMesh guarantees it); it is copied, not referenced.
  //! \param[in] threads threads for the build (>= 1; the result does not depend on it).
  explicit GeodesicBallMesh(const TriMesh& mesh, int threads = 1);
  ~GeodesicBallMesh();
  GeodesicBallMesh(const GeodesicBallMesh&) = delete;
  GeodesicBallMesh& operator=(const GeodesicBallMesh&) = delete;

  int num_faces() const;
  int num_vertices() const;
  //! \brief Area of face f (model units squared).
  double face_area(int f) const;
  //! \brief Longest edge of the mesh (model units).
  double max_edge_length() const;
  //! \brief The internal face order (faces sorted along a Morton curve of their barycenters):
  //!        entry i is an original face index. Processing source faces in this order keeps
  //!        consecutive balls in cache; BallFace::local indexes it.
  const std::vector<int>& face_order() const;

  struct Data;  //!< implementation detail (defined in the .cpp)
  const Data& data() const { return *data_; }

 private:
  std::unique_ptr<Data> data_;
};

//! \brief The workspace of one thread: computes balls one source face at a time, reusing its
//! buffers (no allocation per call once warm). Not thread-safe; use one per thread.
class GeodesicBall {
 public:
  //! \param[in] mesh the compact mesh; must outlive this object.
  explicit GeodesicBall(const GeodesicBallMesh& mesh);
  ~GeodesicBall();
  GeodesicBall(GeodesicBall&&) noexcept;
  GeodesicBall(const GeodesicBall&) = delete;
  GeodesicBall& operator=(const GeodesicBall&) = delete;

  //! \brief Compute B_r(c(source)).
  //! \param[in] source face index in [0, #F).
  //! \param[in] radius r >= 0, model units. r = 0 gives an empty ball (callers treat r = 0 as
  //!            "no filtering").
  //! \return the faces whose part inside the ball has positive area (the source face first unless
  //!         it is degenerate, the others in propagation order), each with its barycenter distance
  //!         and partial area. Deterministic: the same call gives the same list, bit for bit.
  //!         The reference stays valid until the next compute() call.
  //! \throw InputError if source is out of range or radius is negative or not finite.
  const std::vector<BallFace>& compute(int source, double radius);

  //! \brief Geodesic distance from c(source) to vertex v after compute(); +infinity for vertices
  //!        the front did not reach. Vertices within the radius and their neighbours (the ring
  //!        just outside) are final; vertices farther out carry upper bounds.
  double vertex_distance(int v) const;
  //! \brief The vertices reached by the last compute() (distance <= radius), in acceptance order.
  const std::vector<int>& vertices() const;

  struct Work;  //!< implementation detail (defined in the .cpp)

 private:
  const GeodesicBallMesh* mesh_;
  std::unique_ptr<Work> work_;
};

//! \brief Convenience for one-off queries (builds a GeodesicBallMesh each call: use the classes for
//!        many queries).
//! \param[in] mesh triangle mesh. \param[in] source face index. \param[in] radius r >= 0, model units.
//! \throw InputError as GeodesicBall::compute.
std::vector<BallFace> geodesic_ball(const TriMesh& mesh, int source, double radius);

//! \brief Area of the intersection of a planar triangle with a disk (exact).
//! \param[in] a,b,c triangle corners (2-D, any orientation). \param[in] center,radius the disk.
//! \return the area, in squared units of the input. Exposed for tests and reuse.
double triangle_disk_area(const double a[2], const double b[2], const double c[2],
                          const double center[2], double radius);

}  // namespace lq
