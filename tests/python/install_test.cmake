# The install as docs/python.md gives it: `cmake --install BUILD --component python --prefix PREFIX`,
# then Python with PYTHONUSERBASE=PREFIX imports kolsky from PREFIX (not from the build tree) and
# finds the kolsky program installed beside it.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --component python --prefix ${PREFIX} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install of the python component failed: ${status}")
endif()
set(ENV{PYTHONUSERBASE} ${PREFIX})
set(ENV{PYTHONPATH} "")
execute_process(COMMAND ${PYTHON} -c "import kolsky, os, sys
assert kolsky.__file__.startswith(os.environ['PYTHONUSERBASE']), kolsky.__file__
program = kolsky._program()
assert program.startswith(os.environ['PYTHONUSERBASE']), program
print(kolsky.__version__, kolsky.__file__, program)"
                WORKING_DIRECTORY ${PREFIX} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the installed package does not import: ${err}")
endif()
