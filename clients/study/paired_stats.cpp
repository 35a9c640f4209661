#include "paired_stats.hpp"

#include <algorithm>
#include <map>
#include <random>

namespace flockxr::study {

Interval bootstrap_mean(const std::vector<double>& values, const std::vector<std::size_t>& cluster, unsigned seed,
                        std::size_t resamples) {
  Interval out;
  out.n = values.size();
  if (values.empty() || cluster.size() != values.size()) {
    out.n = 0;
    return out;
  }
  // Per cluster: its sum and count, so a resample's mean weighs every value once.
  std::map<std::size_t, std::pair<double, std::size_t>> by_cluster;
  double total = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    auto& c = by_cluster[cluster[i]];
    c.first += values[i];
    ++c.second;
    total += values[i];
  }
  out.mean = total / static_cast<double>(values.size());
  std::vector<std::pair<double, std::size_t>> clusters;
  for (const auto& [key, c] : by_cluster) clusters.push_back(c);
  out.clusters = clusters.size();

  std::mt19937 rng(seed);
  std::vector<double> means;
  means.reserve(resamples);
  const auto k = static_cast<unsigned>(clusters.size());
  for (std::size_t r = 0; r < resamples; ++r) {
    double sum = 0.0;
    std::size_t count = 0;
    for (unsigned j = 0; j < k; ++j) {
      const auto& c = clusters[rng() % k];
      sum += c.first;
      count += c.second;
    }
    means.push_back(sum / static_cast<double>(count));
  }
  std::sort(means.begin(), means.end());
  const auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(q * static_cast<double>(means.size() - 1) + 0.5);
    return means[std::min(i, means.size() - 1)];
  };
  out.lo = at(0.025);
  out.hi = at(0.975);
  return out;
}

}  // namespace flockxr::study
