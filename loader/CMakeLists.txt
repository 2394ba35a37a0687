# Strict YAML loading of scenarios (config boundary: yaml-cpp stays private).
add_library(uavsim_loader STATIC
  scenario_loader.cpp
)
target_include_directories(uavsim_loader PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_loader
  PUBLIC uavsim_core
  PRIVATE yaml-cpp uavsim_warnings)
