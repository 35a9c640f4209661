# Session core: the control lease (take_control) of a shared session. The session actor
# of the server wraps it.
flockxr_add_core(session SOURCES core/control_lease.cpp)
