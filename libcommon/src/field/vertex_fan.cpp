#include "vertex_fan.h"

#include <cmath>

#include <Eigen/Geometry>

#include "lq/field/transport_angle.h"

namespace lq::detail {

VertexFan vertex_fan(const TriMesh& mesh, VertexHandle v) {
  VertexFan fan;
  HalfedgeHandle start = mesh.halfedge_handle(v);
  if (!start.is_valid()) return fan;  // isolated vertex
  if (mesh.is_boundary(v)) {
    // OpenMesh keeps a boundary vertex's halfedge on the boundary (no face on its left).
    HalfedgeHandle hb = start;
    if (!mesh.is_boundary(hb)) {
      for (auto h : mesh.voh_range(v))
        if (mesh.is_boundary(h)) { hb = h; break; }
    }
    fan.boundary = true;
    HalfedgeHandle g = mesh.opposite_halfedge_handle(mesh.prev_halfedge_handle(hb));
    while (!mesh.is_boundary(g) && fan.out.size() <= mesh.n_faces()) {
      fan.out.push_back(g);
      g = mesh.opposite_halfedge_handle(mesh.prev_halfedge_handle(g));
    }
    return fan;
  }
  HalfedgeHandle g = start;
  do {
    fan.out.push_back(g);
    g = mesh.opposite_halfedge_handle(mesh.prev_halfedge_handle(g));
  } while (g != start && fan.out.size() <= mesh.n_faces());
  return fan;
}

double fan_angle_in_planes(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const VertexFan& fan) {
  if (fan.out.empty()) return 0;
  const Eigen::Vector3d p = to_eigen(mesh.point(mesh.from_vertex_handle(fan.out.front())));
  double angles = 0;
  for (HalfedgeHandle h : fan.out) {
    const Eigen::Vector3d n = normals.row(mesh.face_handle(h).idx()).transpose();
    Eigen::Vector3d a = to_eigen(mesh.point(mesh.to_vertex_handle(h))) - p;
    Eigen::Vector3d b = to_eigen(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)))) - p;
    a -= n.dot(a) * n;
    b -= n.dot(b) * n;
    angles += std::atan2(a.cross(b).norm(), a.dot(b));
  }
  return angles;
}

double boundary_turn(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const VertexFan& fan) {
  auto normals_of_face = [&](HalfedgeHandle h) -> Eigen::Vector3d {
    return normals.row(mesh.face_handle(h).idx()).transpose();
  };
  const Eigen::Vector3d n0 = normals_of_face(fan.out.front());
  const Eigen::Vector3d nl = normals_of_face(fan.out.back());
  const HalfedgeHandle first = fan.out.front();
  const HalfedgeHandle last_in = mesh.prev_halfedge_handle(fan.out.back());  // w -> v
  const Eigen::Vector3d pv = to_eigen(mesh.point(mesh.from_vertex_handle(first)));
  Eigen::Vector3d ea = to_eigen(mesh.point(mesh.to_vertex_handle(first))) - pv;
  Eigen::Vector3d eb = to_eigen(mesh.point(mesh.from_vertex_handle(last_in))) - pv;
  ea -= n0.dot(ea) * n0;
  eb -= nl.dot(eb) * nl;
  const Eigen::Vector3d teb = transport_vector(nl, n0, eb, ea.normalized());
  const double psi = signed_angle(teb, -ea, n0);
  // psi is only known modulo 2 pi; a boundary fan can open wider than 2 pi (wavy scan borders,
  // split non-manifold vertices). Take the branch nearest pi minus the fan's corner angles measured
  // in the filtered planes, which is exact with unfiltered normals.
  const double reference = M_PI - fan_angle_in_planes(mesh, normals, fan);
  return psi + 2 * M_PI * std::round((reference - psi) / (2 * M_PI));
}

}  // namespace lq::detail
