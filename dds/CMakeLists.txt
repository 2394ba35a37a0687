# The only code that touches Fast DDS: profiles, participant, typed endpoints,
# conversions to and from core, validation of incoming samples; plus the
# process support shared by world, agent and monitor.
# The shared node options, without Fast DDS (the launcher forwards them).
add_library(uavsim_node_options STATIC node_options.cpp address_list.cpp)
target_include_directories(uavsim_node_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_node_options PUBLIC CLI11::CLI11 PRIVATE uavsim_warnings)

add_library(uavsim_dds STATIC
  dds_error.cpp
  guid.cpp
  profiles.cpp
  qos_log.cpp
  participant.cpp
  instance_filter.cpp
  discovery.cpp
  security.cpp
  lossy_transport.cpp
  conversions.cpp
  validation.cpp
  node_support.cpp
  world_watchdog.cpp
  node.cpp
)
target_include_directories(uavsim_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_dds
  PUBLIC uavsim_node_options uavsim_idl uavsim_core fastrtps fastcdr spdlog::spdlog CLI11::CLI11 Threads::Threads
  PRIVATE uavsim_warnings)
target_compile_definitions(uavsim_dds PRIVATE
  UAVSIM_SOURCE_PROFILES="${PROJECT_SOURCE_DIR}/config/dds/uavsim_profiles.xml")
