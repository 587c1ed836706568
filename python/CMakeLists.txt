# `import osvp`: the pybind11 extension osvp._core and the package around it, assembled in
# ${CMAKE_CURRENT_BINARY_DIR} (build/release/python) so the tests import it from the build tree:
#   PYTHONPATH=build/release/python python3 -c "import osvp"
#
# Debian's python3-numpy and python3-pytest belong to the system interpreter; a python3 earlier
# in PATH (pyenv, a virtualenv) usually has neither. -DPython3_EXECUTABLE=... chooses another.
if(NOT Python3_EXECUTABLE)
  find_program(OSVP_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(OSVP_SYSTEM_PYTHON3)
    set(Python3_EXECUTABLE ${OSVP_SYSTEM_PYTHON3})
  endif()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG REQUIRED)

set(OSVP_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/osvp)
pybind11_add_module(osvp_python_core MODULE
  module.cpp
  errors.cpp
  interrupt.cpp
  instance_bindings.cpp
  solve_bindings.cpp
  plan_bindings.cpp
  study_bindings.cpp
)
set_target_properties(osvp_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${OSVP_PYTHON_PACKAGE})
target_link_libraries(osvp_python_core PRIVATE osvp_analysis Python3::NumPy)

# The pure-Python part and the type stubs, copied next to the extension at every build.
set(OSVP_PYTHON_FILES __init__.py __init__.pyi _core.pyi py.typed)
foreach(file ${OSVP_PYTHON_FILES})
  add_custom_command(OUTPUT ${OSVP_PYTHON_PACKAGE}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/osvp/${file}
            ${OSVP_PYTHON_PACKAGE}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/osvp/${file} VERBATIM)
  list(APPEND OSVP_PYTHON_OUTPUTS ${OSVP_PYTHON_PACKAGE}/${file})
endforeach()
add_custom_target(osvp_python ALL DEPENDS ${OSVP_PYTHON_OUTPUTS} osvp_python_core osvp)

if(OSVP_BUILD_TESTS)
  # pytest exits 5 when it collects no test; run_pytest.py makes that a failure with a message.
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_pytest.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  # The guard itself: a selection that matches no test ends in run_pytest.py's failure message.
  add_test(NAME python_pytest_no_tests_is_a_failure
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_pytest.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests -k no_test_has_this_name)
  set(OSVP_PYTHON_TEST_ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};OSVP_BINARY=$<TARGET_FILE:osvp>;OSVP_SOURCE_DIR=${CMAKE_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  set_tests_properties(python_pytest PROPERTIES TIMEOUT 300
                       ENVIRONMENT "${OSVP_PYTHON_TEST_ENVIRONMENT}")
  set_tests_properties(python_pytest_no_tests_is_a_failure PROPERTIES TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "run_pytest: no tests collected"
                       ENVIRONMENT "${OSVP_PYTHON_TEST_ENVIRONMENT}")
endif()
