#include "cpm/reference/multi_class.hpp"

#include <stdexcept>
#include <string>

namespace cpm::reference {

MultiClassTracker::MultiClassTracker(const std::map<RoadUserClass, GmPhdParameters>& classes) {
  if (classes.empty()) throw std::invalid_argument("MultiClassTracker: no class to track");
  for (const auto& [c, p] : classes) filters_.emplace(c, GmPhdFilter(p));
}

std::vector<ClassifiedEstimate> MultiClassTracker::step(std::span<const ClassifiedMeasurement> z) {
  struct Scan {
    std::vector<Measurement> z;
    std::vector<MeasurementCovariance> r;
  };
  std::map<RoadUserClass, Scan> split;
  for (const auto& [c, f] : filters_) split[c];
  for (const auto& m : z) {
    auto it = split.find(m.cls);
    if (it == split.end())
      throw std::invalid_argument("MultiClassTracker: no filter for class " + std::string(to_string(m.cls)));
    it->second.z.push_back(m.z);
    if (!m.r.isZero()) it->second.r.push_back(m.r);
  }
  for (const auto& [c, s] : split)
    if (!s.r.empty() && s.r.size() != s.z.size())
      throw std::invalid_argument("MultiClassTracker: " + std::string(to_string(c)) +
                                  " measurements with and without their own covariance in one scan");
  std::vector<ClassifiedEstimate> out;
  for (auto& [c, f] : filters_)
    for (const auto& e : f.step(split[c].z, split[c].r)) out.push_back({c, e});
  return out;
}

std::vector<ClassifiedEstimate> MultiClassTracker::coasting(int max_steps) const {
  std::vector<ClassifiedEstimate> out;
  for (const auto& [c, f] : filters_)
    for (const auto& e : f.coasting(max_steps)) out.push_back({c, e});
  return out;
}

const GmPhdFilter& MultiClassTracker::filter(RoadUserClass c) const {
  auto it = filters_.find(c);
  if (it == filters_.end())
    throw std::out_of_range("MultiClassTracker: no filter for class " + std::string(to_string(c)));
  return it->second;
}

}  // namespace cpm::reference
