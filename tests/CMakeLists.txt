# One Catch2 executable per area (tests/<area>/), each registered with CTest test by test.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(haif_catch_main STATIC catch_main.cpp)
target_link_libraries(haif_catch_main PUBLIC Catch2::Catch2 haif_core)
target_include_directories(haif_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(haif_catch_main PUBLIC
  HAIF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HAIF_BINARY="$<TARGET_FILE:haif>")

# haif_add_test_suite(<name> SOURCES ... LIBS ...)
function(haif_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE haif_catch_main ${ARG_LIBS})
  add_dependencies(${name} haif)
  haif_target_defaults(${name})
  # A hung test fails after 5 minutes instead of hanging CI (the slowest takes ~35 s under -j2).
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB HAIF_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${HAIF_TEST_AREAS})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
