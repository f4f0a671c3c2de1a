demcp_add_component(config
  SOURCES schema.cpp parameters.cpp config.cpp defaults.cpp generate_docs.cpp
  DEPENDS demcp_util yaml-cpp)

# Regenerates the configuration reference: demcp_config_docs docs/config.md
add_executable(demcp_config_docs config_docs_main.cpp)
target_link_libraries(demcp_config_docs PRIVATE demcp_config)
demcp_target_options(demcp_config_docs)
