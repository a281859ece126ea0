# Many seeded environments stepped together into caller-owned arrays, on a small thread pool:
# the core of the Python VectorEnv (tools/python) and of the RL learner (training/rl).
add_library(haif_vector_env
  src/env_spec.cpp
  src/seeded_env.cpp
  src/vector_core.cpp
  src/thread_pool.cpp
)
target_include_directories(haif_vector_env PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_vector_env PUBLIC haif_perturb haif_env haif_core Threads::Threads)
haif_target_defaults(haif_vector_env)
