# One Catch2 executable per area (tests/<area>/), registered with CTest one entry per source file
# (`<area>.<file>`, e.g. `agent.test_paper_guard`): each process pays the libraries' start-up
# (LibTorch's ~0.5 s) once per file instead of once per test case, which was a third of the
# suite's time. The LibTorch areas (models, training, rl) share one executable,
# `build/tests/haif_torch_tests`: each LibTorch translation unit pays ~7 s just to load the
# precompiled header, so three suites as one unit save two of those. Catch2 names the failing case
# in the entry's output; one case alone runs as `build/tests/<area>/<binary> "name"`.
find_package(Catch2 2 REQUIRED)

# The test files themselves compile at -O1: Catch2's macros make large functions that -O3 spends
# long on, and the work a test waits for runs in the libraries, built as Release. The LibTorch
# suites stay at the libraries' flags: the precompiled header serves those flags only. Catch2's own
# main runs no work a test waits for: -O0 halves its compile.
set(haif_test_optimisation "$<$<CONFIG:Release>:-O1>")

add_library(haif_catch_main STATIC catch_main.cpp)
target_compile_options(haif_catch_main PRIVATE "$<$<CONFIG:Release>:-O0>")
target_link_libraries(haif_catch_main PUBLIC Catch2::Catch2 haif_core)
target_include_directories(haif_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(haif_catch_main PRIVATE
  HAIF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HAIF_BINARY="$<TARGET_FILE:haif>")

# One CTest entry per source file of `binary` that holds test cases, named <area>.<file>.
function(haif_register_test_files binary area)
  foreach(source ${ARGN})
    file(STRINGS ${source} cases REGEX "^TEST_CASE[(]")
    if(NOT cases)
      continue()
    endif()
    get_filename_component(file ${source} NAME_WE)
    # -# tags every case with its file; --warn NoTests fails an entry that matches none.
    add_test(NAME ${area}.${file} COMMAND ${binary} "-#" "[#${file}]" --warn NoTests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    # A hung test fails after 5 minutes instead of hanging CI (the slowest file takes ~25 s under -j2).
    set_tests_properties(${area}.${file} PROPERTIES TIMEOUT 300)
  endforeach()
endfunction()

function(haif_absolute_sources out)
  set(absolute)
  foreach(source ${ARGN})
    if(NOT IS_ABSOLUTE ${source})
      set(source ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    endif()
    list(APPEND absolute ${source})
  endforeach()
  set(${out} ${absolute} PARENT_SCOPE)
endfunction()

# haif_add_test_suite(<name> SOURCES ... LIBS ...): an area's torch-free suite.
function(haif_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE haif_catch_main ${ARG_LIBS})
  add_dependencies(${name} haif)
  haif_target_defaults(${name})
  target_compile_options(${name} PRIVATE ${haif_test_optimisation})
  get_filename_component(area ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  haif_absolute_sources(sources ${ARG_SOURCES})
  haif_register_test_files(${name} ${area} ${sources})
endfunction()

# haif_add_torch_tests(SOURCES ... LIBS ... INCLUDES ...): an area's LibTorch test files, compiled
# into the one haif_torch_tests executable made below, once every area has added its files.
function(haif_add_torch_tests)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  get_filename_component(area ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  haif_absolute_sources(sources ${ARG_SOURCES})
  set_property(GLOBAL APPEND PROPERTY HAIF_TORCH_TEST_SOURCES ${sources})
  set_property(GLOBAL APPEND PROPERTY HAIF_TORCH_TEST_LIBS ${ARG_LIBS})
  set_property(GLOBAL APPEND PROPERTY HAIF_TORCH_TEST_INCLUDES ${ARG_INCLUDES})
  set_property(GLOBAL APPEND PROPERTY HAIF_TORCH_TEST_AREAS ${area})
  set_property(GLOBAL PROPERTY HAIF_TORCH_TEST_SOURCES_${area} ${sources})
endfunction()

file(GLOB HAIF_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${HAIF_TEST_AREAS})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

get_property(torch_test_sources GLOBAL PROPERTY HAIF_TORCH_TEST_SOURCES)
if(torch_test_sources)
  get_property(torch_test_libs GLOBAL PROPERTY HAIF_TORCH_TEST_LIBS)
  get_property(torch_test_includes GLOBAL PROPERTY HAIF_TORCH_TEST_INCLUDES)
  get_property(torch_test_areas GLOBAL PROPERTY HAIF_TORCH_TEST_AREAS)
  list(REMOVE_DUPLICATES torch_test_libs)
  add_executable(haif_torch_tests ${torch_test_sources})
  target_link_libraries(haif_torch_tests PRIVATE haif_catch_main ${torch_test_libs})
  target_include_directories(haif_torch_tests PRIVATE ${torch_test_includes})
  add_dependencies(haif_torch_tests haif)
  haif_target_defaults(haif_torch_tests)
  haif_torch_pch(haif_torch_tests)
  foreach(area ${torch_test_areas})
    get_property(sources GLOBAL PROPERTY HAIF_TORCH_TEST_SOURCES_${area})
    haif_register_test_files(haif_torch_tests ${area} ${sources})
  endforeach()
endif()
