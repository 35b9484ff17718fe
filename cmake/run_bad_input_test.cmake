# Runs spheroid on a broken PRM: it must exit non-zero and print exactly one
# line on stderr that contains the text after "# expect: " in its first line
# (or EXPECTED, when given).
# The CSV files beside it (measured data of the fit cases) are copied into
# the working directory, where the PRM names them.
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
get_filename_component(_prm_directory ${PRM} DIRECTORY)
file(GLOB _data ${_prm_directory}/*.csv)
if(_data)
  file(COPY ${_data} DESTINATION ${WORKDIR})
endif()
if(DEFINED EXPECTED)
  set(_expected "${EXPECTED}")
else()
  file(STRINGS ${PRM} _first LIMIT_COUNT 1)
  string(REGEX REPLACE "^# expect: " "" _expected "${_first}")
endif()
execute_process(
  COMMAND ${SPHEROID} ${PRM}
  WORKING_DIRECTORY ${WORKDIR}
  RESULT_VARIABLE _status
  OUTPUT_VARIABLE _stdout
  ERROR_VARIABLE _stderr)
if(_status EQUAL 0)
  message(FATAL_ERROR "spheroid accepted ${PRM}:\n${_stdout}")
endif()
string(STRIP "${_stderr}" _stderr)
string(FIND "${_stderr}" "\n" _newline)
if(NOT _newline EQUAL -1)
  message(FATAL_ERROR "more than one line on stderr:\n${_stderr}")
endif()
string(FIND "${_stderr}" "${_expected}" _found)
if(_found EQUAL -1)
  message(FATAL_ERROR "stderr does not mention '${_expected}':\n${_stderr}")
endif()
message(STATUS "ok: ${_stderr}")
