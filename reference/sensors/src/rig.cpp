#include <cmath>
#include <numbers>

#include "cpm/reference/sensors.hpp"

namespace cpm::reference::sensors {

Eigen::Matrix3d Mount::rotation() const {
  constexpr double deg = std::numbers::pi / 180;
  // Yaw about z, then pitch about the body y axis: a positive rotation about y takes x towards -z,
  // which is the "tilted down" of a positive pitch.
  return (Eigen::AngleAxisd(yaw_deg * deg, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch_deg * deg, Vec3::UnitY()))
      .toRotationMatrix();
}

Vec3 Mount::to_irsu(const Vec3& body) const { return rotation() * body + position_m; }
Vec3 Mount::to_body(const Vec3& irsu) const { return rotation().transpose() * (irsu - position_m); }

Rig default_rig() {
  Rig rig;
  rig.lidar.mount = Mount{Vec3(0, 0, 2.0), 0, 0};
  // Two cameras 45 deg apart: each 54 deg wide, so together 45 + 54 = 99 deg centred on +x,
  // with 9 deg of overlap in the middle. Slightly down, to see the ground close by.
  CameraConfig left;
  left.name = "camera-left";
  left.mount = Mount{Vec3(0, 0, 2.2), 22.5, 5};
  CameraConfig right = left;
  right.name = "camera-right";
  right.mount.yaw_deg = -22.5;
  rig.cameras = {left, right};
  return rig;
}

}  // namespace cpm::reference::sensors
