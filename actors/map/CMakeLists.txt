# Map core: the fused OctoMap occupancy map, its occupied-voxel index, change journal and
# local distance fields. No CAF, no transport types.
flockxr_add_core(map
  SOURCES core/occupancy_map.cpp core/scan_integrator.cpp core/voxel_index.cpp core/change_journal.cpp
          core/distance_field.cpp
  DEPENDS flockxr::result)
target_link_libraries(flockxr_map PRIVATE octomap)
