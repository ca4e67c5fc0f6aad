// Chooses the unscented transform's parameters by measurement: for the object transformation
// of the paper's numerical study (IRSU at (100, 100) facing east, CAV at (0, 75) facing east,
// objects 0..95 m ahead of the IRSU, sigma 0.5 m / 6 deg; CAV sigma_pos 0.25 m with sigma_heading
// 0.05..2 deg, and sigma_pos 0.005..1 m with 0.5 deg), the unscented (for several alpha, kappa)
// and linearised Gaussians against a Monte Carlo of 400,000 draws: the worst mean error (m) and
// the worst Gaussian KL divergence KL(MC || estimate) over the settings and objects.
//   cpm-ut-parameters [SAMPLES]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cpm/reference/object_transform.hpp"

using namespace cpm::reference;

namespace {

// KL(p || q) of 3-D Gaussians, the angle difference wrapped.
double kl(const Pose& p, const Pose& q) {
  Vec<3> d = q.mean - p.mean;
  d(2) = wrap_angle(d(2));
  const Mat<3> qi = q.cov.inverse();
  return 0.5 * ((qi * p.cov).trace() + d.dot(qi * d) - 3 + std::log(q.cov.determinant() / p.cov.determinant()));
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t samples = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 400000;
  struct Setting {
    double s_pos, s_head;
  };
  std::vector<Setting> settings;
  for (double h : {0.05, 0.5, 1.0, 1.5, 2.0}) settings.push_back({0.25, h});
  for (double s : {0.005, 0.25, 0.5, 0.75, 1.0}) settings.push_back({s, 0.5});
  struct Candidate {
    std::string name;
    UtParameters p;
    bool linear = false;
    double worst_mean = 0, worst_kl = 0, sum_kl = 0;
  };
  std::vector<Candidate> cs = {{"alpha=1e-3 beta=2 kappa=0", {1e-3, 2, 0}},
                               {"alpha=0.1 beta=2 kappa=0", {0.1, 2, 0}},
                               {"alpha=0.5 beta=2 kappa=0", {0.5, 2, 0}},
                               {"alpha=1 beta=2 kappa=0", {1, 2, 0}},
                               {"alpha=1 beta=0 kappa=0", {1, 0, 0}},
                               {"alpha=1 beta=2 kappa=3-n", {1, 2, -6}},
                               {"linearised", {}, true}};
  int n = 0;
  for (auto& st : settings)
    for (double ahead = 0; ahead < 100; ahead += 5, ++n) {
      for (const char* kase : {"v2i", "v2v"}) {
        const bool v2v = kase[1] == '2' && kase[2] == 'v';
        auto recv = make_pose(0, 75, 0, st.s_pos, st.s_head);
        auto sens = v2v ? make_pose(100, 100, 0, st.s_pos, st.s_head) : make_pose(100, 100, 0, 0.005, 1e-4);
        auto obj = make_pose(ahead, 0, 0, 0.5, 6);
        auto mc = transform_monte_carlo(recv, sens, obj, samples, 1000 + n);
        for (auto& c : cs) {
          auto est = c.linear ? transform_linearised(recv, sens, obj) : transform_unscented(recv, sens, obj, c.p);
          c.worst_mean = std::max(c.worst_mean, (est.mean.head<2>() - mc.mean.head<2>()).norm());
          double k = kl(mc, est);
          c.worst_kl = std::max(c.worst_kl, k);
          c.sum_kl += k;
        }
      }
    }
  std::printf("%zu Monte Carlo draws per case, %d cases x 2 (v2i, v2v)\n", samples, n);
  std::printf("%-28s %16s %14s %14s\n", "transform", "worst mean (m)", "worst KL", "mean KL");
  for (auto& c : cs)
    std::printf("%-28s %16.4f %14.5f %14.5f\n", c.name.c_str(), c.worst_mean, c.worst_kl, c.sum_kl / (2.0 * n));
  return 0;
}
