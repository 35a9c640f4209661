#pragma once

#include "sim/core/world.hpp"

namespace flockxr::sim::test {

/// The paper's two columns (deploy/scenarios/paper.yaml) with their 1.6 m gap around y = -0.1 [m].
inline World paper_world() {
  return World({Box{Eigen::Vector3d(2.4, 0.7, 0), Eigen::Vector3d(3.0, 1.5, 2.5)},
                Box{Eigen::Vector3d(2.4, -1.7, 0), Eigen::Vector3d(3.0, -0.9, 2.5)}},
               {}, true);
}

}  // namespace flockxr::sim::test
