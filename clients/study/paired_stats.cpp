#include "paired_stats.hpp"

#include <algorithm>
#include <cmath>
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

Proportion wilson_interval(std::size_t k, std::size_t n) {
  Proportion p;
  p.k = k;
  p.n = n;
  if (n == 0) return p;
  constexpr double z = 1.959963984540054;
  const double nn = static_cast<double>(n), rate = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (rate + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z / (1.0 + z2 / nn) * std::sqrt(rate * (1.0 - rate) / nn + z2 / (4.0 * nn * nn));
  p.rate = rate;
  p.lo = std::max(0.0, centre - half);
  p.hi = std::min(1.0, centre + half);
  return p;
}

}  // namespace flockxr::study
