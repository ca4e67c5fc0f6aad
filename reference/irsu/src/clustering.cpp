#include "cpm/reference/irsu/clustering.hpp"

#include <algorithm>
#include <cstddef>
#include <nanoflann.hpp>
#include <numeric>
#include <utility>

namespace cpm::reference::irsu {

namespace {

/// nanoflann's view of a set of positions, stored contiguously (x, y, z per point) for the cache.
struct Cloud {
  std::vector<double> xyz;
  void add(const sensors::Vec3& p) { xyz.insert(xyz.end(), {p.x(), p.y(), p.z()}); }
  const double* at(int i) const { return &xyz[3 * static_cast<size_t>(i)]; }
  size_t kdtree_get_point_count() const { return xyz.size() / 3; }
  double kdtree_get_pt(size_t i, size_t dim) const { return xyz[3 * i + dim]; }
  template <class Bbox>
  bool kdtree_get_bbox(Bbox&) const {
    return false;  // let nanoflann compute it
  }
};

// Larger leaves than nanoflann's default: faster to build, and the searches return many points.
constexpr size_t kLeaf = 24;

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, int>;

struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

double squared_distance(const double* a, const double* b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

// The clusters are the connected components of the graph linking returns closer than r. A BFS
// with one radius-r search per return costs hundreds of neighbours per return on the dense near
// surfaces (0.2 deg of azimuth is 2 cm at 5 m), several ms per scan; so the components are found
// in two steps, with the same result:
//  1. groups: each return not yet grouped leads a group of the ungrouped returns within r/2 of
//     it; any two members are closer than r, so a group is connected;
//  2. links: two groups are in one component if some pair of their members is closer than r;
//     such groups have leaders closer than 2r (a second KD-tree, over the leaders), and leaders
//     closer than r link them at once.
Cluster make_cluster(std::vector<int> members, const std::vector<sensors::LidarPoint>& points) {
  Cluster c;
  c.members = std::move(members);
  std::sort(c.members.begin(), c.members.end());
  c.min = c.max = points[c.members.front()].position_m;
  for (int i : c.members) {
    const auto& p = points[i].position_m;
    c.centroid += p;
    c.min = c.min.cwiseMin(p);
    c.max = c.max.cwiseMax(p);
  }
  c.centroid /= static_cast<double>(c.members.size());
  return c;
}

std::vector<Cluster> cluster(const std::vector<sensors::LidarPoint>& points, const ClusterModel& model) {
  std::vector<Cluster> clusters;
  const int n = static_cast<int>(points.size());
  if (n == 0) return clusters;
  const double r2 = model.radius_m * model.radius_m;  // nanoflann's L2 works in squared distances
  const nanoflann::SearchParams unsorted(32, 0, false);
  std::vector<std::pair<int, double>> found;

  Cloud cloud;
  cloud.xyz.reserve(3 * points.size());
  for (const auto& p : points) cloud.add(p.position_m);
  const Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kLeaf));

  // 1. Groups, led in index order.
  std::vector<int> group(n, -1), leaders;
  std::vector<std::vector<int>> members;
  for (int i = 0; i < n; ++i) {
    if (group[i] >= 0) continue;
    const int g = static_cast<int>(leaders.size());
    leaders.push_back(i);
    members.push_back({i});
    group[i] = g;  // even when the search would not return it (radius 0)
    tree.radiusSearch(cloud.at(i), r2 / 4, found, unsorted);
    for (const auto& [j, d2] : found)
      if (group[j] < 0) group[j] = g, members[g].push_back(j);
  }

  // 2. Links between groups.
  const int groups = static_cast<int>(leaders.size());
  Cloud leader_cloud;
  leader_cloud.xyz.reserve(3 * static_cast<size_t>(groups));
  for (int l : leaders) leader_cloud.add(points[l].position_m);
  const Tree leader_tree(3, leader_cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kLeaf));
  DisjointSets sets(groups);
  // Leaders closer than r first: they join most groups, and spare the pair tests of the rest.
  std::vector<std::pair<int, int>> far;
  for (int a = 0; a < groups; ++a) {
    leader_tree.radiusSearch(leader_cloud.at(a), 4 * r2, found, unsorted);
    for (const auto& [b, d2] : found) {
      if (b <= a) continue;
      if (d2 < r2)
        sets.join(a, b);
      else
        far.emplace_back(a, b);
    }
  }
  std::vector<int> near_a, near_b;
  const double reach2 = 2.25 * r2;  // (1.5 r)^2: a member closer than r to the other group is this near its leader
  for (const auto& [a, b] : far) {
    if (sets.find(a) == sets.find(b)) continue;
    // Only members near the other leader can be closer than r to the other group.
    near_a.clear(), near_b.clear();
    for (int i : members[a])
      if (squared_distance(cloud.at(i), leader_cloud.at(b)) < reach2) near_a.push_back(i);
    for (int j : members[b])
      if (squared_distance(cloud.at(j), leader_cloud.at(a)) < reach2) near_b.push_back(j);
    bool linked = false;
    for (size_t x = 0; x < near_a.size() && !linked; ++x)
      for (size_t y = 0; y < near_b.size() && !linked; ++y)
        linked = squared_distance(cloud.at(near_a[x]), cloud.at(near_b[y])) < r2;
    if (linked) sets.join(a, b);
  }

  // Components in the order of their smallest member (the first met in index order), members
  // ascending: independent of the trees' internals.
  std::vector<int> slot(groups, -1);
  std::vector<std::vector<int>> components;
  for (int i = 0; i < n; ++i) {
    int& s = slot[sets.find(group[i])];
    if (s < 0) s = static_cast<int>(components.size()), components.emplace_back();
    components[s].push_back(i);
  }
  for (auto& m : components) {
    const int size = static_cast<int>(m.size());
    if (size < model.min_points || size > model.max_points) continue;
    clusters.push_back(make_cluster(std::move(m), points));
  }
  return clusters;
}

}  // namespace cpm::reference::irsu
