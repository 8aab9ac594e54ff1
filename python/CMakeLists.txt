# The Python package `rotorbeam` (docs/python.md): the pybind11 extension `rotorbeam._core` (thin
# bindings of the library, python/bindings/) and the pure-Python modules (python/rotorbeam/).
#
# Build tree: ${CMAKE_CURRENT_BINARY_DIR}/rotorbeam/ holds _core and copies of the Python
# modules, so PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} gives `import rotorbeam`.
# Install (component `python`): into ROTORBEAM_PYTHON_INSTALL_DIR (relative to the prefix:
# with the default prefix /usr/local, Debian's python3 finds it without PYTHONPATH).

# The interpreter: Debian's /usr/bin/python3 (it has numpy, pytest and matplotlib) unless
# Python3_EXECUTABLE is given on the command line.
if(NOT DEFINED CACHE{Python3_EXECUTABLE} AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)
set(ROTORBEAM_PYTHON ${Python3_EXECUTABLE} CACHE INTERNAL "interpreter of the Python package")

# The extension is a shared object, so the static library modules it links must be
# position-independent code.
set_target_properties(rotorbeam_math rotorbeam_section rotorbeam_beam rotorbeam_ffr rotorbeam_mbs
                      rotorbeam_io rotorbeam_analysis rotorbeam_report
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

# One translation unit per analysis: with pybind11's Eigen and STL casters each takes about a
# minute to compile, so that the cores compile them side by side (also in a unity build).
pybind11_add_module(rotorbeam_python_core MODULE NO_EXTRAS
  bindings/module.cc bindings/case_bindings.cc bindings/equilibrium_bindings.cc
  bindings/modes_bindings.cc bindings/campbell_bindings.cc bindings/simulation_bindings.cc
  bindings/sweep_bindings.cc bindings/stability_bindings.cc
  bindings/errors.cc bindings/json_to_python.cc)
target_link_libraries(rotorbeam_python_core PRIVATE rotorbeam_report)
rotorbeam_warnings(rotorbeam_python_core)
set(ROTORBEAM_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/rotorbeam)
set_target_properties(rotorbeam_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${ROTORBEAM_PYTHON_PACKAGE_DIR}
  UNITY_BUILD OFF)

# The pure-Python modules, copied next to _core (re-copied when they change).
file(GLOB ROTORBEAM_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rotorbeam/*.py)
set(copied)
foreach(source ${ROTORBEAM_PY_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${ROTORBEAM_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${ROTORBEAM_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${source} COMMENT "rotorbeam package: ${name}")
  list(APPEND copied ${ROTORBEAM_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(rotorbeam_python ALL DEPENDS ${copied} rotorbeam_python_core)

# Install location: the interpreter's own site directory relative to its prefix
# (lib/python3.11/dist-packages on Debian, under /usr/local; lib/python3.X/site-packages
# elsewhere).
if(NOT DEFINED ROTORBEAM_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import os, sys, sysconfig; p = sysconfig.get_path('platlib'); print(next((os.path.relpath(p, b) for b in ('/usr/local', sys.prefix) if p.startswith(b + '/')), ''))"
    OUTPUT_VARIABLE rel OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE status)
  if(NOT status EQUAL 0 OR rel STREQUAL "" OR rel MATCHES "^\\.\\.")
    set(rel lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
  endif()
  set(ROTORBEAM_PYTHON_INSTALL_DIR ${rel} CACHE STRING
      "where `cmake --install` puts the rotorbeam package (relative: to the install prefix)")
endif()
install(TARGETS rotorbeam_python_core LIBRARY DESTINATION ${ROTORBEAM_PYTHON_INSTALL_DIR}/rotorbeam
        COMPONENT python)
install(FILES ${ROTORBEAM_PY_SOURCES} DESTINATION ${ROTORBEAM_PYTHON_INSTALL_DIR}/rotorbeam
        COMPONENT python)

if(NOT ROTORBEAM_TESTS)
  return()
endif()
# Tests: pytest on the build-tree package, against the built command line.
set(ROTORBEAM_PYTEST_ENV
  "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
  "ROTORBEAM_BINARY=$<TARGET_FILE:rotorbeam>"
  "ROTORBEAM_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "MPLBACKEND=Agg")
add_test(NAME python_package
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_package PROPERTIES ENVIRONMENT "${ROTORBEAM_PYTEST_ENV}")

# `cmake --install` of the package into a scratch prefix, then imported from there alone.
add_test(NAME python_install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-test
                 -DINSTALL_DIR=${ROTORBEAM_PYTHON_INSTALL_DIR} -DPYTHON=${Python3_EXECUTABLE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.cmake)

# The example script (examples/): a torsion-stiffness sweep, its picture in the build tree.
add_test(NAME python_example_torsion_stiffness_sweep
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/torsion_stiffness_sweep.py
                 --out ${CMAKE_CURRENT_BINARY_DIR}/example-torsion-sweep --check)
set_tests_properties(python_example_torsion_stiffness_sweep PROPERTIES
                     ENVIRONMENT "${ROTORBEAM_PYTEST_ENV}")
