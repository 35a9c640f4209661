# The drone link over Cyclone DDS (C API). schema/drone_link.idl is compiled by idlc into the
# build directory and wrapped in one STATIC library (idlc_generate's INTERFACE target would
# compile the generated .c into every consumer).
enable_language(C)
find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET flockxr_dds_idl FILES ${PROJECT_SOURCE_DIR}/schema/drone_link.idl ${PROJECT_SOURCE_DIR}/schema/px4_msgs.idl
              WARNINGS no-implicit-extensibility)
set(FLOCKXR_DDS_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/drone_link.c ${CMAKE_CURRENT_BINARY_DIR}/px4_msgs.c)
add_library(flockxr_dds_types STATIC ${FLOCKXR_DDS_GENERATED})
add_dependencies(flockxr_dds_types flockxr_dds_idl)
set_source_files_properties(${FLOCKXR_DDS_GENERATED} PROPERTIES GENERATED TRUE)
target_include_directories(flockxr_dds_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(flockxr_dds_types PUBLIC CycloneDDS::ddsc)

# What the server and the drones share: participants, QoS, topics, the copies between the
# ROS 2 messages and the link core's views, the take-all loop, the samples' CDR bytes and
# their ROS 2 names and definitions (for recordings).
add_library(flockxr_dds participant.cpp wire.cpp px4_wire.cpp profile.cpp take.cpp cdr.cpp ros2_definitions.cpp
            ros2_msg_texts.cpp)
add_library(flockxr::dds ALIAS flockxr_dds)
target_include_directories(flockxr_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(flockxr_dds PUBLIC flockxr_dds_types flockxr::drone flockxr::scenario flockxr::result
                      PRIVATE flockxr::options)

# The server's side: readers, watchdog and command writers, handing samples to drone actors,
# and the tap that shows a recorder every sample.
add_library(flockxr_dds_link dds_link.cpp sample_tap.cpp)
target_link_libraries(flockxr_dds_link PUBLIC flockxr::dds flockxr::actors PRIVATE flockxr::log flockxr::options)
