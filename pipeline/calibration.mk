# The calibration study (make calibration): the same 14 scenes
# (pipeline/studies/calibration.json) run under each reading of the model
# (pipeline/readings/NAME.sets: one manifest key=value per line, # comments),
# then every reading scored against the paper's findings
# (reference_data/calibration_findings.json) in one table and one figure.
#
#   make calibration                     every reading in pipeline/readings/
#   make calibration READINGS="default per_pair_e03"
#   make cal-NAME                        one reading's runs
#
# Readings run in parallel with make -j like any other runs.

READINGS ?= $(sort $(basename $(notdir $(wildcard pipeline/readings/*.sets))))
CAL_OUT  := $(OUT)/calibration
SCORE    := $(BUILD)/analysis/bedload-score

.PHONY: calibration $(addprefix cal-,$(READINGS))

$(addprefix cal-,$(READINGS)): cal-%: build
	+$(MAKE) --no-print-directory -f pipeline/run_study.mk STUDY=calibration OUT=$(CAL_OUT)/$* BUILD=$(BUILD) \
	  EXPAND_SETS="$(call reading_sets,$*)" runs

calibration: $(addprefix cal-,$(READINGS))
	$(SCORE) --findings reference_data/calibration_findings.json --md $(CAL_OUT)/SCORE.md --dat $(CAL_OUT)/dat \
	  $(foreach r,$(READINGS),$(r)=$(CAL_OUT)/$(r)/calibration/runs)
	@mkdir -p $(OUT)/figures
	$(GNUPLOT) -e "out='$(OUT)'; readings='$(READINGS)'" figures/calibration.gp
	@echo "wrote $(CAL_OUT)/SCORE.md and $(OUT)/figures/calibration.png"
