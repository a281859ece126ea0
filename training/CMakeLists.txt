# Data collection, datasets and trainers. The collector proper needs no LibTorch; shards,
# datasets, trainers and evaluations do.
add_library(haif_training
  src/behaviour.cpp
  src/collect_config.cpp
  src/collector.cpp
  src/shard.cpp
  src/ego_dataset.cpp
  src/session_config.cpp
  src/train_loop.cpp
  src/training_session.cpp
  src/ego_trainer.cpp
  src/ego_evaluation.cpp
  src/ego_scores.cpp
  src/place_data.cpp
  src/allo_loss.cpp
  src/allo_trainer.cpp
  src/place_evaluation.cpp
  src/place_walk_evaluation.cpp
  src/view_trainer.cpp
  src/view_evaluation.cpp
)
target_include_directories(haif_training PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_training PUBLIC haif_env haif_models PRIVATE haif_perturb Threads::Threads)
haif_torch_pch(haif_training)
haif_target_defaults(haif_training)

# The RL baselines: their own library below training/ (training/rl/CMakeLists.txt).
add_subdirectory(rl)
