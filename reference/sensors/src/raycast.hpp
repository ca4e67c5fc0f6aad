// The ray caster behind the lidar and the cameras' occlusion test: the scene frozen at one
// instant, as upright boxes (road users), prisms (buildings) and the ground plane z = 0.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "cpm/reference/sensors.hpp"

namespace cpm::reference::sensors::detail {

using Vec2 = Eigen::Vector2d;

struct Hit {
  double distance_m = 0;  ///< along the unit direction
  Surface surface = Surface::ground;
  int road_user = -1;  ///< index into Scenario::road_users when surface is road_user
};

/// A road user at one instant: a box on the ground, length along its heading.
struct Cuboid {
  int road_user = -1;
  Vec2 centre = Vec2::Zero();
  double cos_h = 1, sin_h = 0;
  double half_length = 0, half_width = 0, height = 0;
  double radius = 0;  ///< of the footprint's bounding circle, for culling

  /// World point into the box frame (x along the heading, origin at the ground centre), and back.
  Vec3 to_local(const Vec3& p) const;
  Vec3 to_world(const Vec3& local) const;
  Vec3 rotate_to_local(const Vec3& d) const;
  Vec3 rotate_to_world(const Vec3& d) const;
  std::array<Vec3, 8> corners() const;
};

/// A building: vertical walls along its footprint and a flat roof.
struct Prism {
  std::vector<Vec2> footprint;
  double height = 0;
  Vec2 centre = Vec2::Zero();
  double radius = 0;
};

class World {
 public:
  /// The road users present at `t_s` and every building.
  World(const scene::Scenario& scenario, double t_s);

  /// The first surface along origin + t * dir for 0 < t <= max_range_m; `dir` a unit vector.
  /// A ray that starts inside a road user's box does not see that box.
  std::optional<Hit> first_hit(const Vec3& origin, const Vec3& dir, double max_range_m) const;

  const std::vector<Cuboid>& cuboids() const { return cuboids_; }
  /// The box of a road user, or nullptr when it is not present.
  const Cuboid* cuboid_of(int road_user) const;

 private:
  std::vector<Cuboid> cuboids_;
  std::vector<Prism> prisms_;
};

}  // namespace cpm::reference::sensors::detail
