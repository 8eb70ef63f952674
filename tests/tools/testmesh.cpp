// lq-testmesh: writes the generated test surfaces (tests/support) as OBJ files, so that a failure
// of a validity test can be rerun through the stage tools by hand.
//
//   lq-testmesh sphere N out.obj                  icosphere, subdivision level N
//   lq-testmesh handles G N out.obj               sphere with G handles, N³ marching grid
//   lq-testmesh torus R r N out.obj               implicit torus, N³ marching grid
//   lq-testmesh grid-torus R r NU NV out.obj      regular torus, NU by NV quads split in two
//   lq-testmesh plate W T N out.obj               closed thin box W x W x T, N cells a side
//   lq-testmesh plate-coincident W T N NW out.obj the same with coincident rim vertices
// Options after the kind: --noise A (random normal displacement, amplitude A) --seed S.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "implicit_meshes.h"
#include "test_meshes.h"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: lq-testmesh sphere N | handles G N | torus R r N | grid-torus R r NU NV | plate W T N |\n"
               "       plate-coincident W T N NW  [--noise A] [--seed S] OUT.obj\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lq::test;
  std::vector<std::string> a;
  double noise = 0;
  unsigned seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--noise" && i + 1 < argc) noise = std::atof(argv[++i]);
    else if (s == "--seed" && i + 1 < argc) seed = unsigned(std::atoi(argv[++i]));
    else a.push_back(s);
  }
  if (a.size() < 3) return usage();
  const std::string kind = a[0], out = a.back();
  auto num = [&](size_t k) { return std::atof(a[k].c_str()); };
  auto count = [&](size_t k) { return std::atoi(a[k].c_str()); };
  TriangleSoup soup;
  if (kind == "sphere" && a.size() == 3) soup = mesh_soup(make_icosphere(count(1)));
  else if (kind == "handles" && a.size() == 4) soup = sphere_with_handles(count(1), count(2));
  else if (kind == "torus" && a.size() == 5) soup = implicit_torus(num(1), num(2), count(3));
  else if (kind == "grid-torus" && a.size() == 6) soup = mesh_soup(make_torus(num(1), num(2), count(3), count(4)));
  else if (kind == "plate" && a.size() == 5) soup = thin_plate(num(1), num(2), count(3));
  else if (kind == "plate-coincident" && a.size() == 6) soup = thin_plate_with_coincident_rim(num(1), num(2), count(3), count(4));
  else return usage();
  if (noise > 0) {
    lq::TriMesh mesh = soup_mesh(soup);
    displace_randomly(mesh, noise, seed);
    soup = mesh_soup(mesh);
  }
  write_obj(soup, out);
  std::printf("%s: %zu vertices, %zu triangles\n", out.c_str(), soup.points.size(), soup.triangles.size());
  return 0;
}
