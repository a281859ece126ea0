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

# ccache, where installed. Paths under the checkout are hashed relative to it (base_dir), so that a
# second clone or worktree here is served the first one's objects; the sloppiness lets the
# precompiled LibTorch header and the files that use it be cached too (ccache's manual, "Precompiled
# headers"). The tests keep absolute paths out of their flags for the same reason.
find_program(HAIF_CCACHE ccache)
if(HAIF_CCACHE)
  set(HAIF_CCACHE_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${HAIF_CCACHE})
  # __FILE__ relative to the checkout (Catch2 writes it into every test case).
  add_compile_options(-fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HAIF_CCACHE_LAUNCHER})
  set(CMAKE_C_COMPILER_LAUNCHER ${HAIF_CCACHE_LAUNCHER})
endif()

option(HAIF_BUILD_TESTS "Build the Catch2 test suites" ON)
option(HAIF_WITH_TORCH "Build the LibTorch layers (models/, training/)" ON)

find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)

# Warnings are errors only for our own targets, never for the system headers. Every target is a
# unity build of one translation unit.
function(haif_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  haif_unity(${target})
endfunction()

# LibTorch's header costs ~30 s per translation unit, and ~10 s even precompiled (the header is
# 570 MB); pybind11's and CLI11's cost less but add up. Each translation unit also instantiates
# and compiles again every LibTorch template it uses: haif_training as one unit costs 37 s of CPU,
# as four batches 83 s. So a unity build compiles each target as one translation unit
# (docs/PERFORMANCE.md, "2026-12-23: one translation unit per target"); the price is a longer
# rebuild after editing one file. OFF gives one object per file, for editors and for bisecting a
# compile error.
option(HAIF_UNITY_BUILD "Compile each target as one translation unit (unity build)" ON)
function(haif_unity target)
  if(HAIF_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
endfunction()

# One precompiled LibTorch header for every target that uses LibTorch: building it costs ~30 s,
# once. Targets reuse haif_models' (same compile flags), so it must exist first.
function(haif_torch_pch target)
  if(TARGET haif_models AND NOT target STREQUAL haif_models)
    target_precompile_headers(${target} REUSE_FROM haif_models)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      # The header was compiled -fPIC, for a library; GCC ignores it under an executable's -fPIE.
      set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
      target_compile_options(${target} PRIVATE -fPIC)
    endif()
  endif()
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
