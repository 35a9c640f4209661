# Admittance core: the variable admittance controller (eq. 4), its path reference p_r, the
# user force and the obstacle repulsion (eq. 3).
flockxr_add_core(admittance
  SOURCES core/admittance_controller.cpp core/path_reference.cpp core/plan_repulsion.cpp core/repulsion.cpp
  DEPENDS flockxr::planner)
