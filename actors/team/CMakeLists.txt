# Team core: the paper's Olfati-Saber law (eq. 5-6) with a linear-time neighbour grid, and
# the control loop that composes one tick of the team's pipeline.
flockxr_add_core(team
  SOURCES core/cohesion.cpp core/neighbor_grid.cpp core/team_controller.cpp core/control_loop.cpp
          core/replanning.cpp
  DEPENDS flockxr::admittance)
