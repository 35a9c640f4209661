# Session core: the control lease (take_control) of a shared session.
flockxr_add_core(session SOURCES core/control_lease.cpp)
