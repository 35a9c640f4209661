# Team core: the paper's Olfati-Saber law (eq. 5-6) with a linear-time neighbour grid; the
# control loop that composes one tick of the team's pipeline; the control round (drone slots,
# replans, reports) that the team actor and the experiment both drive.
flockxr_add_core(team
  SOURCES core/cohesion.cpp core/neighbor_grid.cpp core/team_controller.cpp core/obstacle_standoff.cpp core/separation.cpp core/control_loop.cpp
          core/replanning.cpp core/control_round.cpp
  DEPENDS flockxr::admittance flockxr::result)
