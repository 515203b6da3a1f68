# CMake generated Testfile for 
# Source directory: /work/main/tests
# Build directory: /work/main/build-exp/tests
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build-exp/tests/test_manifest[1]_include.cmake")
include("/work/main/build-exp/tests/test_contact[1]_include.cmake")
include("/work/main/build-exp/tests/test_fluid[1]_include.cmake")
include("/work/main/build-exp/tests/test_friction_periodic[1]_include.cmake")
include("/work/main/build-exp/tests/test_scene_run[1]_include.cmake")
include("/work/main/build-exp/tests/test_fits[1]_include.cmake")
add_test([=[CLI.UnknownKeyNamesTheKey]=] "sh" "-c" "/work/main/build-exp/engine/bedload validate /work/main/tests/cases/bad_unknown_key.json 2>&1 || echo rc=\$?")
set_tests_properties([=[CLI.UnknownKeyNamesTheKey]=] PROPERTIES  LABELS "unit" PASS_REGULAR_EXPRESSION "unknown key 'flow.shield'" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;25;add_test;/work/main/tests/CMakeLists.txt;28;cli_test;/work/main/tests/CMakeLists.txt;0;")
add_test([=[CLI.UnknownKeyExitsWith2]=] "sh" "-c" "/work/main/build-exp/engine/bedload validate /work/main/tests/cases/bad_unknown_key.json || echo rc=\$?")
set_tests_properties([=[CLI.UnknownKeyExitsWith2]=] PROPERTIES  LABELS "unit" PASS_REGULAR_EXPRESSION "rc=2" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;25;add_test;/work/main/tests/CMakeLists.txt;29;cli_test;/work/main/tests/CMakeLists.txt;0;")
add_test([=[CLI.NegativeRadiusNamesRange]=] "sh" "-c" "/work/main/build-exp/engine/bedload validate /work/main/tests/cases/bad_negative_radius.json 2>&1")
set_tests_properties([=[CLI.NegativeRadiusNamesRange]=] PROPERTIES  LABELS "unit" PASS_REGULAR_EXPRESSION "'pebble.radius' = -0.05: out of range; allowed: a number in \\[0.0001, 1\\]" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;25;add_test;/work/main/tests/CMakeLists.txt;30;cli_test;/work/main/tests/CMakeLists.txt;0;")
add_test([=[CLI.SigmaTooLarge]=] "sh" "-c" "/work/main/build-exp/engine/bedload validate /work/main/tests/cases/bad_sigma_too_large.json 2>&1 || echo rc=\$?")
set_tests_properties([=[CLI.SigmaTooLarge]=] PROPERTIES  LABELS "unit" PASS_REGULAR_EXPRESSION "sediment supply too large for the box.*rc=2" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;25;add_test;/work/main/tests/CMakeLists.txt;31;cli_test;/work/main/tests/CMakeLists.txt;0;")
add_test([=[CLI.NonNumericValue]=] "sh" "-c" "/work/main/build-exp/engine/bedload validate /work/main/tests/cases/bad_non_numeric.json 2>&1")
set_tests_properties([=[CLI.NonNumericValue]=] PROPERTIES  LABELS "unit" PASS_REGULAR_EXPRESSION "'flow.shields' = \"high\": not a number" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;25;add_test;/work/main/tests/CMakeLists.txt;32;cli_test;/work/main/tests/CMakeLists.txt;0;")
add_test([=[CLI.BadJsonSyntax]=] "sh" "-c" "/work/main/build-exp/engine/bedload validate /work/main/tests/cases/bad_syntax.json 2>&1 || echo rc=\$?")
set_tests_properties([=[CLI.BadJsonSyntax]=] PROPERTIES  LABELS "unit" PASS_REGULAR_EXPRESSION "not valid JSON.*rc=2" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;25;add_test;/work/main/tests/CMakeLists.txt;33;cli_test;/work/main/tests/CMakeLists.txt;0;")
add_test([=[CLI.InfoPrintsContactTypes]=] "sh" "-c" "/work/main/build-exp/engine/bedload info /work/main/tests/cases/tiny_run.json | tr '\\n' ' '")
set_tests_properties([=[CLI.InfoPrintsContactTypes]=] PROPERTIES  LABELS "unit" PASS_REGULAR_EXPRESSION "pebble-pebble.*pebble-sphere.*pebble-plane" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;25;add_test;/work/main/tests/CMakeLists.txt;34;cli_test;/work/main/tests/CMakeLists.txt;0;")
add_test([=[CLI.RunWritesH5SummaryAndSeries]=] "sh" "-c" "d=\$(mktemp -d) && /work/main/build-exp/engine/bedload run /work/main/tests/cases/tiny_run.json --out \$d/t.h5 --quiet && h5ls -r \$d/t.h5 | grep -q '/observables/q_s/value' && echo ok-h5 && grep -q '\"Q_s\"' \$d/t.summary.json && echo ok-summary && test -s \$d/t.series.dat && echo ok-series")
set_tests_properties([=[CLI.RunWritesH5SummaryAndSeries]=] PROPERTIES  LABELS "unit" PASS_REGULAR_EXPRESSION "ok-series" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;25;add_test;/work/main/tests/CMakeLists.txt;35;cli_test;/work/main/tests/CMakeLists.txt;0;")
add_test([=[Pipeline.QuickStudyEndToEnd]=] "make" "-C" "/work/main" "--no-print-directory" "quick" "QUICK_OUT=/work/main/build-exp/pipeline-test" "BUILD=/work/main/build-exp")
set_tests_properties([=[Pipeline.QuickStudyEndToEnd]=] PROPERTIES  LABELS "pipeline" TIMEOUT "1200" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;39;add_test;/work/main/tests/CMakeLists.txt;0;")
