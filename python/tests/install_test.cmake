# `cmake --install` of the Python package (component python) into PREFIX, then
# `import rotorbeam` from the installed copy alone (PYTHONPATH = PREFIX/INSTALL_DIR).
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                        --component python
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
if(IS_ABSOLUTE ${INSTALL_DIR})
  message(FATAL_ERROR "ROTORBEAM_PYTHON_INSTALL_DIR is absolute; this test needs a relative one")
endif()
set(site ${PREFIX}/${INSTALL_DIR})
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} ${PYTHON} -c
    "import os, sys, rotorbeam; assert os.path.dirname(rotorbeam.__file__) == os.path.join(sys.argv[1], 'rotorbeam'), rotorbeam.__file__; import rotorbeam._core, rotorbeam.plotting; print(rotorbeam.load_case)"
    ${site}
  WORKING_DIRECTORY ${PREFIX}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "import rotorbeam from ${site} failed")
endif()
