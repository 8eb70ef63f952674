// Speed of the extraction core on a 100k-triangle planar grid (a benchmark, not a test:
// build/tests/bench_extract). Prints faces, quads and seconds per scale; exit status 1 if a
// result does not have one quad per grid cell.
#include <cstdio>

#include "lq/extract/extract_quads.h"
#include "test_meshes.h"

int main() {
  using namespace lq;
  const TriMesh mesh = test::make_grid(224, 224);
  int failures = 0;
  for (double scale : {50.3, 160.3}) {
    // (u,v) = scale·(x, y): the identity map of the plane, boundary edges as seams.
    Parametrization P;
    P.corner_uv.resize(Eigen::Index(mesh.n_faces()), 6);
    for (auto f : mesh.faces()) {
      int k = 0;
      for (auto v : mesh.fv_range(f)) {
        P.corner_uv.block<1, 2>(f.idx(), 2 * k++) = scale * Eigen::RowVector2d(mesh.point(v)[0], mesh.point(v)[1]);
      }
    }
    P.flipped.assign(mesh.n_faces(), 0);
    for (auto e : mesh.edges()) P.seam.push_back(mesh.is_boundary(e));
    ExtractStats st;
    const QuadMesh q = extract_quads(mesh, P, {}, {}, &st);
    const int cells = int(scale);
    if (int(q.faces.size()) != cells * cells) ++failures;
    std::printf("%zu faces -> %zu quads (expected %d) in %.3f s\n", mesh.n_faces(), q.faces.size(), cells * cells,
                st.seconds);
  }
  return failures ? 1 : 0;
}
