#pragma once
//! \file implicit_meshes.h
//! \brief Closed test surfaces of known genus meshed from implicit functions: the unstructured,
//! irregular triangulations a scanner or a remesher gives (unlike the regular grids of
//! test_meshes.h), for the validity tests of the whole pipeline.

#include <functional>

#include <Eigen/Core>

#include "test_meshes.h"

namespace lq::test {

//! \brief The level set f = 0 inside `lo`..`hi` by marching tetrahedra on an n³ grid of cubes,
//! each cut into the six tetrahedra around its main diagonal (the same cut in every cube, so that
//! neighbouring cubes agree and the surface is a closed 2-manifold when f > 0 on the box's
//! border). Vertices on one grid edge are shared; triangles face the side where f > 0. A grid value
//! within 1e-9 of 0 is moved to +1e-9 so that no vertex lands on a grid point.
TriangleSoup marching_tetrahedra(const std::function<double(const Eigen::Vector3d&)>& f, const Eigen::Vector3d& lo,
                                 const Eigen::Vector3d& hi, int n);

//! \brief A unit sphere with `handles` (0 to 3) tori joined to it (a smooth union): a closed
//! surface of genus `handles`, meshed by marching_tetrahedra on an n³ grid over [-1.7, 1.7]³.
TriangleSoup sphere_with_handles(int handles, int n);

//! \brief A torus around z (centre radius R, tube radius r) by marching_tetrahedra on an n³ grid:
//! genus 1, an irregular mesh (make_torus gives the regular one).
TriangleSoup implicit_torus(double R, double r, int n);

//! \brief The closed box [0,width]² x [0,thickness] without coincident vertices: n by n cells on
//! each sheet, the side walls one cell high (thickness by width/n), outward oriented, genus 0.
TriangleSoup thin_plate(double width, double thickness, int n);

//! \brief The triangles of a mesh as a soup (for write_obj).
TriangleSoup mesh_soup(const TriMesh& mesh);

}  // namespace lq::test
