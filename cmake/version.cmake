# Writes version.hpp with the project version, `git describe` and the physics
# version: a hash of the engine sources that decide a run's numbers (not the
# front end, the output writers or the study expander). Rewrites the file only
# when the text changes so that builds stay incremental.
execute_process(COMMAND git -C ${SRC} describe --always --dirty --tags
                OUTPUT_VARIABLE GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0 OR GIT_DESCRIBE STREQUAL "")
  set(GIT_DESCRIBE "unknown")
endif()
file(GLOB physics_sources RELATIVE ${SRC} ${SRC}/engine/*.cpp ${SRC}/engine/*.hpp)
list(FILTER physics_sources EXCLUDE REGEX "engine/(main|output_h5|output_xdmf|input_h5|atomic_file|run_identity|series_text|bench_scene|study|checkpoint|isa|kernel_dispatch)\\.")
list(SORT physics_sources)
set(all "")
foreach(f IN LISTS physics_sources)
  file(SHA256 ${SRC}/${f} h)
  string(APPEND all "${f} ${h}\n")
endforeach()
string(SHA256 physics "${all}")
string(SUBSTRING "${physics}" 0 12 physics)
set(text "#pragma once\n#define BEDLOAD_VERSION \"${VERSION}\"\n#define BEDLOAD_GIT_DESCRIBE \"${GIT_DESCRIBE}\"\n// hash of the engine sources that decide a run's numbers (cmake/version.cmake)\n#define BEDLOAD_PHYSICS \"${physics}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
