# Session core: the control lease (take_control) of a shared session.
flockxr_add_core(session SOURCES core/control_lease.cpp)

# The session actor (CAF) wrapping it: members, roles, the lease, the gate to the team.
flockxr_find_caf()
add_library(flockxr_session_actor session_actor.cpp)
add_library(flockxr::session_actor ALIAS flockxr_session_actor)
target_include_directories(flockxr_session_actor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(flockxr_session_actor PUBLIC flockxr::session flockxr::protocol flockxr::team caf::core
  PRIVATE flockxr::options)
