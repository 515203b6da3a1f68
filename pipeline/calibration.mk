# The calibration study (make calibration): the same 14 scenes
# (pipeline/studies/calibration.json) run under each reading of the model
# (pipeline/readings/NAME.sets: one manifest key=value per line, # comments),
# then every reading scored against the paper's findings
# (reference_data/calibration_findings.json) in one table and one figure.
#
#   make calibration                     every reading in pipeline/readings/
#   make calibration READINGS="default per_pair_e03"
#   make cal-NAME                        one reading's runs
#   make fidelity                        the fidelity readings (FIDELITY_READINGS), each on the
#                                        calibration and the fidelity studies
#                                        (pipeline/studies/fidelity*.json): the score table and
#                                        FIDELITY.md (doc/model.md, "Fidelity beyond the text")
#
# Readings run in parallel with make -j like any other runs.

READINGS ?= $(sort $(basename $(notdir $(wildcard pipeline/readings/*.sets))))
CAL_OUT  := $(OUT)/calibration
SCORE    := $(BUILD)/analysis/bedload-score

.PHONY: calibration fidelity $(addprefix cal-,$(READINGS)) $(addprefix fid-,$(READINGS))

$(addprefix cal-,$(READINGS)): cal-%: build
	+$(MAKE) --no-print-directory -f pipeline/run_study.mk STUDY=calibration OUT=$(CAL_OUT)/$* BUILD=$(BUILD) \
	  EXPAND_SETS="$(call reading_sets,$*)" runs

$(addprefix fid-,$(READINGS)): fid-%: build
	+$(MAKE) --no-print-directory -f pipeline/run_study.mk STUDY=fidelity OUT=$(CAL_OUT)/$* BUILD=$(BUILD) \
	  EXPAND_SETS="$(call reading_sets,$*)" runs
	+$(MAKE) --no-print-directory -f pipeline/run_study.mk STUDY=fidelity_cover OUT=$(CAL_OUT)/$* BUILD=$(BUILD) \
	  EXPAND_SETS="$(call reading_sets,$*)" runs

# each change of the flow's physics alone on two beds and starts, and the best combination
FIDELITY_READINGS ?= default default_seed2 velocity_forcing velocity_forcing_seed2 \
  fluctuations fluctuations_seed2 lift lift_seed2 roughness_drag roughness_drag_seed2 \
  scattered_layer scattered_layer_seed2 best best_seed2

fidelity: $(addprefix cal-,$(FIDELITY_READINGS)) $(addprefix fid-,$(FIDELITY_READINGS))
	$(SCORE) --findings reference_data/calibration_findings.json --md $(CAL_OUT)/FIDELITY_SCORE.md \
	  --title "Fidelity readings against the paper's findings" --fidelity-md $(CAL_OUT)/FIDELITY.md \
	  $(foreach r,$(FIDELITY_READINGS),$(r)=$(CAL_OUT)/$(r)/calibration/runs,$(CAL_OUT)/$(r)/fidelity/runs,$(CAL_OUT)/$(r)/fidelity_cover/runs)
	@echo "wrote $(CAL_OUT)/FIDELITY.md and $(CAL_OUT)/FIDELITY_SCORE.md"

calibration: $(addprefix cal-,$(READINGS))
	$(SCORE) --findings reference_data/calibration_findings.json --md $(CAL_OUT)/SCORE.md --dat $(CAL_OUT)/dat \
	  $(foreach r,$(READINGS),$(r)=$(CAL_OUT)/$(r)/calibration/runs)
	@mkdir -p $(OUT)/figures
	$(GNUPLOT) -e "out='$(OUT)'; readings='$(READINGS)'" figures/calibration.gp
	@echo "wrote $(CAL_OUT)/SCORE.md and $(OUT)/figures/calibration.png"
