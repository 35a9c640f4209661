#pragma once

#include <cstddef>
#include <vector>

namespace flockxr::study {

/// A mean with its 95 % bootstrap confidence interval.
struct Interval {
  double mean = 0.0;
  double lo = 0.0;   ///< 2.5th percentile of the bootstrap means
  double hi = 0.0;   ///< 97.5th percentile
  std::size_t n = 0;  ///< values the mean is over
  std::size_t clusters = 0;  ///< clusters (scenes) resampled
};

/// The mean of `values` and its 95 % percentile-bootstrap interval, resampling whole
/// clusters (`cluster[i]` names value i's cluster, e.g. its scene, whose seeds are not
/// independent) with replacement `resamples` times from a generator seeded by `seed`:
/// deterministic for a seed. Empty input gives n = 0 and zeros.
Interval bootstrap_mean(const std::vector<double>& values, const std::vector<std::size_t>& cluster,
                        unsigned seed, std::size_t resamples = 2000);

/// A success rate k / n with its 95 % Wilson score interval (z = 1.96), which stays inside
/// [0, 1] and is not empty at 0 / n or n / n. n = 0 gives rate 0 and the interval [0, 1].
struct Proportion {
  std::size_t k = 0, n = 0;
  double rate = 0.0, lo = 0.0, hi = 1.0;
};
Proportion wilson_interval(std::size_t k, std::size_t n);

}  // namespace flockxr::study
