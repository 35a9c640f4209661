# Map core: the fused OctoMap occupancy map, its occupied-voxel index, change journal and
# local distance fields. No CAF, no transport types.
add_library(flockxr_map
  core/occupancy_map.cpp
  core/scan_integrator.cpp
  core/voxel_index.cpp
  core/change_journal.cpp
  core/distance_field.cpp)
add_library(flockxr::map ALIAS flockxr_map)
target_include_directories(flockxr_map PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(flockxr_map PUBLIC Eigen3::Eigen PRIVATE octomap flockxr::options)
