// A local metric frame: East/North/Up metres on the tangent plane at an
// origin (GeographicLib::LocalCartesian, WGS84), the "global" frame of the
// reference pipeline. x East, y North; angles from the x axis, counter-clockwise.
#pragma once
#include <GeographicLib/LocalCartesian.hpp>

#include "cpm/reference/unscented.hpp"

namespace cpm::reference {

class LocalFrame {
 public:
  LocalFrame(double origin_latitude_deg, double origin_longitude_deg, double origin_height_m = 0)
      : lc_(origin_latitude_deg, origin_longitude_deg, origin_height_m) {}

  struct Local {
    Vec<2> xy;
    /// Angle from the local East/North axes at the point to this frame's axes (rad): a direction
    /// of yaw a at the point has yaw a + convergence here (meridians converge away from the origin).
    double convergence = 0;
  };
  /// Height 0 m: the CPM's altitude does not enter the planar frame.
  Local to_local(double latitude_deg, double longitude_deg) const {
    double x, y, z;
    std::vector<double> m(9);
    lc_.Forward(latitude_deg, longitude_deg, 0, x, y, z, m);
    // m maps the point's ENU vectors to this frame: its first column is the point's East.
    return {Vec<2>(x, y), std::atan2(m[3], m[0])};
  }
  struct Geodetic {
    double latitude_deg, longitude_deg;
  };
  /// The inverse of to_local: the point on the ellipsoid (height 0) whose local x, y these are. The
  /// tangent plane rises above the ellipsoid away from the origin, so z is found by iteration.
  Geodetic to_wgs84(double x, double y) const {
    double lat = 0, lon = 0, h = 0, z = 0;
    for (int i = 0; i < 4; ++i) {
      lc_.Reverse(x, y, z, lat, lon, h);
      z -= h;
    }
    return {lat, lon};
  }

 private:
  GeographicLib::LocalCartesian lc_;
};

}  // namespace cpm::reference
