# loader/: the one configuration boundary. Strict YAML loading of scenarios
# and checks files into core's plain structs; yaml-cpp stays private.
add_library(uavsim_loader STATIC
  config_error.cpp
  config_text.cpp
  yaml_kit.cpp
  scenario_schema.cpp
  scenario_loader.cpp
  scenario_writer.cpp
  checks_loader.cpp
)
target_include_directories(uavsim_loader PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_loader
  PUBLIC uavsim_core
  PRIVATE yaml-cpp uavsim_warnings)
