#include "cpm/reference/irsu/projection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "synthetic.hpp"

namespace cpm::reference::irsu {
namespace {

using test::point;

sensors::CameraConfig left_camera() {
  sensors::CameraConfig camera;
  camera.mount = sensors::Mount{sensors::Vec3(0, 0, 2.2), 22.5, 5};
  return camera;
}

TEST(Projection, APointOnTheOpticalAxisIsAtTheCentre) {
  const auto camera = left_camera();
  // 12 m along body x: the optical axis.
  const std::vector<sensors::LidarPoint> points{point(camera.mount.to_irsu(sensors::Vec3(12, 0, 0)))};
  const auto pixels = project(points, camera);
  ASSERT_EQ(pixels.size(), 1u);
  ASSERT_TRUE(pixels[0]);
  EXPECT_NEAR(pixels[0]->x(), camera.width_px / 2.0, 1e-6);
  EXPECT_NEAR(pixels[0]->y(), camera.height_px / 2.0, 1e-6);
}

TEST(Projection, OnePixelPerPointInTheirOrder) {
  const auto camera = left_camera();
  const std::vector<sensors::LidarPoint> points{
      point(camera.mount.to_irsu(sensors::Vec3(10, 1, 0))),   // left of the axis: u < cx
      point({-10, 0, 1}),                                     // behind the camera
      point(camera.mount.to_irsu(sensors::Vec3(10, 0, -1))),  // below the axis: v > cy
      point(camera.mount.to_irsu(sensors::Vec3(1, 5, 0))),    // far outside the field of view
  };
  const auto pixels = project(points, camera);
  ASSERT_EQ(pixels.size(), 4u);
  ASSERT_TRUE(pixels[0]);
  EXPECT_LT(pixels[0]->x(), 640);
  EXPECT_NEAR(pixels[0]->y(), 480, 1e-6);
  EXPECT_FALSE(pixels[1]);
  ASSERT_TRUE(pixels[2]);
  EXPECT_NEAR(pixels[2]->x(), 640, 1e-6);
  EXPECT_GT(pixels[2]->y(), 480);
  EXPECT_FALSE(pixels[3]);
  // The same as the camera's own projection.
  for (size_t i = 0; i < points.size(); ++i) {
    const auto own = camera.project(points[i].position_m);
    ASSERT_EQ(own.has_value(), pixels[i].has_value());
    if (own) {
      EXPECT_EQ(*own, *pixels[i]);
    }
  }
  EXPECT_TRUE(project({}, camera).empty());
}

TEST(Projection, AllAroundTheSameAsTheCamerasOwnProjection) {
  // Returns all around and at all heights: those project() drops early must be out of view.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), range(0.5, 60), height(-1, 8);
  std::vector<sensors::LidarPoint> points;
  for (int i = 0; i < 5000; ++i) {
    const double a = angle(rng), r = range(rng);
    points.push_back(point({r * std::cos(a), r * std::sin(a), height(rng)}));
  }
  for (const auto& camera : {left_camera(), sensors::CameraConfig{}}) {
    const auto pixels = project(points, camera);
    ASSERT_EQ(pixels.size(), points.size());
    int in_view = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      const auto own = camera.project(points[i].position_m);
      ASSERT_EQ(own.has_value(), pixels[i].has_value()) << i;
      if (own) {
        EXPECT_EQ(*own, *pixels[i]);
        ++in_view;
      }
    }
    EXPECT_GT(in_view, 100);
  }
}

}  // namespace
}  // namespace cpm::reference::irsu
