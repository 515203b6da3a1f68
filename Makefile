# Entry point for users. `make all` reproduces the results, `make test` runs
# the everyday test suite; both install missing Debian packages first (as root)
# and print every command they run.
#
# Two levels. The dispatcher (this file read with BEDLOAD_MAKE_INNER unset)
# runs the goals given on the command line one after another, each in a make
# of its own that uses every core (or the -j given): `make clean all` cleans,
# then builds; `make test test-browser` never writes one folder from two jobs.
# Inside a goal, independent runs go in parallel.

BUILD    ?= build
JOBS     ?= $(shell nproc 2>/dev/null || echo 2)

ifeq ($(BEDLOAD_MAKE_INNER),)

.NOTPARALLEL:
GOALS := $(if $(MAKECMDGOALS),$(MAKECMDGOALS),help)
.PHONY: $(GOALS)
# a -j given on the command line is in MAKEFLAGS (and its job server reaches the
# inner make); otherwise every core
$(GOALS):
	@+case " $$MAKEFLAGS " in *" -j"*) jobs= ;; *) jobs=-j$(JOBS) ;; esac; \
	$(MAKE) --no-print-directory -f $(firstword $(MAKEFILE_LIST)) BEDLOAD_MAKE_INNER=1 $$jobs $@

else

BEDLOAD  := $(BUILD)/engine/bedload
FIT      := $(BUILD)/analysis/bedload-fit
CHECK    := $(BUILD)/analysis/bedload-check
BASELINE := $(BUILD)/analysis/bedload-baseline

# Debian 12 packages the build, the tests and the pipeline need
PACKAGES := cmake g++ make libeigen3-dev libhdf5-dev hdf5-tools nlohmann-json3-dev \
            libgsl-dev gnuplot-nox libgtest-dev python3
BENCH_PACKAGES := libbenchmark-dev
# the sanitizer and fuzzing build of make test: clang with its ASan/UBSan and libFuzzer runtimes
SANITIZE_PACKAGES := clang libclang-rt-14-dev
SLURM_PACKAGES := slurm-wlm slurmctld slurmd munge slurm-client bc
BROWSER_PACKAGES := chromium
ASAN_BUILD ?= build-asan
FUZZ_SECONDS ?= 20
BENCH_STEPS ?= 20000
BENCH_PASSES ?= 5
# a reading of the model for the whole pipeline (make all READING=NAME, pipeline/readings/NAME.sets)
# writes a tree of its own
READING ?=
OUT ?= $(if $(READING),out/readings/$(READING),out)

.PHONY: planted-bugs all test test-all test-sanitize test-slurm test-browser build deps bench deps-bench clean regen-determinism regen-baselines keys-table help

help:
	@echo "make all           build, then the whole pipeline (runs -> fits -> figures -> REPORT.md)"
	@echo "make test          build and run the everyday CTest suite (physics, reliability, pipeline)"
	@echo "make test-sanitize the same code under clang ASan+UBSan, the fuzz corpus and FUZZ_SECONDS of fuzzing"
	@echo "make test-all      what CI runs: test, test-sanitize, test-slurm, test-browser"
	@echo "make test-browser  the quick report page in headless Chromium"
	@echo "make test-slurm    the pipeline through a single-node Slurm cluster on localhost (root)"
	@echo "make bench         speed benchmarks: stages, whole steps and the LAMMPS peer (installs both)"
	@echo "make quick         the pipeline's quick study only (minutes)"
	@echo "make calibration   score the readings of the model against the paper's findings"
	@echo "make thresholds    the threshold of motion, from rest and moving, against run length"
	@echo "make momentum-bound  what a flow forced by stress can carry, and the findings beyond it"
	@echo "make report-recorded  the report from the recorded campaign, no simulation (minutes)"
	@echo "make keys-table    regenerate the key tables of the docs from the engine's key table"
	@echo "make planted-bugs  plant bugs in every layer, one at a time in a scratch copy: which tests catch each"
	@echo "goals given together run one after another; each uses every core unless -j is given"

# Install what is missing: as root with apt-get, otherwise say what to run.
define ensure_packages
	@missing=""; for p in $(1); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "+ apt-get update && apt-get install -y --no-install-recommends$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	  else \
	    echo "missing Debian packages:$$missing"; \
	    echo "run: sudo apt-get install -y --no-install-recommends$$missing"; exit 1; \
	  fi; \
	fi
endef

deps:
	$(call ensure_packages,$(PACKAGES))

deps-bench:
	$(call ensure_packages,$(PACKAGES) $(BENCH_PACKAGES))

# cmake configures only once the packages are in (order-only: deps is phony)
$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: $(BUILD)/CMakeCache.txt | deps
	cmake --build $(BUILD) -j $(JOBS)

# the everyday suite: every label but the sanitizer build's, Slurm and the browser
# (ctest without this make's flags: a test that runs make starts afresh, as a user would)
CTEST := env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL -u BEDLOAD_MAKE_INNER ctest --output-on-failure
test: build
	cd $(BUILD) && $(CTEST) -j $(JOBS) -LE 'slurm|browser'

