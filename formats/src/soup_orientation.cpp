// Orientation of the soup's triangles: each component is made consistent by breadth-first
// search over faces, keeping the orientation most of its faces already have.
#include <utility>

#include "lq/util/errors.h"
#include "soup_sides.h"

namespace lq::formats::soup {

namespace {

// The dual graph of a manifold triangle soup, with how each neighbour runs the shared edge.
struct FaceNeighbours {
  std::vector<int> face;   // neighbour face across side 3t+k, -1 on the boundary
  std::vector<char> same;  // the neighbour runs the edge in the same direction (inconsistent)
  std::size_t inconsistent = 0;
  std::size_t first_inconsistent = 0;  // index into the sides of the first such edge
};

FaceNeighbours face_neighbours(const std::vector<Tri>& T, const std::vector<Side>& s) {
  FaceNeighbours n{std::vector<int>(3 * T.size(), -1), std::vector<char>(3 * T.size(), 0)};
  for_each_edge(s, [&](std::size_t i, std::size_t j) {
    if (j - i != 2) return;
    const Side a = s[i], b = s[i + 1];
    const bool inconsistent = T[a.tri][a.k] == T[b.tri][b.k];
    n.face[3 * a.tri + a.k] = b.tri;
    n.face[3 * b.tri + b.k] = a.tri;
    n.same[3 * a.tri + a.k] = n.same[3 * b.tri + b.k] = inconsistent;
    if (inconsistent && n.inconsistent++ == 0) n.first_inconsistent = i;
  });
  return n;
}

struct Flips {
  std::vector<int> flip;  // 1: reverse the triangle
  std::size_t components = 0, components_flipped = 0, faces_flipped = 0;
};

// Breadth-first over each component; throws if one is not orientable.
Flips consistent_flips(const FaceNeighbours& nb, const std::vector<int>& fsrc) {
  const std::size_t nt = nb.face.size() / 3;
  Flips out;
  std::vector<int>& flip = out.flip;
  flip.assign(nt, -1);
  std::vector<int> queue;
  for (std::size_t seed = 0; seed < nt; ++seed) {
    if (flip[seed] >= 0) continue;
    ++out.components;
    queue.assign(1, static_cast<int>(seed));
    flip[seed] = 0;
    std::size_t n_flipped = 0;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int t = queue[q];
      n_flipped += flip[t];
      for (int k = 0; k < 3; ++k) {
        const int u = nb.face[3 * t + k];
        if (u < 0) continue;
        const int want = flip[t] ^ nb.same[3 * t + k];
        if (flip[u] < 0) {
          flip[u] = want;
          queue.push_back(u);
        } else if (flip[u] != want) {
          throw InputError("the component of face " + std::to_string(fsrc[seed]) +
                           " is not orientable (like a Moebius strip): faces " + std::to_string(fsrc[t]) + " and " +
                           std::to_string(fsrc[u]) + " cannot agree on an orientation");
        }
      }
    }
    // Keep the orientation most faces of the component already have.
    if (2 * n_flipped > queue.size()) {
      for (int t : queue) flip[t] ^= 1;
      n_flipped = queue.size() - n_flipped;
    }
    if (n_flipped) ++out.components_flipped;
    out.faces_flipped += n_flipped;
  }
  return out;
}

}  // namespace

void orient_components(SoupContext& cx, SoupMesh& mesh, const std::vector<Side>& s, const ReadOptions& options) {
  auto& T = mesh.triangles.corners;
  const auto& fsrc = mesh.triangles.face_source;
  ReadReport& rep = cx.report;
  const FaceNeighbours nb = face_neighbours(T, s);
  rep.inconsistent_edges = nb.inconsistent;
  std::string first_desc;
  if (nb.inconsistent) {
    const std::size_t first = nb.first_inconsistent;
    first_desc = "edge " + edge_name(mesh, s[first], false) + " is run in the same direction by faces " +
                 std::to_string(fsrc[s[first].tri]) + " and " + std::to_string(fsrc[s[first + 1].tri]);
  }
  if (nb.inconsistent && !options.reorient)
    throw InputError("inconsistent orientation: " + first_desc + "; " +
                     plural(nb.inconsistent, "edge is", "edges are") + " inconsistent (reorient fixes this)");
  const Flips f = consistent_flips(nb, fsrc);
  rep.components += f.components;
  rep.faces_reoriented += f.faces_flipped;
  for (std::size_t t = 0; t < T.size(); ++t)
    if (f.flip[t] == 1) std::swap(T[t][1], T[t][2]);
  if (rep.faces_reoriented)
    cx.warn(plural(rep.faces_reoriented, "face", "faces") + " re-oriented to agree with the majority of their component" +
            (f.components_flipped > 1 ? "s (" + std::to_string(f.components_flipped) + ")" : std::string()) + " (" +
            plural(rep.inconsistent_edges, "edge was", "edges were") + " inconsistent; first: " + first_desc + ")");
}

}  // namespace lq::formats::soup
