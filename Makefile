# Entry point for users. `make all` reproduces the results, `make test` runs
# the test suite; both install missing Debian packages first (as root) and
# print every command they run.

BUILD    ?= build
JOBS     ?= $(shell nproc 2>/dev/null || echo 2)
# every core by default: independent runs go in parallel unless -j was given
ifeq ($(filter -j% j%,$(MAKEFLAGS)),)
MAKEFLAGS += -j$(JOBS)
endif
BEDLOAD  := $(BUILD)/engine/bedload
FIT      := $(BUILD)/analysis/bedload-fit
CHECK    := $(BUILD)/analysis/bedload-check
BASELINE := $(BUILD)/analysis/bedload-baseline

# Debian 12 packages the build, the tests and the pipeline need
PACKAGES := cmake g++ make libeigen3-dev libhdf5-dev hdf5-tools nlohmann-json3-dev \
            libgsl-dev gnuplot-nox libgtest-dev
BENCH_PACKAGES := libbenchmark-dev
# the sanitizer and fuzzing build of make test: clang with its ASan/UBSan and libFuzzer runtimes
SANITIZE_PACKAGES := clang libclang-rt-14-dev
SLURM_PACKAGES := slurm-wlm slurmctld slurmd munge slurm-client bc
BROWSER_PACKAGES := chromium
SANITIZE ?= 1
ASAN_BUILD ?= build-asan
FUZZ_SECONDS ?= 20
BENCH_STEPS ?= 20000
BENCH_PASSES ?= 5
OUT ?= out

.PHONY: all test test-sanitize test-slurm test-browser build deps bench deps-bench clean regen-determinism regen-baselines keys-table help

help:
	@echo "make all    - build, then run the whole pipeline (runs -> fits -> figures -> REPORT.md)"
	@echo "make test   - build and run the CTest suite, then the sanitizer build (ASan+UBSan, fuzzing; SANITIZE=0 skips it)"
	@echo "make test-browser - the quick report page in headless Chromium"
	@echo "make test-slurm - the pipeline through a single-node Slurm cluster on localhost (root)"
	@echo "make bench  - speed benchmarks (installs Google Benchmark; LAMMPS peer: make bench-peer)"
	@echo "make quick  - the pipeline's quick study only (minutes)"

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

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE 'slurm|browser' 
ifneq ($(SANITIZE),0)
	+$(MAKE) --no-print-directory test-sanitize
endif

# The pipeline through Slurm on a single-node cluster started on localhost
# (pipeline/slurm/cluster.sh; needs root): local, SUBMIT=srun and job-array runs
# of the quick study, bit-identical summaries.
test-slurm: build
	$(call ensure_packages,$(SLURM_PACKAGES))
	cd $(BUILD) && ctest --output-on-failure -L slurm

# The report page in a real headless browser (Debian's chromium, playwright-core
# from npm into tests/browser/node_modules).
test-browser: build
	$(call ensure_packages,$(BROWSER_PACKAGES))
	@command -v npm > /dev/null || { echo "npm is needed (apt-get install nodejs npm)"; exit 1; }
	cd tests/browser && npm install --no-audit --no-fund --loglevel=error
	cd $(BUILD) && ctest --output-on-failure -L browser $(if $(wildcard $(BUILD)/pipeline-test/report.html),-FS quick_report)

# The same code built by clang with AddressSanitizer and UndefinedBehaviorSanitizer
# (any report fails the test): the unit and physics tests once, the
# fuzz corpus replayed, and FUZZ_SECONDS of fresh fuzzing (tests/fuzz/README.md).
test-sanitize:
	$(call ensure_packages,$(PACKAGES) $(SANITIZE_PACKAGES))
	CC=clang CXX=clang++ cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DBEDLOAD_SANITIZE=ON -DBEDLOAD_FUZZ=ON -DFUZZ_SECONDS=$(FUZZ_SECONDS)
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && ctest --output-on-failure -j $(JOBS) -L 'unit|physics|fuzz'

regen-determinism: build
	BEDLOAD_WRITE_FINGERPRINT=$(CURDIR)/tests/reference/determinism.txt \
	  $(BUILD)/tests/test_scene_run --gtest_filter='Determinism.*' || true
	@echo "new fingerprint: $$(cat tests/reference/determinism.txt) (review and commit)"

# Speed: Google Benchmark stages, then both engines on the same settled scenes.
# Installs Google Benchmark and LAMMPS on demand (never in make test).
BENCH_BUILD ?= build-bench
bench: deps-bench
	$(call ensure_packages,lammps time)
	cmake -S . -B $(BENCH_BUILD) -DCMAKE_BUILD_TYPE=Release -DBEDLOAD_BUILD_BENCH=ON -DBEDLOAD_BUILD_TESTS=OFF
	cmake --build $(BENCH_BUILD) -j $(JOBS)
	@mkdir -p $(OUT)/bench
	$(BENCH_BUILD)/bench/bench_stages --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
	  --benchmark_out=$(OUT)/bench/stages.json --benchmark_out_format=json $(BENCH_FLAGS)
	bench/run_bench.sh $(BENCH_BUILD) $(OUT)/bench $(BENCH_STEPS) $(BENCH_PASSES)
	bench/run_scaling.sh $(BENCH_BUILD) $(OUT)/bench
	@command -v gnuplot > /dev/null && gnuplot -e 'out="$(OUT)"' figures/bench_scaling.gp && echo "figure: $(OUT)/figures/bench_scaling.png" || true

keys-table: build
	@python3 -c 'import re,subprocess,sys; t=open("doc/manifest.md").read(); k=subprocess.check_output(["$(BEDLOAD)","keys","--markdown"]).decode(); a="<!-- keys:begin -->\n"; b="<!-- keys:end -->"; i=t.index(a)+len(a); j=t.index(b); open("doc/manifest.md","w").write(t[:i]+k+t[j:])'
	@echo "doc/manifest.md key table regenerated"

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) out

include pipeline/pipeline.mk
