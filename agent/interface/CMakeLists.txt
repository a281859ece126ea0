add_library(haif_agent_interface
  src/agent.cpp
  src/factory.cpp
)
target_include_directories(haif_agent_interface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_agent_interface PUBLIC haif_env haif_core nlohmann_json::nlohmann_json)
haif_target_defaults(haif_agent_interface)
