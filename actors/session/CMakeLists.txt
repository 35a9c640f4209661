# Session core: the control lease (take_control), who may join in which role, display names.
flockxr_add_core(session SOURCES core/control_lease.cpp core/admission.cpp core/display_name.cpp
  DEPENDS flockxr::result)
