#include "source_clusters.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "lq/util/parallel_tasks.h"

namespace lq {
namespace detail {

namespace {

// Distance from the barycenter of a face to the midpoint of its edge k, in its own plane.
double barycenter_to_edge(const front::FaceCold& C, int k) {
  const double* p = C.p;
  const int l = (k + 1) % 3;
  const double gx = (p[0] + p[2] + p[4]) / 3.0, gy = (p[1] + p[3] + p[5]) / 3.0;
  return std::sqrt(front::sq(0.5 * (p[2 * k] + p[2 * l]) - gx) +
                   front::sq(0.5 * (p[2 * k + 1] + p[2 * l + 1]) - gy));
}

}  // namespace

namespace {

using Entry = std::pair<double, int>;
struct Later {  // min-heap order, ties by lower index
  bool operator()(const Entry& a, const Entry& b) const {
    return a.first > b.first || (a.first == b.first && a.second > b.second);
  }
};
constexpr Later later{};

// The clusters of the faces [begin, end) of the local order, using only paths inside that range.
// Two passes over the graph of faces with edges through the shared edge midpoints:
// 1. seeds: faces in order, each one not within fraction·r of an earlier seed (a maximal packing,
//    so every face is that close to some seed of its component in the range);
// 2. clusters: every face joins its nearest seed (multi-source Dijkstra, ties by lower index).
// Touches only the entries [begin, end) of the shared arrays.
void cluster_range(const GeodesicBallMesh::Data& d, const std::vector<double>& radius,
                   double fraction, int begin, int end, std::vector<double>& dist,
                   std::vector<int>& owner, SourceClusters& out) {
  std::vector<Entry> heap;
  auto inside = [&](int g) { return g >= begin && g < end && radius[g] > 0; };
  // The edge shared with g, seen from g: the one whose neighbour is f.
  auto step = [&](int f, int k, int g) {
    int kg = 0;
    while (kg < 2 && d.cold[g].nb[kg] != f) ++kg;
    return barycenter_to_edge(d.cold[f], k) + barycenter_to_edge(d.cold[g], kg);
  };
  std::vector<char> covered(end - begin, 0);
  std::vector<int> touched, seeds;
  for (int seed = begin; seed < end; ++seed) {
    if (covered[seed - begin] || !inside(seed)) continue;
    seeds.push_back(seed);
    const double limit = fraction * radius[seed];
    heap.assign(1, {0.0, seed});
    dist[seed] = 0;
    touched.assign(1, seed);
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), later);
      const auto [df, f] = heap.back();
      heap.pop_back();
      if (df > dist[f]) continue;
      covered[f - begin] = 1;
      for (int k = 0; k < 3; ++k) {
        const int g = d.cold[f].nb[k];
        if (g < 0 || !inside(g)) continue;
        const double dg = df + step(f, k, g);
        if (dg > limit || !(dg < dist[g])) continue;
        if (dist[g] == front::kInf) touched.push_back(g);
        dist[g] = dg;
        heap.emplace_back(dg, g);
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
    for (int f : touched) dist[f] = front::kInf;
  }

  // Nearest seed of every face; members listed in order of settling (seed first).
  const int nc = static_cast<int>(seeds.size());
  std::vector<int> settled;
  heap.clear();
  for (int c = 0; c < nc; ++c) {
    dist[seeds[c]] = 0;
    owner[seeds[c]] = c;
    heap.emplace_back(0.0, seeds[c]);
  }
  std::make_heap(heap.begin(), heap.end(), later);
  std::vector<char> done(end - begin, 0);
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const auto [df, f] = heap.back();
    heap.pop_back();
    if (df > dist[f] || done[f - begin]) continue;
    done[f - begin] = 1;
    settled.push_back(f);
    for (int k = 0; k < 3; ++k) {
      const int g = d.cold[f].nb[k];
      if (g < 0 || !inside(g) || done[g - begin]) continue;
      const double dg = df + step(f, k, g);
      if (!(dg < dist[g])) continue;
      dist[g] = dg;
      owner[g] = owner[f];
      heap.emplace_back(dg, g);
      std::push_heap(heap.begin(), heap.end(), later);
    }
  }
  out.start.assign(nc + 1, 0);
  out.reach.assign(nc, 0.0);
  for (int f : settled) {
    ++out.start[owner[f] + 1];
    out.reach[owner[f]] = std::max(out.reach[owner[f]], dist[f]);
  }
  for (int c = 0; c < nc; ++c) out.start[c + 1] += out.start[c];
  out.members.resize(settled.size());
  std::vector<int> fill(out.start.begin(), out.start.end() - 1);
  for (int f : settled) out.members[fill[owner[f]]++] = f;
}

}  // namespace

SourceClusters cluster_sources(const GeodesicBallMesh::Data& d, const std::vector<double>& radius,
                               double fraction, int threads) {
  // A fixed number of Morton ranges, whatever the thread count, so that the clusters (and with
  // them the filtered normals) are the same for any number of threads.
  constexpr int kMinRange = 1 << 15;
  const int n_ranges = std::max(1, std::min(16, d.nf / kMinRange));
  std::vector<double> dist(d.nf, front::kInf);
  std::vector<int> owner(d.nf, -1);
  std::vector<SourceClusters> parts(n_ranges);
  auto bound = [&](int i) { return static_cast<int>(static_cast<long long>(d.nf) * i / n_ranges); };
  parallel_tasks(n_ranges, threads,
                 [&](int, int i) {
                   cluster_range(d, radius, fraction, bound(i), bound(i + 1), dist, owner, parts[i]);
                 },
                 {}, {}, "clustering");
  SourceClusters out;
  out.start.push_back(0);
  for (const SourceClusters& p : parts) {
    const int base = static_cast<int>(out.members.size());
    out.members.insert(out.members.end(), p.members.begin(), p.members.end());
    for (size_t c = 1; c < p.start.size(); ++c) out.start.push_back(base + p.start[c]);
    out.reach.insert(out.reach.end(), p.reach.begin(), p.reach.end());
  }
  return out;
}

}  // namespace detail
}  // namespace lq