# everything CI runs, one after another
test-all: test
	+$(MAKE) --no-print-directory test-sanitize
	+$(MAKE) --no-print-directory test-slurm
	+$(MAKE) --no-print-directory test-browser

# The pipeline through Slurm on a single-node cluster started on localhost
# (pipeline/slurm/cluster.sh; needs root): local, SUBMIT=srun and job-array runs
# of the quick study, bit-identical summaries.
test-slurm: build
	$(call ensure_packages,$(SLURM_PACKAGES))
	cd $(BUILD) && $(CTEST) -L slurm

# The report page in a real headless browser (Debian's chromium, playwright-core
# from npm into tests/browser/node_modules).
test-browser: build
	$(call ensure_packages,$(BROWSER_PACKAGES))
	@command -v npm > /dev/null || { echo "npm is needed (apt-get install nodejs npm)"; exit 1; }
	cd tests/browser && npm install --no-audit --no-fund --loglevel=error
	cd $(BUILD) && $(CTEST) -L browser $(if $(wildcard $(BUILD)/pipeline-test/report.html),-FS quick_report)

# The same code built by clang with AddressSanitizer and UndefinedBehaviorSanitizer
# (any report fails the test): the unit and physics tests once, the
# fuzz corpus replayed, and FUZZ_SECONDS of fresh fuzzing (tests/fuzz/README.md).
test-sanitize:
	$(call ensure_packages,$(PACKAGES) $(SANITIZE_PACKAGES))
	CC=clang CXX=clang++ cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DBEDLOAD_SANITIZE=ON -DBEDLOAD_FUZZ=ON -DFUZZ_SECONDS=$(FUZZ_SECONDS)
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && $(CTEST) -j $(JOBS) -L 'unit|physics|fuzz'

# does the suite have teeth: planted bugs in every layer, one at a time, on a scratch copy (a build
# and a suite run per bug; not in CI); the table goes to out/planted_bugs.md (doc/tests.md shows it)
planted-bugs: deps
	@mkdir -p $(OUT)
	bash tests/planted_bugs.sh $(CURDIR) $(OUT)/planted_bugs.md

# the reference scenes' fingerprints, after an intended change of the physics (the engine's
# physics stamp follows them): review the diff, commit, then re-record (make all, make record-summaries)
regen-determinism: build
	$(BEDLOAD) fingerprints > reference_data/physics_fingerprints.txt.tmp
	mv reference_data/physics_fingerprints.txt.tmp reference_data/physics_fingerprints.txt
	@git --no-pager diff --stat -- reference_data/physics_fingerprints.txt 2> /dev/null || true
	@echo "fingerprints written; rebuild for the new physics stamp (review and commit)"

# Speed: Google Benchmark stages, then both engines on the same settled scenes.
# Installs Google Benchmark and LAMMPS on demand (never in make test).
BENCH_BUILD ?= build-bench
# the stages and the core's limits on one core, the last (as bench/run_bench.sh)
BENCH_PIN ?= $(shell command -v taskset > /dev/null && echo taskset -c $$(( $$(nproc) - 1 )))
bench: deps-bench
	$(call ensure_packages,lammps time)
	cmake -S . -B $(BENCH_BUILD) -DCMAKE_BUILD_TYPE=Release -DBEDLOAD_BUILD_BENCH=ON -DBEDLOAD_BUILD_TESTS=OFF -DBEDLOAD_NATIVE=ON
	cmake --build $(BENCH_BUILD) -j $(JOBS)
	@mkdir -p $(OUT)/bench
	$(BENCH_PIN) $(BENCH_BUILD)/bench/bench_stages --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
	  --benchmark_report_aggregates_only=true --benchmark_out=$(OUT)/bench/stages.json --benchmark_out_format=json $(BENCH_FLAGS)
	python3 bench/roofline.py $(OUT)/bench/stages.json $(OUT)/bench
	bench/run_bench.sh $(BENCH_BUILD) $(OUT)/bench $(BENCH_STEPS) $(BENCH_PASSES)
	bench/run_scaling.sh $(BENCH_BUILD) $(OUT)/bench
	bench/run_options.sh $(BENCH_BUILD) $(OUT)/bench 5000 $(or $(BENCH_PASSES),3)
	@command -v gnuplot > /dev/null && gnuplot -e 'out="$(OUT)"' figures/bench_scaling.gp && echo "figure: $(OUT)/figures/bench_scaling.png" || true

# the one key table (engine/setup/manifest.cpp) into doc/manifest.md and the fuzz
# dictionary; a test fails while either differs
keys-table: build
	$(BEDLOAD) keys --splice doc/manifest.md
	$(BEDLOAD) keys --fuzz-dict > tests/fuzz/manifest.dict.tmp
	mv tests/fuzz/manifest.dict.tmp tests/fuzz/manifest.dict

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(BENCH_BUILD) $(OUT)

include pipeline/pipeline.mk

endif
