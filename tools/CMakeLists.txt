# The `haif` command line. Each sub-command lives in its own cmd_*.cpp and registers itself
# (command_registry.hpp), so adding a command never touches main.cpp.
file(GLOB HAIF_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(haif main.cpp command_registry.cpp learning_module.cpp maze_options.cpp terminal.cpp agent_options.cpp sweep_training.cpp
  perturb_options.cpp ${HAIF_COMMAND_SOURCES})
target_link_libraries(haif PRIVATE haif_core haif_env haif_perturb CLI11::CLI11 spdlog::spdlog Threads::Threads ${CMAKE_DL_LIBS})
foreach(lib haif_cogmap haif_agent_interface haif_baselines haif_eval haif_sweep)
  if(TARGET ${lib})
    target_link_libraries(haif PRIVATE ${lib})
  endif()
endforeach()
# The learning module (learning_module.hpp) resolves what it shares with the binary (the command
# registry, the agent hooks, the stop flag, the terminal) against the binary's own symbols.
set_target_properties(haif PROPERTIES ENABLE_EXPORTS ON)
haif_target_defaults(haif)
# Unity groups: CLI11's and nlohmann's headers paid once for the commands; main.cpp and the
# registry stay single.
if(HAIF_UNITY_BUILD)
  set_target_properties(haif PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set(haif_light_sources maze_options.cpp terminal.cpp sweep_training.cpp perturb_options.cpp agent_options.cpp learning_module.cpp ${HAIF_COMMAND_SOURCES})
  set_source_files_properties(${haif_light_sources} PROPERTIES UNITY_GROUP commands)
endif()

# The commands that train or run the neural models (learning/), and the haif and rl:* agents: the
# LibTorch half, a module the binary loads only for the command lines that need it.
if(TARGET haif_training AND TARGET haif_active AND TARGET haif_rl_agent)
  file(GLOB HAIF_LEARNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/learning/*.cpp)
  add_library(haif_learning MODULE ${HAIF_LEARNING_SOURCES})
  target_link_libraries(haif_learning PRIVATE haif_core haif_env haif_perturb haif_cogmap haif_agent_interface haif_baselines haif_eval
    haif_sweep haif_models haif_training haif_active haif_rl haif_rl_agent CLI11::CLI11 spdlog::spdlog Threads::Threads)
  # haif run composes its video frames with OpenCV's imgproc (the video file: the media module).
  target_link_libraries(haif_learning PRIVATE "$<LINK_ONLY:opencv_imgproc>" "$<LINK_ONLY:opencv_core>")
  target_include_directories(haif_learning SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  haif_target_defaults(haif_learning)
  # One translation unit on the precompiled LibTorch header: three of its files include LibTorch.
  haif_torch_pch(haif_learning)
  set_target_properties(haif_learning PROPERTIES PREFIX "lib" OUTPUT_NAME haif_learning LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_compile_definitions(haif PRIVATE HAIF_LEARNING_MODULE="libhaif_learning.so")
  # Building haif builds what it loads.
  add_dependencies(haif haif_learning)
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
