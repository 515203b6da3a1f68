# Writes version.hpp with the project version and `git describe`, and
# fingerprints.hpp with the reference scenes' fingerprints
# (reference_data/physics_fingerprints.txt), from which the engine computes
# its physics stamp (engine/setup/physics_stamp.hpp). Rewrites a file only
# when its text changes so that builds stay incremental.
execute_process(COMMAND git -C ${SRC} describe --always --dirty --tags
                OUTPUT_VARIABLE GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0 OR GIT_DESCRIBE STREQUAL "")
  set(GIT_DESCRIBE "unknown")
endif()

function(write_if_changed path text)
  set(old "")
  if(EXISTS ${path})
    file(READ ${path} old)
  endif()
  if(NOT "${old}" STREQUAL "${text}")
    file(WRITE ${path} "${text}")
  endif()
endfunction()

get_filename_component(dir ${OUT} DIRECTORY)
write_if_changed(${OUT} "#pragma once\n#define BEDLOAD_VERSION \"${VERSION}\"\n#define BEDLOAD_GIT_DESCRIBE \"${GIT_DESCRIBE}\"\n")
file(READ ${SRC}/reference_data/physics_fingerprints.txt fingerprints)
write_if_changed(${dir}/fingerprints.hpp
  "#pragma once\n// reference_data/physics_fingerprints.txt (cmake/version.cmake)\ninline constexpr char kStoredFingerprints[] = R\"fp(${fingerprints})fp\";\n")
