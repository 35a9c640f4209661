# Small helpers shared by the client programs.
add_library(flockxr_svg_plot svg_plot.cpp)
add_library(flockxr::svg_plot ALIAS flockxr_svg_plot)
target_include_directories(flockxr_svg_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_svg_plot PUBLIC Eigen3::Eigen PRIVATE flockxr::options)
