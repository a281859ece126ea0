# The `haif` command line. Each sub-command lives in its own cmd_*.cpp and registers itself
# (command_registry.hpp), so adding a command never touches main.cpp.
file(GLOB HAIF_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# Commands that train or run the neural models (learning/) need the LibTorch layers.
if(TARGET haif_training)
  file(GLOB HAIF_LEARNING_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/learning/cmd_*.cpp)
  list(APPEND HAIF_LEARNING_COMMAND_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/learning/model_card.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/learning/train_options.cpp)
endif()
add_executable(haif main.cpp command_registry.cpp maze_options.cpp terminal.cpp agent_options.cpp ${HAIF_COMMAND_SOURCES}
  ${HAIF_LEARNING_COMMAND_SOURCES})
target_link_libraries(haif PRIVATE haif_core haif_env CLI11::CLI11 spdlog::spdlog Threads::Threads)
foreach(lib haif_cogmap haif_agent_interface haif_baselines haif_eval haif_sweep haif_models haif_training haif_active)
  if(TARGET ${lib})
    target_link_libraries(haif PRIVATE ${lib})
  endif()
endforeach()
if(TARGET haif_active)
  # Per file, so that adding the agent does not change (and rebuild) every other command.
  set_source_files_properties(agent_options.cpp PROPERTIES COMPILE_DEFINITIONS HAIF_HAS_AGENT=1)
  # haif run writes its video through OpenCV's videoio (FFmpeg backend); only its file needs
  # OpenCV's headers.
  target_link_libraries(haif PRIVATE "$<LINK_ONLY:opencv_videoio>" "$<LINK_ONLY:opencv_imgproc>" "$<LINK_ONLY:opencv_core>")
  set_property(SOURCE learning/cmd_run.cpp APPEND PROPERTY INCLUDE_DIRECTORIES ${OpenCV_INCLUDE_DIRS})
endif()
haif_target_defaults(haif)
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
