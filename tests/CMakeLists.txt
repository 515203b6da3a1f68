find_package(GTest REQUIRED)
include(GoogleTest)

function(bedload_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bedload_engine GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE BEDLOAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 30)
endfunction()

# A physics test twice: against the portable engine, and against the engine whose time step is
# the AVX-512 kernel's (its objects first, so the library's portable step is never linked in),
# run where this CPU has AVX-512 and skipped with a message elsewhere. The sanitizer build leaves
# out the slowest scenes there (ASan makes them minutes long; the portable run has them).
function(bedload_physics_test name)
  add_library(${name}_objects OBJECT ${ARGN})
  target_link_libraries(${name}_objects PUBLIC bedload_engine GTest::gtest)
  target_compile_definitions(${name}_objects PRIVATE BEDLOAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_executable(${name} $<TARGET_OBJECTS:${name}_objects>)
  target_link_libraries(${name} PRIVATE bedload_engine GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS physics DISCOVERY_TIMEOUT 30)
  if(TARGET bedload_step_avx512)
    add_executable(${name}_avx512 $<TARGET_OBJECTS:${name}_objects> $<TARGET_OBJECTS:bedload_step_avx512>)
    target_link_libraries(${name}_avx512 PRIVATE bedload_engine GTest::gtest GTest::gtest_main)
    set(filter "")
    if(BEDLOAD_SANITIZE)
      set(filter "--gtest_filter=-*ThickMoving*:*SigmaTen*:*AdaptiveRunStops*:*DenseStaticBed*")
    endif()
    add_test(NAME Avx512.${name} COMMAND sh -c
      "grep -q avx512vl /proc/cpuinfo && grep -q avx512dq /proc/cpuinfo && grep -q avx512bw /proc/cpuinfo || { echo 'no AVX-512 on this CPU: the AVX-512 build of ${name} is skipped'; exit 77; }; exec $<TARGET_FILE:${name}_avx512> ${filter}")
    set_tests_properties(Avx512.${name} PROPERTIES LABELS physics SKIP_RETURN_CODE 77 TIMEOUT 900)
  endif()
endfunction()

bedload_test(test_manifest unit test_manifest.cpp)
bedload_test(test_error_budget unit test_error_budget.cpp)
bedload_physics_test(test_contact test_contact.cpp)
bedload_physics_test(test_fluid test_fluid.cpp)
bedload_physics_test(test_momentum_balance test_momentum_balance.cpp)
bedload_physics_test(test_fluid_models test_fluid_models.cpp)
bedload_physics_test(test_closed_forms test_closed_forms.cpp)
bedload_physics_test(test_flow_physics test_flow_physics.cpp)
bedload_physics_test(test_friction_periodic test_friction_periodic.cpp)
bedload_physics_test(test_scene_run test_scene_run.cpp)
bedload_physics_test(test_neighbors test_neighbors.cpp)
bedload_test(test_simd unit test_simd.cpp)
# the same for the AVX-512 kernel's helpers (the portable build above skips them), where this CPU has
# AVX-512 (the sanitizer build too)
if(TARGET bedload_step_avx512)
  add_executable(test_simd_avx512 test_simd.cpp)
  target_compile_options(test_simd_avx512 PRIVATE -march=x86-64-v4)
  target_link_libraries(test_simd_avx512 PRIVATE bedload_engine GTest::gtest GTest::gtest_main)
  add_test(NAME Simd.Avx512KernelHelpers COMMAND sh -c
    "grep -q avx512vl /proc/cpuinfo && grep -q avx512dq /proc/cpuinfo || { echo 'no AVX-512 here: skipped'; exit 77; }; exec $<TARGET_FILE:test_simd_avx512>")
  set_tests_properties(Simd.Avx512KernelHelpers PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
endif()
bedload_physics_test(test_readings test_readings.cpp)
bedload_physics_test(test_hard_cases test_hard_cases.cpp)
bedload_test(test_reliability reliability test_reliability.cpp)
target_compile_definitions(test_reliability PRIVATE BEDLOAD_EXE="$<TARGET_FILE:bedload>"
                           BEDLOAD_FIT_EXE="$<TARGET_FILE:bedload-fit>")
add_dependencies(test_reliability bedload bedload-fit)
# the kernels this build has (Kernels.EveryKernelGivesTheSameBits expects each the CPU runs)
if(BEDLOAD_KERNELS)
  target_compile_definitions(test_reliability PRIVATE BEDLOAD_BUILT_KERNELS="avx2 avx512")
else()
  target_compile_definitions(test_reliability PRIVATE BEDLOAD_BUILT_KERNELS="")
endif()

add_executable(test_longterm test_longterm.cpp)
target_link_libraries(test_longterm PRIVATE bedload_analysis GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_longterm PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

add_executable(test_fits test_fits.cpp)
target_link_libraries(test_fits PRIVATE bedload_analysis bedload_engine GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_fits PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# the command line: documented errors and exit codes
set(BEDLOAD_EXE $<TARGET_FILE:bedload>)
set(CASES ${CMAKE_CURRENT_SOURCE_DIR}/cases)
function(cli_test name expect_regex)
  add_test(NAME CLI.${name} COMMAND ${ARGN})
  set_tests_properties(CLI.${name} PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "${expect_regex}")
endfunction()
cli_test(UnknownKeyNamesTheKey "unknown key 'flow.shield'.*rc=2" sh -c "$<TARGET_FILE:bedload> validate ${CASES}/bad_unknown_key.json 2>&1\; echo rc=$?")
cli_test(UnknownKeyExitsWith2 "^rc=2" sh -c "$<TARGET_FILE:bedload> validate ${CASES}/bad_unknown_key.json 2> /dev/null\; echo rc=$?")
cli_test(NegativeRadiusNamesRange "'pebble.radius' = -0.05: out of range. allowed: a number in \\[0.0001, 1\\].*rc=2" sh -c "$<TARGET_FILE:bedload> validate ${CASES}/bad_negative_radius.json 2>&1\; echo rc=$?")
cli_test(SigmaTooLarge "sediment supply too large for the box.*rc=2" sh -c "$<TARGET_FILE:bedload> validate ${CASES}/bad_sigma_too_large.json 2>&1\; echo rc=$?")
cli_test(NonNumericValue "'flow.shields' = \"high\": not a number.*rc=2" sh -c "$<TARGET_FILE:bedload> validate ${CASES}/bad_non_numeric.json 2>&1\; echo rc=$?")
cli_test(BadJsonSyntax "not valid JSON.*rc=2" sh -c "$<TARGET_FILE:bedload> validate ${CASES}/bad_syntax.json 2>&1\; echo rc=$?")
cli_test(SkinBelowEdgeMarginIsRefused "neighbors.skin_over_radius = 0.001.* too small for time.dt.*rc=2" sh -c "$<TARGET_FILE:bedload> validate ${CASES}/tiny_run.json --set neighbors.skin_over_radius=0.001 --set time.dt=2e-5 2>&1\; echo rc=$?")
cli_test(BenchTileOutOfRange "--tile must be in \\[1, 100\\], got 0.*rc=2" sh -c "$<TARGET_FILE:bedload> bench ${CASES}/tiny_run.json --tile 0 2>&1\; echo rc=$?")
cli_test(InfoPrintsContactTypes "pebble-pebble.*pebble-sphere.*pebble-plane.*rc=0" sh -c "out=$($<TARGET_FILE:bedload> info ${CASES}/tiny_run.json)\; rc=$?\; echo \"$out\" | tr '\\n' ' '\; echo rc=$rc")
cli_test(RunWritesH5SummaryAndSeries "ok-series" sh -c
  "d=$(mktemp -d) && $<TARGET_FILE:bedload> run ${CASES}/tiny_run.json --out $d/t.h5 --quiet && h5ls -r $d/t.h5 | grep -q '/observables/q_s/value' && echo ok-h5 && grep -q '\"Q_s\"' $d/t.summary.json && echo ok-summary && test -s $d/t.series.dat && echo ok-series")

# the whole chain on the quick study (runs, fits, figures, report; its one-trajectory
# baselines are printed as a change detector, not enforced); from scratch every time
# (runs depend on their manifests, not on the engine)
add_test(NAME Pipeline.QuickStudyEndToEnd
         COMMAND sh -c "rm -rf ${CMAKE_BINARY_DIR}/pipeline-test && make -C ${CMAKE_SOURCE_DIR} --no-print-directory quick QUICK_STRICT=1 QUICK_OUT=${CMAKE_BINARY_DIR}/pipeline-test BUILD=${CMAKE_BINARY_DIR}")
set_tests_properties(Pipeline.QuickStudyEndToEnd PROPERTIES LABELS pipeline TIMEOUT 1200)

# the physics guard: a 5-seed ensemble of the quick scenes against its baseline (Welch, Bonferroni)
add_test(NAME Pipeline.SeedEnsembleGuard
         COMMAND sh -c "rm -rf ${CMAKE_BINARY_DIR}/ensemble-test && make -C ${CMAKE_SOURCE_DIR} --no-print-directory ensemble-check ENSEMBLE_OUT=${CMAKE_BINARY_DIR}/ensemble-test BUILD=${CMAKE_BINARY_DIR}")
set_tests_properties(Pipeline.SeedEnsembleGuard PROPERTIES LABELS pipeline TIMEOUT 1200)
# the guard has teeth: the restitution (0.1 -> 0.3) and Theta (+10 %, flow.stress_scale) moved
# on purpose through --set must each fail it; writes which quantities caught them
# (tests/guard_catches_changes.sh; make guard-demo adds the drag +10 % and the friction
# 0.6 -> 0.5, which these scenes do not see: doc/tests.md)
add_test(NAME Pipeline.GuardCatchesPhysicsChanges
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/guard_catches_changes.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/guard-changes 2 contact.restitution=0.3
                 flow.stress_scale=1.1)
set_tests_properties(Pipeline.GuardCatchesPhysicsChanges PROPERTIES LABELS pipeline TIMEOUT 1800)
# one stamp: the guard's baseline was made by the engine's physics (make regen-ensemble otherwise)
add_test(NAME Fits.EnsembleBaselineCarriesTheEnginesPhysics COMMAND sh -c
  "stamp=$($<TARGET_FILE:bedload> --version | sed -E 's/.*physics ([0-9a-f]+).*/\\1/'); grep -q \"\\\"engine_physics\\\": \\\"$stamp\\\"\" ${CMAKE_SOURCE_DIR}/reference_data/baselines/ensemble.json && echo \"baseline of physics $stamp\" || { echo \"reference_data/baselines/ensemble.json is not of the engine's physics $stamp: make regen-ensemble\"; exit 1; }")
set_tests_properties(Fits.EnsembleBaselineCarriesTheEnginesPhysics PROPERTIES LABELS unit)
# doc/tests.md's counts of what the guard holds are generated from the baseline
add_test(NAME Docs.GuardCountsFromTheBaseline COMMAND sh -c
  "t=$(mktemp) && cp ${CMAKE_SOURCE_DIR}/doc/tests.md $t && $<TARGET_FILE:bedload-ensemble> power ${CMAKE_SOURCE_DIR}/reference_data/baselines/ensemble.json --splice $t && diff -u ${CMAKE_SOURCE_DIR}/doc/tests.md $t; rc=$?; rm -f $t; [ $rc = 0 ] || echo 'doc/tests.md differs from the baseline: make regen-ensemble writes it'; exit $rc")
set_tests_properties(Docs.GuardCountsFromTheBaseline PROPERTIES LABELS unit)

# Fuzzing the manifest reader and the study expander (tests/fuzz/README.md).
# Any compiler: the corpus replayed through the fuzz target. With clang and
# BEDLOAD_FUZZ=ON (make test-sanitize does this): the libFuzzer binary too.
add_executable(fuzz_replay fuzz/fuzz_manifest.cpp fuzz/replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE bedload_engine)
add_test(NAME Fuzz.CorpusReplay COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
set_tests_properties(Fuzz.CorpusReplay PROPERTIES LABELS unit)
if(BEDLOAD_FUZZ)
  add_executable(fuzz_manifest fuzz/fuzz_manifest.cpp)
  target_compile_options(fuzz_manifest PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_manifest PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_manifest PRIVATE bedload_engine)
  set(FUZZ_SECONDS 20 CACHE STRING "seconds of fuzzing in the Fuzz.Run test")
  add_test(NAME Fuzz.Run COMMAND sh -c
    "d=$(mktemp -d) && mkdir $d/new && cd $d && $<TARGET_FILE:fuzz_manifest> -max_total_time=${FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 -dict=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/manifest.dict new ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus > log 2>&1; rc=$?; tail -30 log; ls crash-* leak-* timeout-* oom-* 2>/dev/null; cd / && rm -rf $d; exit $rc")
  set_tests_properties(Fuzz.Run PROPERTIES LABELS fuzz TIMEOUT 300)
endif()

# an interrupted sweep resumes and equals an uninterrupted one; mixed physics is refused
add_test(NAME Pipeline.InterruptedSweepResumes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_resume.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(Pipeline.InterruptedSweepResumes PROPERTIES LABELS reliability TIMEOUT 600)

# the pipeline on a single-node Slurm cluster (make test-slurm; needs root and Debian's slurm packages)
add_test(NAME Slurm.QuickStudyLocalSrunAndJobArray
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(Slurm.QuickStudyLocalSrunAndJobArray PROPERTIES LABELS slurm TIMEOUT 900
                     SKIP_RETURN_CODE 77)

# the full report's fits from the recorded summaries of make all (reference_data/summaries)
add_test(NAME Fits.FullReportRegression
         COMMAND make -C ${CMAKE_SOURCE_DIR} --no-print-directory fit-regression BUILD=${CMAKE_BINARY_DIR})
set_tests_properties(Fits.FullReportRegression PROPERTIES LABELS unit TIMEOUT 300)

# pipeline/README.md's recipe for a new study, followed with a toy study (tests/new_study_recipe.sh)
add_test(NAME Pipeline.NewStudyRecipe
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/new_study_recipe.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(Pipeline.NewStudyRecipe PROPERTIES LABELS pipeline TIMEOUT 300)

# the report and every figure from the recorded campaign, no simulation (make report-recorded)
add_test(NAME Pipeline.ReportFromTheRecords
         COMMAND make -C ${CMAKE_SOURCE_DIR} --no-print-directory report-recorded BUILD=${CMAKE_BINARY_DIR}
                 RECORDED_OUT=${CMAKE_BINARY_DIR}/recorded)
set_tests_properties(Pipeline.ReportFromTheRecords PROPERTIES LABELS pipeline TIMEOUT 300
                     FIXTURES_SETUP recorded_report)
add_test(NAME Browser.RecordedReportOpensWithTheVerdict
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_report.mjs ${CMAKE_BINARY_DIR}/recorded/report.html
                 ${CMAKE_BINARY_DIR}/recorded/report-screenshot.png --verdict-first)
set_tests_properties(Browser.RecordedReportOpensWithTheVerdict PROPERTIES LABELS browser FIXTURES_REQUIRED recorded_report
                     ENVIRONMENT "NODE_PATH=${CMAKE_CURRENT_SOURCE_DIR}/browser/node_modules")

# the quick report's HTML page in a real headless browser (make test-browser: Debian's
# chromium, playwright-core from npm): it loads, every image decodes, no console error
set_tests_properties(Pipeline.QuickStudyEndToEnd PROPERTIES FIXTURES_SETUP quick_report)
add_test(NAME Browser.QuickReportPageLoadsWithEveryImage
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_report.mjs ${CMAKE_BINARY_DIR}/pipeline-test/report.html
                 ${CMAKE_BINARY_DIR}/pipeline-test/report-screenshot.png)
set_tests_properties(Browser.QuickReportPageLoadsWithEveryImage PROPERTIES LABELS browser FIXTURES_REQUIRED quick_report
                     ENVIRONMENT "NODE_PATH=${CMAKE_CURRENT_SOURCE_DIR}/browser/node_modules")
# ... and the check can fail: a truncated image and a console error are caught
# (the exit code printed only when it is not 0: a ';' would split CTest's command)
add_test(NAME Browser.BrokenPageIsRefused COMMAND sh -c
  "node ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_report.mjs ${CMAKE_CURRENT_SOURCE_DIR}/browser/broken.html || echo rc=$?")
set_tests_properties(Browser.BrokenPageIsRefused PROPERTIES LABELS browser
                     PASS_REGULAR_EXPRESSION "console error: an error on purpose.*image truncated does not decode.*rc=1"
                     ENVIRONMENT "NODE_PATH=${CMAKE_CURRENT_SOURCE_DIR}/browser/node_modules")

# the progress line counts the runs of the studies its make plans (tests/progress_count.sh)
add_test(NAME Pipeline.ProgressCountsThePlannedStudiesOnly COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/progress_count.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(Pipeline.ProgressCountsThePlannedStudiesOnly PROPERTIES LABELS unit)
# the Makefile's order on a machine without the packages (shimmed apt-get, cmake, ctest):
# nothing configures before the install ends, goals given together run one after another
add_test(NAME Make.OrderOnAMachineWithoutThePackages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_order.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(Make.OrderOnAMachineWithoutThePackages PROPERTIES LABELS pipeline TIMEOUT 300)

# the recorded summaries (reference_data/summaries) were made by the engine in the tree: every
# one carries its physics stamp (re-record after a physics change: make all, make record-summaries)
add_test(NAME Fits.RecordedSummariesCarryTheEnginesPhysics COMMAND sh -c
  "stamp=$($<TARGET_FILE:bedload> --version | sed -E 's/.*physics ([0-9a-f]+).*/\\1/'); n=0; bad=0; for f in $(find ${CMAKE_SOURCE_DIR}/reference_data/summaries -name '*.summary.json'); do n=$((n+1)); grep -q \"\\\"physics\\\": \\\"$stamp\\\"\" $f || bad=$((bad+1)); done; echo \"$n recorded summaries, $bad not of physics $stamp\"; [ $n -gt 0 ] && [ $bad -eq 0 ]")
set_tests_properties(Fits.RecordedSummariesCarryTheEnginesPhysics PROPERTIES LABELS unit)
# make bench's roofline table: each ceiling is the counted work over its rate (tests/roofline_arithmetic.sh)
add_test(NAME Bench.RooflineArithmetic COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/roofline_arithmetic.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(Bench.RooflineArithmetic PROPERTIES LABELS unit)
# the includes follow the floors of engine/README.md and analysis/README.md (exit code 1 on one that runs back up)
add_test(NAME Engine.IncludesFollowTheFloors COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/include_floors.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(Engine.IncludesFollowTheFloors PROPERTIES LABELS unit)
# C++ within 100 columns, every figure script opening with what it draws (exit code 1 otherwise)
add_test(NAME Docs.FormatHolds COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(Docs.FormatHolds PROPERTIES LABELS unit)
# the project speaks of itself, not of how it was made (tests/project_voice.sh)
# one truth for times: README.md's and doc/tests.md's suite times are doc/speed.md's newest CI row
add_test(NAME Docs.TimesAreTheMeasuredOnes COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docs_times.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(Docs.TimesAreTheMeasuredOnes PROPERTIES LABELS unit)
add_test(NAME Docs.SpeaksOfItself COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/project_voice.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(Docs.SpeaksOfItself PROPERTIES LABELS unit)

# What a user reads, each layer against an independent computation (doc/tests.md, "Every layer"):
# the HDF5 file and its XDMF of a run whose every state is known
bedload_test(test_output_contents reliability test_output_contents.cpp)
target_compile_definitions(test_output_contents PRIVATE BEDLOAD_EXE="$<TARGET_FILE:bedload>")
add_dependencies(test_output_contents bedload)
# the summaries' fields in scenes where each is known
bedload_test(test_summary_fields physics test_summary_fields.cpp)
# the points each fit takes, law by law, against a hand-made record
add_executable(test_fit_inputs test_fit_inputs.cpp)
target_link_libraries(test_fit_inputs PRIVATE bedload_analysis bedload_engine GTest::gtest GTest::gtest_main)
target_compile_definitions(test_fit_inputs PRIVATE BEDLOAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_fit_inputs PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
# the bands' verdicts and the report's first screen, table-driven
add_executable(test_verdict test_verdict.cpp)
target_link_libraries(test_verdict PRIVATE bedload_analysis bedload_engine GTest::gtest GTest::gtest_main)
target_compile_definitions(test_verdict PRIVATE BEDLOAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_verdict PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
# the report's first screen from the record: README.md's block is what bedload-check computes from
# the recorded campaign, and a copy of the record with one summary changed gives another screen
add_test(NAME Docs.ReadmeVerdictIsTheRecordsFirstScreen
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/first_screen.sh readme ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/recorded)
set_tests_properties(Docs.ReadmeVerdictIsTheRecordsFirstScreen PROPERTIES LABELS pipeline
                     FIXTURES_REQUIRED recorded_report)
add_test(NAME Pipeline.FirstScreenFollowsTheRecord
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/first_screen.sh changed ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/recorded)
set_tests_properties(Pipeline.FirstScreenFollowsTheRecord PROPERTIES LABELS pipeline
                     FIXTURES_REQUIRED recorded_report)
# doc/model.md's blocks that the recorded report computes: the findings at the paper's transport
# stage and the momentum bound; and every recorded run within that bound
add_test(NAME Docs.StageTableIsTheRecords
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/generated_tables.sh stage ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME Docs.MomentumBoundIsTheRecords
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/generated_tables.sh bound ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(Docs.StageTableIsTheRecords Docs.MomentumBoundIsTheRecords PROPERTIES
                     LABELS pipeline FIXTURES_REQUIRED recorded_report)
add_test(NAME Pipeline.MakeAllCountsTheRunsItPlans
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/progress_plan.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(Pipeline.MakeAllCountsTheRunsItPlans PROPERTIES LABELS pipeline RUN_SERIAL TRUE)
add_test(NAME Physics.RecordedRunsLieWithinTheMomentumBound
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/momentum_bound.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(Physics.RecordedRunsLieWithinTheMomentumBound PROPERTIES LABELS physics)
# the figures' data tables against the summaries and fits they come from (tests/test_fit_inputs.cpp)
add_test(NAME FigureTables.MatchTheirSources COMMAND test_fit_inputs --gtest_filter=FigureTables.*)
set_tests_properties(FigureTables.MatchTheirSources PROPERTIES LABELS pipeline FIXTURES_REQUIRED recorded_report
                     ENVIRONMENT "BEDLOAD_RECORDED=${CMAKE_BINARY_DIR}/recorded"
                     FAIL_REGULAR_EXPRESSION "Running 0 tests")
# the law table: every law has a fit and a rule; a toy law is one entry the chain fits
add_executable(test_law_table test_law_table.cpp)
target_link_libraries(test_law_table PRIVATE bedload_analysis GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_law_table PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
# a law's name is written once, in the law table (tests/law_names_once.sh)
add_test(NAME Fits.LawNamesAreWrittenOnce COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/law_names_once.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(Fits.LawNamesAreWrittenOnce PROPERTIES LABELS unit)
# the window series table: a toy observable from one entry reaches every output (and the reader)
bedload_test(test_window_series unit test_window_series.cpp)
target_link_libraries(test_window_series PRIVATE bedload_analysis)
# no function in analysis/ longer than 120 lines (tests/function_length.py)
add_test(NAME Docs.NoAnalysisFunctionOver120Lines COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/function_length.py 120 ${CMAKE_SOURCE_DIR}/analysis)
set_tests_properties(Docs.NoAnalysisFunctionOver120Lines PROPERTIES LABELS unit)

# the time step's bias table on hand-made pairs (analysis/lib/time_step_bias.cpp)
add_executable(test_bias_table test_bias_table.cpp)
target_link_libraries(test_bias_table PRIVATE bedload_analysis GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_bias_table PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
# the docs' tables computed from recorded summaries are today's computation of them
add_test(NAME Docs.TimeStepBiasTableIsTheRecords
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/generated_tables.sh bias ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME Docs.ThresholdTableIsTheRecords
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/generated_tables.sh thresholds ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME Docs.ErrorModelIsTheRecords
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/generated_tables.sh model ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME Docs.SeedScatterIsTheRecords
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/generated_tables.sh scatter ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME Docs.EstimatorTwinsAreTheRecords
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/generated_tables.sh twins ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(Docs.TimeStepBiasTableIsTheRecords Docs.ThresholdTableIsTheRecords
                     Docs.ErrorModelIsTheRecords Docs.SeedScatterIsTheRecords
                     Docs.EstimatorTwinsAreTheRecords PROPERTIES LABELS unit)

# the threshold study's table on hand-made runs of known thresholds (analysis/lib/threshold_study.cpp)
add_executable(test_threshold_study test_threshold_study.cpp)
target_link_libraries(test_threshold_study PRIVATE bedload_analysis GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_threshold_study PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# the paper's items moved to its transport stage (analysis/lib/matched_stage.cpp)
add_executable(test_matched_stage test_matched_stage.cpp)
target_link_libraries(test_matched_stage PRIVATE bedload_analysis GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_matched_stage PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# the momentum bound on hand-made runs (analysis/lib/momentum_bound.cpp)
add_executable(test_momentum_bound test_momentum_bound.cpp)
target_link_libraries(test_momentum_bound PRIVATE bedload_analysis bedload_engine GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_momentum_bound PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# claimed errors against the seeds' scatter on hand-made runs (analysis/lib/seed_scatter.cpp)
add_executable(test_seed_scatter test_seed_scatter.cpp)
target_link_libraries(test_seed_scatter PRIVATE bedload_analysis GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_seed_scatter PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
