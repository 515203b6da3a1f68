# Writes version.hpp with the project version and `git describe`; rewrites it
# only when the text changes so that builds stay incremental.
execute_process(COMMAND git -C ${SRC} describe --always --dirty --tags
                OUTPUT_VARIABLE GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0 OR GIT_DESCRIBE STREQUAL "")
  set(GIT_DESCRIBE "unknown")
endif()
set(text "#pragma once\n#define BEDLOAD_VERSION \"${VERSION}\"\n#define BEDLOAD_GIT_DESCRIBE \"${GIT_DESCRIBE}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
