#include "cpm/reference/irsu/clustering.hpp"

#include <algorithm>
#include <cstddef>
#include <nanoflann.hpp>
#include <utility>

namespace cpm::reference::irsu {

namespace {

/// nanoflann's view of the positions, copied contiguously (x, y, z per point) for the cache.
struct Cloud {
  std::vector<double> xyz;
  size_t kdtree_get_point_count() const { return xyz.size() / 3; }
  double kdtree_get_pt(size_t i, size_t dim) const { return xyz[3 * i + dim]; }
  template <class Bbox>
  bool kdtree_get_bbox(Bbox&) const {
    return false;  // let nanoflann compute it
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, int>;

}  // namespace

std::vector<Cluster> cluster(const std::vector<sensors::LidarPoint>& points, const ClusterModel& model) {
  std::vector<Cluster> clusters;
  const int n = static_cast<int>(points.size());
  if (n == 0) return clusters;
  Cloud cloud;
  cloud.xyz.reserve(3 * points.size());
  for (const auto& p : points)
    cloud.xyz.insert(cloud.xyz.end(), {p.position_m.x(), p.position_m.y(), p.position_m.z()});
  const Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));

  const double radius2 = model.radius_m * model.radius_m;  // nanoflann's L2 works in squared distances
  const nanoflann::SearchParams params(32, 0, false);      // order of neighbours is irrelevant to a BFS
  std::vector<char> seen(n, 0);
  std::vector<int> queue;
  std::vector<std::pair<int, double>> found;
  // Seeds in ascending order: a cluster's seed is its smallest member (any smaller index was
  // already taken by an earlier cluster), so the clusters come out ordered by smallest member.
  for (int seed = 0; seed < n; ++seed) {
    if (seen[seed]) continue;
    seen[seed] = 1;
    queue.assign(1, seed);
    for (size_t head = 0; head < queue.size(); ++head) {
      tree.radiusSearch(&cloud.xyz[3 * queue[head]], radius2, found, params);
      for (const auto& [j, d2] : found)
        if (!seen[j]) {
          seen[j] = 1;
          queue.push_back(j);
        }
    }
    const int size = static_cast<int>(queue.size());
    if (size < model.min_points || size > model.max_points) continue;
    Cluster c;
    c.members = queue;
    std::sort(c.members.begin(), c.members.end());
    c.min = c.max = points[seed].position_m;
    for (int i : c.members) {
      const auto& p = points[i].position_m;
      c.centroid += p;
      c.min = c.min.cwiseMin(p);
      c.max = c.max.cwiseMax(p);
    }
    c.centroid /= size;
    clusters.push_back(std::move(c));
  }
  return clusters;
}

}  // namespace cpm::reference::irsu
