# Runs spheroid on PRM (on RANKS ranks) in WORKDIR and compares its
# output/statistics.csv, without the wall_time column, with EXPECTED; checks
# that the fields named in solution.pvd and the provenance files are there.
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
get_filename_component(_prm_dir ${PRM} DIRECTORY)
file(COPY ${PRM} DESTINATION ${WORKDIR})
# Shared base files that the scene includes.
file(GLOB _includes ${_prm_dir}/*.inc)
if(_includes)
  file(COPY ${_includes} DESTINATION ${WORKDIR})
endif()
get_filename_component(_prm_name ${PRM} NAME)

set(_launcher)
# Open MPI refuses to start as root (containers, CI) without consent.
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
if(RANKS GREATER 1)
  set(_launcher ${MPIEXEC} -np ${RANKS} --oversubscribe)
endif()
execute_process(
  COMMAND ${_launcher} ${SPHEROID} ${_prm_name}
  WORKING_DIRECTORY ${WORKDIR}
  RESULT_VARIABLE _status
  OUTPUT_FILE ${WORKDIR}/screen.log
  ERROR_FILE ${WORKDIR}/screen.log)
if(NOT _status EQUAL 0)
  file(READ ${WORKDIR}/screen.log _log)
  message(FATAL_ERROR "spheroid failed (${_status}):\n${_log}")
endif()

file(STRINGS ${WORKDIR}/output/statistics.csv _lines)
list(GET _lines 0 _header)
string(REPLACE "," ";" _names "${_header}")
list(FIND _names wall_time _drop)
set(_filtered "")
foreach(_line ${_lines})
  string(REPLACE "," ";" _fields "${_line}")
  if(_drop GREATER -1)
    list(REMOVE_AT _fields ${_drop})
  endif()
  string(REPLACE ";" "," _kept "${_fields}")
  string(APPEND _filtered "${_kept}\n")
endforeach()
file(WRITE ${WORKDIR}/statistics.filtered.csv "${_filtered}")

execute_process(
  COMMAND ${NUMDIFF} -q -a 1e-11 -r 1e-6 -s " \t\n,"
    ${WORKDIR}/statistics.filtered.csv ${EXPECTED}
  RESULT_VARIABLE _differs
  OUTPUT_VARIABLE _diff)
if(NOT _differs EQUAL 0)
  execute_process(
    COMMAND ${NUMDIFF} -a 1e-11 -r 1e-6 -s " \t\n,"
      ${WORKDIR}/statistics.filtered.csv ${EXPECTED}
    OUTPUT_VARIABLE _diff)
  message(FATAL_ERROR
    "statistics differ from ${EXPECTED}:\n${_diff}\n"
    "New output: ${WORKDIR}/statistics.filtered.csv")
endif()

# The fields of every output time, and what the run says about itself.
foreach(_file parameters.prm parameters.json statistics.md log.txt)
  if(NOT EXISTS ${WORKDIR}/output/${_file})
    message(FATAL_ERROR "the run wrote no output/${_file}")
  endif()
endforeach()
if(EXISTS ${WORKDIR}/output/solution.xdmf)
  # Output format = hdf5: the index names one .h5 file an output time.
  file(STRINGS ${WORKDIR}/output/solution.xdmf _records REGEX "<Time Value")
  file(STRINGS ${WORKDIR}/output/solution.xdmf _data REGEX "solution_[0-9]+\\.h5")
  foreach(_line ${_data})
    string(REGEX REPLACE ".*(solution_[0-9]+\\.h5).*" "\\1" _h5 "${_line}")
    if(NOT EXISTS ${WORKDIR}/output/${_h5})
      message(FATAL_ERROR "solution.xdmf names ${_h5}, which is missing")
    endif()
  endforeach()
elseif(EXISTS ${WORKDIR}/output/solution.pvd)
  file(STRINGS ${WORKDIR}/output/solution.pvd _records REGEX "<DataSet")
  foreach(_record ${_records})
    string(REGEX REPLACE ".*file=\"([^\"]*)\".*" "\\1" _pvtu "${_record}")
    if(NOT EXISTS ${WORKDIR}/output/${_pvtu})
      message(FATAL_ERROR "solution.pvd names ${_pvtu}, which is missing")
    endif()
    file(STRINGS ${WORKDIR}/output/${_pvtu} _pieces REGEX "<Piece")
    foreach(_piece ${_pieces})
      string(REGEX REPLACE ".*Source=\"([^\"]*)\".*" "\\1" _vtu "${_piece}")
      if(NOT EXISTS ${WORKDIR}/output/${_vtu})
        message(FATAL_ERROR "${_pvtu} names ${_vtu}, which is missing")
      endif()
    endforeach()
  endforeach()
else()
  message(FATAL_ERROR "the run wrote no fields (solution.pvd or solution.xdmf)")
endif()
list(LENGTH _records _n_records)
if(_n_records LESS 2)
  message(FATAL_ERROR "the field index lists ${_n_records} output times")
endif()
file(STRINGS ${WORKDIR}/output/log.txt _first LIMIT_COUNT 1)
if(NOT _first MATCHES "^spheroid [0-9]")
  message(FATAL_ERROR "log.txt does not start with the version line: ${_first}")
endif()
