# Planner core: the user-in-the-loop LQMT motion-primitive A* (paper eq. 1-2).
flockxr_add_core(planner
  SOURCES core/primitive.cpp core/trajectory.cpp core/cost_terms.cpp core/heuristic.cpp
          core/reachable_space.cpp core/planner.cpp
  DEPENDS flockxr::map flockxr::result)
