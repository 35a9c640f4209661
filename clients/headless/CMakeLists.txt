# The headless client: a blocking WebSocket client of the protocol (Boost.Beast).
find_package(Boost 1.81 REQUIRED)
add_library(flockxr_ws_client ws_client.cpp)
target_include_directories(flockxr_ws_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_ws_client PUBLIC flockxr::protocol PRIVATE Boost::headers flockxr::options)
