# The RL baselines as agents (rl:count, rl:rnd, rl:icm, rl:cbet, rl:noveld, rl:e3b): a trained policy of training/rl
# behind the agent interface. Needs the LibTorch layer through haif_rl; its header is torch-free.
add_library(haif_rl_agent src/rl_agent.cpp)
target_include_directories(haif_rl_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_rl_agent PUBLIC haif_agent_interface haif_env haif_core PRIVATE haif_rl)
# On the one file that reads it: an absolute path in every file's flags would keep ccache from
# serving another clone (CMakeLists.txt, "ccache"); the file compiles outside the unity batches.
set_source_files_properties(src/rl_agent.cpp PROPERTIES COMPILE_DEFINITIONS "HAIF_WEIGHTS_DIR=\"${PROJECT_SOURCE_DIR}/weights\"")
haif_target_defaults(haif_rl_agent)
