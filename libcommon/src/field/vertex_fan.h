#pragma once
// Internal to lq_field: the faces around a vertex in counter-clockwise order, shared by the
// curvature and the index computations so that both walk the same loop.

#include <vector>

#include <Eigen/Core>

#include "lq/mesh/mesh_types.h"

namespace lq::detail {

// out[k] is an outgoing halfedge of v with face f_k = face(out[k]); the f_k follow each other
// counter-clockwise about the outward side. Crossing k (k >= 1) goes from f_{k-1} to f_k across
// edge(out[k]). Interior vertices: the loop closes (crossing 0 goes from f_{m-1} to f_0 across
// edge(out[0])). Boundary vertices: out[0] runs along the boundary (v -> u) and f_{m-1} holds the
// other boundary edge (w -> v); there is no crossing 0.
struct VertexFan {
  std::vector<HalfedgeHandle> out;
  bool boundary = false;
};

VertexFan vertex_fan(const TriMesh& mesh, VertexHandle v);

// The value of an edge quantity x_e (stored left -> right) for the counter-clockwise crossing
// into face(g): +x_e if g is halfedge 1 of its edge, -x_e if it is halfedge 0.
inline double ccw_sign(HalfedgeHandle g) { return (g.idx() & 1) ? 1.0 : -1.0; }

// The sum of the fan's corner angles at its vertex, each measured in the filtered plane of its face
// (the corner's two edges projected along that face's normal). With unfiltered normals: the fan
// angle (2 pi minus the angle defect at interior vertices).
double fan_angle_in_planes(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const VertexFan& fan);

// Boundary vertices only: the turn psi from T(ê_b) to -ê_a about n̂_{f_0}, where ê_a and ê_b are
// the two boundary edges leaving v projected into the filtered planes of f_0 and f_{m-1}, and T the
// transport from f_{m-1} to f_0, on the branch nearest pi minus the fan's corner angles measured
// in the filtered planes. With unfiltered normals: pi minus the fan angle (geodesic curvature).
double boundary_turn(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const VertexFan& fan);

}  // namespace lq::detail
