# agent/ holds several small libraries, one per sub-folder, each with its own CMakeLists.txt:
#   cogmap/     the cognitive map (pose cells, view cells, experience graph); no env, no torch
#   baselines/  reference agents behind the common agent interface
#   eval/       the evaluation harness
#   sweep/      ablation sweeps over the harness: spec expansion, local and Slurm executors, tables
#   active/     the haif agent (needs the LibTorch layer, models/)
#   rl/         the RL baselines rl:count|rnd|icm|cbet|noveld|e3b (needs training/rl)
foreach(part interface cogmap baselines eval sweep)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(TARGET haif_models)
  add_subdirectory(active)
endif()
# rl/: the RL baselines as agents, over training/rl (haif_rl).
if(TARGET haif_rl)
  add_subdirectory(rl)
endif()
