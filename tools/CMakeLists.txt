# The `haif` command line. Each sub-command lives in its own cmd_*.cpp and registers itself
# (command_registry.hpp), so adding a command never touches main.cpp.
file(GLOB HAIF_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# Commands that train or run the neural models (learning/) need the LibTorch layers.
if(TARGET haif_training)
  file(GLOB HAIF_LEARNING_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/learning/cmd_*.cpp)
  list(APPEND HAIF_LEARNING_COMMAND_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/learning/model_card.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/learning/train_options.cpp ${CMAKE_CURRENT_SOURCE_DIR}/learning/sweep_train_rl.cpp)
endif()
add_executable(haif main.cpp command_registry.cpp maze_options.cpp terminal.cpp agent_options.cpp sweep_training.cpp perturb_options.cpp ${HAIF_COMMAND_SOURCES}
  ${HAIF_LEARNING_COMMAND_SOURCES})
target_link_libraries(haif PRIVATE haif_core haif_env haif_perturb CLI11::CLI11 spdlog::spdlog Threads::Threads)
foreach(lib haif_cogmap haif_agent_interface haif_baselines haif_eval haif_sweep haif_models haif_training haif_active haif_rl haif_rl_agent)
  if(TARGET ${lib})
    target_link_libraries(haif PRIVATE ${lib})
  endif()
endforeach()
if(TARGET haif_active)
  # Per file, so that adding the agent does not change (and rebuild) every other command.
  set_source_files_properties(agent_options.cpp PROPERTIES COMPILE_DEFINITIONS HAIF_HAS_AGENT=1)
  # haif run writes its video through OpenCV's videoio (FFmpeg backend). The include path is the
  # target's, not cmd_run.cpp's alone: a file with its own properties drops out of the unity build.
  target_link_libraries(haif PRIVATE "$<LINK_ONLY:opencv_videoio>" "$<LINK_ONLY:opencv_imgproc>" "$<LINK_ONLY:opencv_core>")
  target_include_directories(haif SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
if(TARGET haif_rl_agent)
  # The RL baselines' agents (agent/rl); APPEND keeps HAIF_HAS_AGENT above.
  set_property(SOURCE agent_options.cpp APPEND PROPERTY COMPILE_DEFINITIONS HAIF_HAS_RL_AGENT=1)
endif()
haif_target_defaults(haif)
# Unity groups: the commands that include LibTorch pay its header once, together; the others
# share CLI11's and nlohmann's in two batches. main.cpp and the registry stay single.
if(HAIF_UNITY_BUILD)
  set_target_properties(haif PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set(haif_torch_commands learning/cmd_bench_allo.cpp learning/cmd_bench_ego.cpp learning/cmd_eval_ego.cpp)
  # agent_options.cpp has its own definition and compiles alone.
  set(haif_light_sources maze_options.cpp terminal.cpp sweep_training.cpp perturb_options.cpp ${HAIF_COMMAND_SOURCES} ${HAIF_LEARNING_COMMAND_SOURCES})
  list(TRANSFORM haif_torch_commands PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  list(REMOVE_ITEM haif_light_sources ${haif_torch_commands})
  list(LENGTH haif_light_sources light_count)
  math(EXPR half "(${light_count} + 1) / 2")
  set(index 0)
  foreach(source ${haif_light_sources})
    if(index LESS half)
      set_source_files_properties(${source} PROPERTIES UNITY_GROUP commands_a)
    else()
      set_source_files_properties(${source} PROPERTIES UNITY_GROUP commands_b)
    endif()
    math(EXPR index "${index} + 1")
  endforeach()
  if(TARGET haif_training)
    set_source_files_properties(${haif_torch_commands} PROPERTIES UNITY_GROUP torch_commands)
  endif()
endif()
set_target_properties(haif PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The Python module (docs/PYTHON.md), for Debian's own interpreter: the python3 first on PATH may
# be another one without Debian's numpy and torch. Built only where Python 3 and pybind11 exist.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the haif module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  add_subdirectory(python)
else()
  message(STATUS "haif Python module: not built (needs Python 3 development files and pybind11-dev)")
endif()
