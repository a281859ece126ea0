# Python tests of the haif module (tools/python), run by ctest with Debian's interpreter; absent
# where the module is not built (no Python 3 development files or pybind11).
if(NOT TARGET haif_python)
  message(STATUS "haif Python tests: not built (no Python module)")
  return()
endif()

# The C++ reference the tests compare against (episodes, error messages, PNG decoding).
add_executable(haif_py_reference cpp_reference.cpp)
target_link_libraries(haif_py_reference PRIVATE haif_env haif_core)
haif_target_defaults(haif_py_reference)

file(GLOB HAIF_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${HAIF_PYTHON_TESTS})
  get_filename_component(test_module ${test_file} NAME_WE)
  add_test(NAME python.${test_module}
           COMMAND ${Python3_EXECUTABLE} -m unittest -v ${test_module}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # A test file whose cases skip for a missing input (fixtures, a haif without LibTorch) shows as
  # skipped, not passed.
  set_tests_properties(python.${test_module} PROPERTIES
    TIMEOUT 300
    SKIP_REGULAR_EXPRESSION "skipped 'SKIPPED: "
    ENVIRONMENT "PYTHONPATH=${HAIF_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;HAIF_SOURCE_DIR=${PROJECT_SOURCE_DIR};HAIF_PY_REFERENCE=$<TARGET_FILE:haif_py_reference>;HAIF_BINARY=$<TARGET_FILE:haif>;HAIF_TEST_SCRATCH=${PROJECT_BINARY_DIR}/test_scratch;HAIF_BUILD_DIR=${PROJECT_BINARY_DIR}")
endforeach()
