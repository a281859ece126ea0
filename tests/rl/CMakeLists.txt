# The RL baselines (training/rl, agent/rl). Needs the LibTorch layer; a HAIF_WITH_TORCH=OFF build
# has no haif_rl and skips this folder. The tests reach the library's private headers (the
# networks, V-trace) to check them against hand-computed values.
if(NOT TARGET haif_rl)
  return()
endif()
haif_add_torch_tests(
  SOURCES test_rl_bonus.cpp test_rl_learner.cpp test_rl_commands.cpp
  LIBS haif_rl haif_rl_agent haif_vector_env haif_models
  INCLUDES ${PROJECT_SOURCE_DIR}/training/rl/src)
