cmake_minimum_required(VERSION 3.18)
project(haif VERSION 0.1.0 LANGUAGES C CXX)

# One library per folder; dependencies point one way: core <- env <- models <- training, agent uses env.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(HAIF_CCACHE ccache)
if(HAIF_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HAIF_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${HAIF_CCACHE})
endif()

option(HAIF_BUILD_TESTS "Build the Catch2 test suites" ON)
option(HAIF_WITH_TORCH "Build the LibTorch layers (models/, training/)" ON)

find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)

# Warnings are errors only for our own targets, never for the system headers.
function(haif_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

add_subdirectory(core)
add_subdirectory(env)
# The LibTorch layers join the build as their issues land; each folder owns its CMakeLists.txt.
# Torch is found here, once, because its imported targets are visible only below the directory
# that found it, and tools/ links them too.
if(HAIF_WITH_TORCH AND (EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/models/CMakeLists.txt OR EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/training/CMakeLists.txt))
  find_package(Torch REQUIRED)
endif()
foreach(layer models training)
  if(HAIF_WITH_TORCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
add_subdirectory(agent)
add_subdirectory(tools)

if(HAIF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
