#pragma once
//! \file test_meshes.h
//! \brief Meshes with known answers, generated in the tests, and paths to shared data.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <map>
#include <utility>

#include "lq/mesh/mesh_types.h"
#include "lq/mesh/parametrization.h"
#include "lq/mesh/quad_mesh.h"

namespace lq::test {

//! \brief A flat nx by ny grid of squares (each split into two triangles) in the z=0 plane,
//! spanning [0,width] x [0,height]. Normals point to +z.
TriMesh make_grid(int nx, int ny, double width = 1.0, double height = 1.0);
//! \brief A subdivided icosahedron projected onto the sphere of the given radius (level 0 = 20
//! faces, each level multiplies by 4). Outward orientation.
TriMesh make_icosphere(int level, double radius = 1.0);
//! \brief A torus around z with major radius R and minor radius r, nu by nv quads split in two.
TriMesh make_torus(double R, double r, int nu, int nv);
//! \brief The closed surface of the cube [0,size]^3, each side an n by n grid, outward oriented.
TriMesh make_cube(int n, double size = 1.0);
//! \brief An open cylinder of the given radius and height around z, nu around by nv along.
TriMesh make_cylinder(double radius, double height, int nu, int nv);
//! \brief A planar fan of k sectors around a centre vertex, each its own chart [0,K]² of r by r
//! mesh squares (s along ray i, t along ray i+1); across each ray the charts differ by a quarter
//! turn, so the centre is a cone of valence k. interior maps (sector, a·100 + b) to the mesh
//! vertex off the rays at (a, b) of that sector's r by r lattice.
struct ConeFan {
  TriMesh mesh;
  Parametrization param;
  std::map<std::pair<int, int>, int> interior;
};
ConeFan make_cone_fan(int k, int K, int r);
//! \brief Points and triangles as a file stores them (no connectivity built).
struct TriangleSoup {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
};
//! \brief A closed plate [0,width]² x [0,thickness], outward oriented, whose rims hold coincident
//! vertices as marching-cubes output and STL exports do: each n by n sheet meets the side wall
//! (n_wall rows) through two extra rings of copies of its boundary vertices, and the three
//! coincident rings are joined by zero-area triangles. The middle ring's vertices touch only
//! zero-area triangles. Genus 0.
TriangleSoup thin_plate_with_coincident_rim(double width, double thickness, int n, int n_wall);
//! \brief The mesh of a soup (vertices kept as they are: coincident ones stay distinct).
TriMesh soup_mesh(const TriangleSoup& soup);
//! \brief Write a soup as an OBJ file (full precision).
void write_obj(const TriangleSoup& soup, const std::string& path);
//! \brief Move every vertex along its (area-weighted) vertex normal by a uniform random amount
//! in [-amplitude, amplitude]; deterministic for a given seed.
void displace_randomly(TriMesh& mesh, double amplitude, unsigned seed = 1);

//! \brief Path of a file in ../shared/data (the public test meshes).
std::string shared_data(const std::string& name);
//! \brief Path of a file bundled in tests/data.
//! \brief The same faces and vertices as a polygon mesh (what the metrics take of a quad mesh).
QuadMesh polygon_mesh_of(const TriMesh& mesh);

std::string test_data(const std::string& name);
//! \brief Path of an executable built by this project (build/bin/<name>).
std::string tool_path(const std::string& name);

//! \brief Result of running a command through the shell.
struct CommandResult {
  int exit_code = -1;
  std::string out;  //!< stdout
  std::string err;  //!< stderr
};
//! \brief Run a shell command, capturing stdout and stderr.
CommandResult run_command(const std::string& command);
//! \brief A fresh, empty temporary directory for one test (removed by nobody: CI machines are fresh).
std::string temp_dir(const std::string& tag);

}  // namespace lq::test
