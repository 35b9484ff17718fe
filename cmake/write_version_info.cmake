# Writes OUTPUT, a header with the program's version and the git commit of
# the source tree (SOURCE_DIR), at every build; the file is only touched when
# its content changes, so that only the one source that includes it is
# recompiled after a commit.
#
#   cmake -DSOURCE_DIR=... -DOUTPUT=... -DVERSION=... -P write_version_info.cmake
set(_commit "unknown")
set(_dirty "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD
    WORKING_DIRECTORY ${SOURCE_DIR}
    OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _status ERROR_QUIET)
  if(NOT _status EQUAL 0)
    set(_commit "unknown")
  else()
    # Tracked files that differ from the commit (untracked ones do not
    # change the build).
    execute_process(COMMAND ${GIT_EXECUTABLE} diff-index --quiet HEAD --
      WORKING_DIRECTORY ${SOURCE_DIR}
      RESULT_VARIABLE _changed ERROR_QUIET)
    if(NOT _changed EQUAL 0)
      set(_dirty " (with uncommitted changes)")
    endif()
  endif()
endif()

set(_content "// Written by cmake/write_version_info.cmake at build time.
#define SPHEROID_VERSION \"${VERSION}\"
#define SPHEROID_GIT_COMMIT \"${_commit}\"
#define SPHEROID_GIT_STATE \"${_dirty}\"
")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} _old)
else()
  set(_old "")
endif()
if(NOT _old STREQUAL _content)
  file(WRITE ${OUTPUT} "${_content}")
endif()
