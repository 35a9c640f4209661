# The one error type (Result<T>, Error): header only, for every core, actor and program.
add_library(flockxr_result INTERFACE)
add_library(flockxr::result ALIAS flockxr_result)
target_include_directories(flockxr_result INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# The one logger (every program's diagnostics on stderr, tagged with their component): a thin
# header over Debian's compiled spdlog, which stays private to common/log/log.cpp.
add_library(flockxr_log common/log/log.cpp)
add_library(flockxr::log ALIAS flockxr_log)
target_include_directories(flockxr_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_log PRIVATE spdlog::spdlog flockxr::options)

add_subdirectory(map)
add_subdirectory(planner)
add_subdirectory(admittance)
add_subdirectory(team)
add_subdirectory(sim)
add_subdirectory(session)
add_subdirectory(drone)

# The actors (CAF): thin wrappers that move messages and time around the cores.
flockxr_find_caf()
add_library(flockxr_actors
  common/message_types.cpp
  session/join_refusal.cpp
  session/session_actor.cpp
  session/member_gateway.cpp
  map/map_actor.cpp
  planner/planner_actor.cpp
  drone/sim_drone_actor.cpp
  drone/remote_drone_actor.cpp
  team/team_actor.cpp)
add_library(flockxr::actors ALIAS flockxr_actors)
target_include_directories(flockxr_actors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_actors PUBLIC flockxr::session flockxr::protocol flockxr::team flockxr::map
  flockxr::planner flockxr::sim flockxr::scenario flockxr::drone flockxr::member_link caf::core PRIVATE flockxr::log flockxr::options)
