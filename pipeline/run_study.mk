# One parameter study: expand -> runs -> fits. Called as
#   make -f pipeline/run_study.mk STUDY=name [OUT=out] [BUILD=build]
# from the repository root (the top-level Makefile's study-NAME does this).
# Runs are independent, so `make -j` runs them in parallel, one core each.

OUT     ?= out
BUILD   ?= build
BEDLOAD := $(BUILD)/engine/bedload
FIT     := $(BUILD)/analysis/bedload-fit
DIR     := $(OUT)/$(STUDY)
# the study file: pipeline/studies/NAME.json unless given (tests use their own)
STUDY_FILE ?= pipeline/studies/$(STUDY).json
# a launcher before each run command, e.g. SUBMIT='srun -n1 -c1 --quiet' (empty: run here)
SUBMIT  ?=
# a progress line after each run when make all counts them (pipeline/progress.sh)
PROGRESS ?= sh pipeline/progress.sh $(OUT)

# a study's own fit options: the matched-stage study is read in the model's own
# reduced units, so its threshold is the bedrock's, as the threshold study measured it
# (make thresholds; doc/model.md)
FIT_FLAGS_matched_stage ?= --theta-c-from $(OUT)/thresholds/thresholds.json

ifeq ($(STUDY),)
$(error STUDY is not set: make -f pipeline/run_study.mk STUDY=name)
endif

all: $(DIR)/fits.json

# a changed FIDELITY (EXPAND_SETS) must re-expand: keep it in a stamp that
# changes only when its text does
$(shell mkdir -p $(DIR) && (echo '$(EXPAND_SETS)' | cmp -s - $(DIR)/.expand-settings || echo '$(EXPAND_SETS)' > $(DIR)/.expand-settings))

# the expansion validates every point before any run starts. It reruns when the
# engine is rebuilt (a preset or a default may have changed) but rewrites a run's
# manifest only when its text changes, so only runs whose resolved manifest
# changed are run again.
$(DIR)/points.mk: $(STUDY_FILE) $(DIR)/.expand-settings $(BEDLOAD)
	$(BEDLOAD) expand $< --out-dir $(DIR) --name $(STUDY) $(EXPAND_SETS)

include $(DIR)/points.mk

# runs are costly: never delete a finished one because a later step failed
.PRECIOUS: $(STUDY_$(STUDY)_SUMMARIES)

$(DIR)/fits.json: $(STUDY_$(STUDY)_SUMMARIES) | $(FIT)
	$(FIT) $(DIR)/runs --out $@ --tables $(DIR)/tables --keep-going $(FIT_FLAGS_$(STUDY))

runs: $(STUDY_$(STUDY)_SUMMARIES)
# expansion only (the Slurm job-array route runs the runs itself: pipeline/slurm/array.sh)
points: $(DIR)/points.mk
.PHONY: all runs points
