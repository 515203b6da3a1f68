# The pipeline: studies -> runs -> fits -> figures -> checks -> REPORT.md.
# Included by the top-level Makefile. Each study runs in its own make
# (pipeline/run_study.mk) so that `make test` never expands a study.
#
#   make all                  everything, each study at its own fidelity (standard: dt 2e-6 s,
#                             10 s runs), the threshold, matched-stage and momentum studies too;
#                             time on 2 cores in README ("make all")
#   make all FIDELITY=NAME    the same chain at another preset (fast, long, paper)
#   make study-NAME           one study's runs and fits
#   make thresholds           the threshold study (from rest and moving, three run lengths):
#                             the bedrock's and the cover's thresholds, and the matched-stage
#                             study's Theta from them (make study-matched_stage runs it)
#   make momentum-bound       what a flow forced by stress can carry: mu_eff on scenes of its
#                             own, the runs against it, the paper's findings beyond it
#   make speed-error          the time step's bias on paired seeds, and the other scans
#   make fig07                one figure (and what it needs)
#   make quick                the CI study, end to end, checked against its baselines

OUT      ?= out
FIDELITY ?=
GNUPLOT  ?= gnuplot
# a reading's keys (pipeline/readings/NAME.sets: key=value lines, # comments) as --set options
reading_sets = $(addprefix --set ,$(shell grep -v '^\s*\#' pipeline/readings/$(1).sets))
ifneq ($(READING),)
ifeq ($(wildcard pipeline/readings/$(READING).sets),)
$(error READING=$(READING): no pipeline/readings/$(READING).sets (the readings: $(basename $(notdir $(wildcard pipeline/readings/*.sets)))))
endif
endif
# a fidelity given on the command line overrides every study's own; a reading adds its keys
STUDY_SETS := $(strip $(if $(FIDELITY),--set fidelity=$(FIDELITY)) $(if $(READING),$(call reading_sets,$(READING))))
EXPAND_SET := $(if $(STUDY_SETS),EXPAND_SETS="$(STUDY_SETS)")
STUDY_MAKE = $(MAKE) --no-print-directory -f pipeline/run_study.mk OUT=$(OUT) BUILD=$(BUILD) $(EXPAND_SET)

PAPER_STUDIES := fig03 fig05 theta_sweep sigma_sweep roughness_chi roughness_hb
# the threshold study (make thresholds), which also writes the matched-stage study
THRESHOLD_STUDIES := threshold_rest threshold_rest_beds threshold_moving
# the studies behind the report's section at the paper's transport stage
STAGE_STUDIES := $(THRESHOLD_STUDIES) matched_stage
# the momentum bound's own scenes (mu_eff) and its runs forced by velocity (make momentum-bound)
MOMENTUM_STUDIES := momentum_mu momentum_velocity
comma := ,
FIGURES := fig03 fig04 fig05 fig06 fig07 fig08 fig09 fig10 fig11 fig13 fig14 fig15
# drawn from the engine's HDF5 output (snapshots and roughness spheres)
SCENE_FIGURES := fig01 fig12

# the time step's bias under the default, paired seeds, five scenes (doc/speed.md)
BIAS_STUDIES := bias_bedrock bias_cover bias_stage_bedrock bias_stage_cover bias_threshold
SPEED_STUDIES := $(BIAS_STUDIES) run_length transient_scan box_scan
# the standard preset against the paper preset, all its knobs at once (make preset-check)
PRESET_STUDIES := preset_check preset_check_paper
# every study file (pipeline/studies/NAME.json) is a target study-NAME
STUDY_NAMES := $(basename $(notdir $(wildcard pipeline/studies/*.json)))
.PHONY: all quick figures report $(addprefix study-,$(STUDY_NAMES)) $(FIGURES) clean-out

# STRICT=1: exit non-zero (after writing the report) when a paper finding is out of its band
all: build report $(INCISION_TABLE) longterm-example $(if $(filter 1,$(STRICT)),check)
	@echo "done: $(OUT)/REPORT.md, figures in $(OUT)/figures/"

# progress of a make that runs studies (make all: the paper studies; make study-NAME: that one):
# the runs it plans (bedload plan), counted as they finish
# (make all: the matched-stage study too, whose Theta the threshold study writes: the template's
# runs at each of the STAGES)
PROGRESS_STUDIES := $(if $(filter all,$(MAKECMDGOALS)),$(PAPER_STUDIES) $(THRESHOLD_STUDIES) $(MOMENTUM_STUDIES),$(patsubst study-%,%,$(filter study-%,$(MAKECMDGOALS))))
STAGE_RUNS_PLANNED = $(if $(filter all,$(MAKECMDGOALS)),$$(( $(words $(subst $(comma), ,$(STAGES))) * \
  $$($(BEDLOAD) plan pipeline/templates/matched_stage.json $(STUDY_SETS) | head -1 | sed -E 's/.*: ([0-9]+) runs.*/\1/') )),0)
progress-start: build
ifneq ($(PROGRESS_STUDIES),)
	@mkdir -p $(OUT); total=$(STAGE_RUNS_PLANNED); \
	for s in $(addprefix pipeline/studies/,$(addsuffix .json,$(filter-out matched_stage,$(PROGRESS_STUDIES)))); do \
	  n=$$($(BEDLOAD) plan $$s $(STUDY_SETS) | head -1 | sed -E 's/.*: ([0-9]+) runs.*/\1/'); total=$$((total + n)); done; \
	sh pipeline/progress.sh $(OUT) --start $$total $(PROGRESS_STUDIES) $(if $(filter all,$(MAKECMDGOALS)),matched_stage); \
	echo "make $(MAKECMDGOALS): $$total runs planned ($(if $(FIDELITY),fidelity $(FIDELITY),each study's own fidelity)$(if $(READING), with the reading $(READING))) into $(OUT); progress after each run"
else
	@sh pipeline/progress.sh $(OUT) --stop
endif
.PHONY: progress-start check

# any study: its runs and fits; and its figure when figures/NAME.gp exists (a new
# study needs no other line)
$(addprefix study-,$(STUDY_NAMES)): study-%: build | progress-start
	+$(STUDY_MAKE) STUDY=$*
	$(if $(wildcard figures/$*.gp),@mkdir -p $(OUT)/figures)
	$(if $(wildcard figures/$*.gp),$(call draw_figure,$*,; tables='$(OUT)/$*/tables'))

# record what a make left in OUT of some studies: every run of each, or nothing
# (1: the studies, 2: the record folder, 3: the make target that runs them)
define record_studies
	@set -e; for s in $(1); do \
	  n=$$(ls $(OUT)/$$s/runs/p[0-9][0-9][0-9][0-9].summary.json 2> /dev/null | wc -l); \
	  want=$$(ls $(OUT)/$$s/runs/p[0-9][0-9][0-9][0-9].json 2> /dev/null | wc -l); \
	  [ $$n -gt 0 ] && [ $$n = $$want ] || { echo "$(OUT)/$$s: $$n summaries for $$want runs: make $(3) first"; exit 1; }; \
	done; rm -rf $(2); for s in $(1); do mkdir -p $(2)/$$s; \
	  cp $(OUT)/$$s/runs/p[0-9][0-9][0-9][0-9].summary.json $(2)/$$s/; done; \
	echo "$(2): the summaries of $(1) (review and commit)"
endef

# a generated table into a doc, between <!-- NAME:begin --> and <!-- NAME:end -->
# (1: the table, 2: NAME, 3: the doc)
define splice_doc_block
	awk -v f=$(1) 'BEGIN { while ((getline l < f) > 0) s = s l "\n" } \
	  /<!-- $(2):end -->/ { skip = 0 } !skip { print } \
	  /<!-- $(2):begin -->/ { printf "%s", s; skip = 1 }' $(3) > $(3).tmp
	mv $(3).tmp $(3)
endef

# The threshold, measured (doc/model.md): Q_s(Theta) near onset from rest and from a moving bed
# at three run lengths; the bedrock's and the cover's thresholds, and the matched-stage study
# with its Theta from the bedrock's (every stage mapping reads them from here)
STAGES := 1.25,2.6,4.1,5.9
$(OUT)/thresholds/thresholds.json: $(addprefix study-,$(THRESHOLD_STUDIES))
	@mkdir -p $(OUT)/thresholds
	$(FIT) thresholds $(foreach s,$(THRESHOLD_STUDIES),$(OUT)/$(s)/runs) --out $@ \
	  --markdown $(OUT)/thresholds/thresholds.md --stage-template pipeline/templates/matched_stage.json \
	  --stages $(STAGES) --stage-out $(OUT)/thresholds/matched_stage.json
thresholds: $(OUT)/thresholds/thresholds.json
study-matched_stage: $(OUT)/thresholds/thresholds.json
	+$(STUDY_MAKE) STUDY=matched_stage STUDY_FILE=$(OUT)/thresholds/matched_stage.json
	@mkdir -p $(OUT)/figures
	$(call draw_figure,matched_stage,; tables='$(OUT)/matched_stage/tables')
# the threshold table of doc/model.md and the record's thresholds, from the recorded summaries
THRESHOLD_RECORD := reference_data/summaries/thresholds
record-thresholds:
	$(call record_studies,$(THRESHOLD_STUDIES),$(THRESHOLD_RECORD),thresholds)
# the matched-stage study's summaries into the record (its fits are redone from them, with the
# recorded threshold study's Theta_c, by make report-recorded)
record-matched-stage:
	$(call record_studies,matched_stage,$(OUT)/matched_stage.record,study-matched_stage)
	rm -rf $(RECORD_DIR)/matched_stage
	mv $(OUT)/matched_stage.record/matched_stage $(RECORD_DIR)/ && rm -rf $(OUT)/matched_stage.record
doc-threshold-table: build
	@mkdir -p $(OUT)
	$(FIT) thresholds $(THRESHOLD_RECORD) --out $(OUT)/recorded_thresholds.json \
	  --markdown $(OUT)/recorded_thresholds.md > /dev/null
	$(call splice_doc_block,$(OUT)/recorded_thresholds.md,threshold-study,doc/model.md)
.PHONY: thresholds study-matched_stage record-thresholds record-matched-stage doc-threshold-table

# The momentum bound (doc/model.md): mu_eff on scenes of its own, the runs of the tree $(1) (the
# sweeps, the threshold and matched-stage studies, the runs forced by velocity) against it, the
# paper's sigma0 and sigma_m beyond it; and the report's section ($(2): the scenes' summaries)
MOMENTUM_TESTED := theta_sweep sigma_sweep $(STAGE_STUDIES) momentum_velocity
MOMENTUM_RECORD := reference_data/summaries/momentum
define momentum_bound
	@mkdir -p $(1)/momentum
	$(FIT) momentum-bound $(2) --bands reference_data/paper_bands.json \
	  $(foreach s,$(MOMENTUM_TESTED),--runs $(1)/$(s)/runs) \
	  --theta-c-from $(1)/thresholds/thresholds.json --out $(1)/momentum/bound.json \
	  --markdown $(1)/momentum/bound.md > /dev/null
	@{ echo "# The momentum bound: what a flow forced by stress can carry"; echo; \
	  echo "doc/model.md derives it; the scenes, the runs against it and the paper's findings:"; \
	  echo; cat $(1)/momentum/bound.md; } > $(1)/momentum/section.md
endef
$(OUT)/momentum/bound.json: $(addprefix study-,$(MOMENTUM_STUDIES) theta_sweep sigma_sweep) study-matched_stage
	$(call momentum_bound,$(OUT),$(OUT)/momentum_mu/runs)
momentum-bound: $(OUT)/momentum/bound.json
record-momentum:
	$(call record_studies,$(MOMENTUM_STUDIES),$(MOMENTUM_RECORD),momentum-bound)
# doc/model.md's blocks of the momentum bound and of the paper's findings at its transport stage,
# from the records (Docs.MomentumBoundIsTheRecords, Docs.StageTableIsTheRecords)
doc-momentum-bound: report-recorded
	$(call splice_doc_block,$(RECORDED_OUT)/momentum/bound.md,momentum-bound,doc/model.md)
	$(call splice_doc_block,$(RECORDED_OUT)/matched_stage/stage.md,stage-table,doc/model.md)
.PHONY: momentum-bound record-momentum doc-momentum-bound

# the runs' claimed errors against the scatter of seeds at the same scene, over the record's
# studies with several seeds (doc/numerics.md; Docs.SeedScatterIsTheRecords)
SCATTER_RECORD := matched_stage thresholds time_step_bias momentum/momentum_mu
doc-seed-scatter: build
	@mkdir -p $(OUT)
	$(FIT) scatter $(addprefix $(RECORD_DIR)/,$(SCATTER_RECORD)) --markdown $(OUT)/seed_scatter.md > /dev/null
	$(call splice_doc_block,$(OUT)/seed_scatter.md,seed-scatter,doc/numerics.md)
# one run's own scatter, from twins on the same bed and start (dt 1e-5 and 0.99e-5 s), against the
# error each summary claims (doc/numerics.md; Docs.EstimatorTwinsAreTheRecords)
TWINS_RECORD = $(RECORD_DIR)/estimator_twins
record-estimator-twins:
	$(call record_studies,estimator_twins,$(OUT)/twins.record,study-estimator_twins)
	rm -rf $(TWINS_RECORD) && mv $(OUT)/twins.record/estimator_twins $(TWINS_RECORD) && rm -rf $(OUT)/twins.record
doc-estimator-twins: build
	@mkdir -p $(OUT)
	$(FIT) bias $(TWINS_RECORD) --knob time.dt --reference 1e-5 --markdown $(OUT)/estimator_twins.md > /dev/null
	$(call splice_doc_block,$(OUT)/estimator_twins.md,estimator-twins,doc/numerics.md)
.PHONY: doc-seed-scatter record-estimator-twins doc-estimator-twins

# the paper's laws use both sweeps together: Theta laws from theta_sweep's
# sigma groups, sigma laws from sigma_sweep's Theta groups
$(OUT)/paper/fits.json: study-theta_sweep study-sigma_sweep
	@mkdir -p $(OUT)/paper
	$(FIT) $(OUT)/theta_sweep/runs $(OUT)/sigma_sweep/runs --out $@ --tables $(OUT)/paper/tables --keep-going

$(OUT)/roughness/fits.json: study-roughness_chi study-roughness_hb $(OUT)/paper/fits.json
	@mkdir -p $(OUT)/roughness
	$(FIT) $(OUT)/roughness_chi/runs $(OUT)/roughness_hb/runs --theta-c-from $(OUT)/paper/fits.json \
	  --out $@ --tables $(OUT)/roughness/tables --keep-going

# figures/NAME.gp as PNG and PDF: $(call draw_figure,NAME[,; more gnuplot assignments])
define draw_figure
	$(GNUPLOT) -e "out='$(OUT)'$(2)" figures/$(1).gp
	@$(GNUPLOT) -e "out='$(OUT)'$(2); pdf=1" figures/$(1).gp
	@echo "wrote $(OUT)/figures/$(1).png and .pdf"
endef

# each figure needs one study's runs or one set of fits; prerequisites, not
# recursive makes, so that `make -j` builds each input once
$(FIGURES): %: build
	@mkdir -p $(OUT)/figures
	$(call draw_figure,$*)
fig03: study-fig03
fig05: study-fig05
fig04 fig06 fig07 fig08 fig09 fig10 fig11 fig14 fig15: $(OUT)/paper/fits.json
fig13: $(OUT)/roughness/fits.json

# Fig. 1: the final snapshot of the fig05 run; Fig. 12: the roughness spheres of
# the first roughness_chi runs at chi = 0.08 and 0.52 (read with bedload frame)
fig01: study-fig05
	@mkdir -p $(OUT)/figures/data
	$(BEDLOAD) frame $(OUT)/fig05/runs/p0000.h5 > $(OUT)/figures/data/fig01_pebbles.dat
	$(BEDLOAD) frame $(OUT)/fig05/runs/p0000.h5 --bedrock > $(OUT)/figures/data/fig01_bedrock.dat
	$(call draw_figure,fig01)
fig12: study-roughness_chi
	@mkdir -p $(OUT)/figures/data
	@for c in 0.08 0.52; do \
	  m=$$(grep -l -E "\"bedrock.chi\": $$c,?$$" $(OUT)/roughness_chi/runs/p*.json | head -1); \
	  echo "$(BEDLOAD) frame $${m%.json}.h5 --bedrock > $(OUT)/figures/data/fig12_bedrock_chi$$c.dat"; \
	  $(BEDLOAD) frame $${m%.json}.h5 --bedrock > $(OUT)/figures/data/fig12_bedrock_chi$$c.dat; \
	done
	$(call draw_figure,fig12)
.PHONY: $(SCENE_FIGURES)

figures: $(FIGURES) $(SCENE_FIGURES)

# Beyond the paper (its Sect. 4.4 proposal): I(Theta, sigma) on a regular grid
# for landscape-evolution models, and the mean incision over a year of floods
# (reference_data/hydrograph_example.csv) by both routes and the cover models.
INCISION_TABLE := $(OUT)/paper/incision_table.csv
PAPER_RUNS := $(OUT)/theta_sweep/runs $(OUT)/sigma_sweep/runs
$(INCISION_TABLE): $(OUT)/paper/fits.json
	$(FIT) incision-table $< $(PAPER_RUNS) --csv $@ --h5 $(OUT)/paper/incision_table.h5
longterm-example: $(OUT)/paper/fits.json
	@mkdir -p $(OUT)/longterm $(OUT)/figures
	$(FIT) longterm $< $(PAPER_RUNS) --conditions reference_data/hydrograph_example.csv \
	  --out $(OUT)/longterm/example.json --table $(OUT)/longterm/example.dat > /dev/null
	$(call draw_figure,longterm)
.PHONY: longterm-example

# the paper's findings on these runs and, side by side, under the text's two-region rule, the
# default model and the best momentum-conserving combination (pipeline/readings/best.sets) on
# the calibration scenes (pipeline/studies/calibration.json, 14 runs each)
COMPARE_READINGS ?= two_region default best
# the report of the tree $(1) (laid out as out/: studies' runs, paper/ and roughness/ fits,
# calibration/, figures/), its first line $(2) (what it is drawn from)
define write_report
	$(BUILD)/analysis/bedload-score --findings reference_data/calibration_findings.json --md $(1)/paper/findings.md \
	  --title "The paper's findings: these runs, and the calibration scenes under the two-region rule, the default model and the best combination (reference_data/calibration_findings.json; doc/model.md)" \
	  --budget-md $(1)/paper/budget.md \
	  this_run=$(1)/sigma_sweep/runs,$(1)/theta_sweep/runs \
	  $(foreach r,$(COMPARE_READINGS),$(r)=$(1)/calibration/$(r)/calibration/runs) > /dev/null
	$(CHECK) --bands reference_data/paper_bands.json --report $(1)/REPORT.md \
	  --title "Reproduction of Aubert, Langlois & Allemand (2016)" \
	  --figures figures/captions.txt $(addprefix --runs $(1)/,$(addsuffix /runs,$(PAPER_STUDIES) $(STAGE_STUDIES))) \
	  --lead "$(2)" \
	  --first-screen reference_data/first_screen.json --findings reference_data/calibration_findings.json \
	  --findings-runs $(1)/sigma_sweep/runs,$(1)/theta_sweep/runs --first-screen-md $(1)/first_screen.md \
	  --stage-fits $(1)/matched_stage/fits.json --stage-runs $(1)/matched_stage/runs \
	  --stage-md $(1)/matched_stage/stage.md \
	  --momentum-bound $(1)/momentum/bound.json \
	  --verdict reference_data/report_verdict.md --append $(1)/paper/findings.md --append $(1)/paper/budget.md \
	  --append $(1)/momentum/section.md \
	  paper=$(1)/paper/fits.json roughness=$(1)/roughness/fits.json
	$(BUILD)/analysis/bedload-html $(1)/REPORT.md $(1)/report.html "Reproduction of Aubert, Langlois & Allemand (2016)"
	@echo "wrote $(1)/REPORT.md and $(1)/report.html"
endef
report: figures $(OUT)/roughness/fits.json $(addprefix cal-,$(COMPARE_READINGS)) study-matched_stage \
  $(OUT)/momentum/bound.json
	$(call write_report,$(OUT),Generated by make all ($(if $(FIDELITY),fidelity $(FIDELITY),each study's own fidelity)$(if $(READING),; reading $(READING): $(STUDY_SETS))). Figures: $(OUT)/figures/. Fits: $(OUT)/paper/fits.json.)

# The report and every figure from the recorded campaign (reference_data/summaries: the
# summaries of every study the report reads, the data files of Figs. 1, 3, 5 and 12, the
# calibration scenes of COMPARE_READINGS), with no simulation: the fits are redone, the figures
# drawn, the report written into RECORDED_OUT, laid out as out/ is.
RECORDED_OUT ?= out/recorded
RECORDED_STUDIES = $(RECORD_STUDIES) fig03 fig05 matched_stage
report-recorded: build
	@for s in $(RECORDED_STUDIES) figure_data $(addprefix calibration/,$(COMPARE_READINGS)); do \
	  test -d $(RECORD_DIR)/$$s || { echo "no $(RECORD_DIR)/$$s: make all, then make record-summaries"; exit 1; }; done
	rm -rf $(RECORDED_OUT)
	@mkdir -p $(RECORDED_OUT)/paper $(RECORDED_OUT)/roughness $(RECORDED_OUT)/longterm $(RECORDED_OUT)/figures/data
	@for s in $(RECORDED_STUDIES); do mkdir -p $(RECORDED_OUT)/$$s; ln -s $(CURDIR)/$(RECORD_DIR)/$$s $(RECORDED_OUT)/$$s/runs; done
	@for s in $(THRESHOLD_STUDIES); do mkdir -p $(RECORDED_OUT)/$$s; \
	  ln -s $(CURDIR)/$(THRESHOLD_RECORD)/$$s $(RECORDED_OUT)/$$s/runs; done
	@for s in $(MOMENTUM_STUDIES); do mkdir -p $(RECORDED_OUT)/$$s; \
	  ln -s $(CURDIR)/$(MOMENTUM_RECORD)/$$s $(RECORDED_OUT)/$$s/runs; done
	@for r in $(COMPARE_READINGS); do mkdir -p $(RECORDED_OUT)/calibration/$$r/calibration; \
	  ln -s $(CURDIR)/$(RECORD_DIR)/calibration/$$r $(RECORDED_OUT)/calibration/$$r/calibration/runs; done
	cp $(RECORD_DIR)/figure_data/*.dat $(RECORDED_OUT)/figures/data/
	$(FIT) $(RECORDED_OUT)/theta_sweep/runs $(RECORDED_OUT)/sigma_sweep/runs --out $(RECORDED_OUT)/paper/fits.json \
	  --tables $(RECORDED_OUT)/paper/tables --keep-going 2> $(RECORDED_OUT)/fits.log
	$(FIT) $(RECORDED_OUT)/roughness_chi/runs $(RECORDED_OUT)/roughness_hb/runs --theta-c-from $(RECORDED_OUT)/paper/fits.json \
	  --out $(RECORDED_OUT)/roughness/fits.json --tables $(RECORDED_OUT)/roughness/tables --keep-going 2>> $(RECORDED_OUT)/fits.log
	$(FIT) longterm $(RECORDED_OUT)/paper/fits.json $(RECORDED_OUT)/theta_sweep/runs $(RECORDED_OUT)/sigma_sweep/runs \
	  --conditions reference_data/hydrograph_example.csv --out $(RECORDED_OUT)/longterm/example.json \
	  --table $(RECORDED_OUT)/longterm/example.dat > /dev/null 2>> $(RECORDED_OUT)/fits.log
	@mkdir -p $(RECORDED_OUT)/thresholds
	$(FIT) thresholds $(THRESHOLD_RECORD) --out $(RECORDED_OUT)/thresholds/thresholds.json > /dev/null
	$(FIT) $(RECORDED_OUT)/matched_stage/runs --theta-c-from $(RECORDED_OUT)/thresholds/thresholds.json \
	  --out $(RECORDED_OUT)/matched_stage/fits.json --tables $(RECORDED_OUT)/matched_stage/tables \
	  --keep-going 2>> $(RECORDED_OUT)/fits.log
	$(call momentum_bound,$(RECORDED_OUT),$(MOMENTUM_RECORD)/momentum_mu)
	@for f in $(FIGURES) $(SCENE_FIGURES) longterm; do \
	  $(GNUPLOT) -e "out='$(RECORDED_OUT)'" figures/$$f.gp && $(GNUPLOT) -e "out='$(RECORDED_OUT)'; pdf=1" figures/$$f.gp || exit 1; done
	$(call draw_figure,matched_stage,; tables='$(RECORDED_OUT)/matched_stage/tables'; out='$(RECORDED_OUT)')
	@echo "drew $(words $(FIGURES) $(SCENE_FIGURES) longterm matched_stage) figures in $(RECORDED_OUT)/figures/"
	$(call write_report,$(RECORDED_OUT),Drawn from the records in $(RECORD_DIR) (no simulation: the fits redone and the figures drawn from the recorded summaries and data files): $(shell cat $(RECORD_DIR)/RECORDED 2>/dev/null). Figures: $(RECORDED_OUT)/figures/.)
.PHONY: report-recorded
# README.md's verdict is the first screen the records give (Docs.ReadmeVerdictIsTheRecordsFirstScreen)
readme-verdict: report-recorded
	awk -v f=$(RECORDED_OUT)/first_screen.md 'BEGIN { while ((getline l < f) > 0) s = s l "\n" } \
	  /<!-- first-screen:end -->/ { skip = 0 } !skip { print } \
	  /<!-- first-screen:begin -->/ { printf "%s", s; skip = 1 }' README.md > README.md.tmp
	mv README.md.tmp README.md
	@git --no-pager diff --stat -- README.md 2> /dev/null || true
.PHONY: readme-verdict
# every fitted value and finding of the report against its band: exit 1 when one
# fails or is missing (make all STRICT=1 ends with this)
check: report
	@rc=0; \
	$(CHECK) --strict --bands reference_data/paper_bands.json --report $(OUT)/CHECK.md \
	  paper=$(OUT)/paper/fits.json roughness=$(OUT)/roughness/fits.json 2> $(OUT)/CHECK.log || rc=1; \
	tail -1 $(OUT)/CHECK.log; \
	$(BUILD)/analysis/bedload-score --strict --findings reference_data/calibration_findings.json \
	  this_run=$(OUT)/sigma_sweep/runs,$(OUT)/theta_sweep/runs > /dev/null || rc=1; \
	if [ $$rc != 0 ]; then echo "make check: paper findings out of their bands (see $(OUT)/REPORT.md)"; exit 1; fi; \
	echo "make check: every paper finding in its band"

# CI's end-to-end check: 12 short runs, fits, two figures, and a report against
# our own one-trajectory baselines (a change detector: printed, and enforced with
# QUICK_STRICT=1, as Pipeline.QuickStudyEndToEnd does; the seed-ensemble guard
# below is the statistical one)
QUICK_OUT ?= $(OUT)/quick-check
quick: build
	+$(MAKE) --no-print-directory -f pipeline/run_study.mk STUDY=quick OUT=$(QUICK_OUT) BUILD=$(BUILD)
	@mkdir -p $(QUICK_OUT)/figures
	$(GNUPLOT) -e "out='$(QUICK_OUT)'; tables='$(QUICK_OUT)/quick/tables'" figures/fig06.gp
	$(GNUPLOT) -e "out='$(QUICK_OUT)'; tables='$(QUICK_OUT)/quick/tables'" figures/fig10.gp
	$(CHECK) $(if $(filter 1,$(QUICK_STRICT)),--strict) --bands reference_data/baselines/quick.json --report $(QUICK_OUT)/REPORT.md \
	  --title "Quick study against its one-trajectory baselines (change detector)" \
	  --figures figures/captions_quick.txt --runs $(QUICK_OUT)/quick/runs quick=$(QUICK_OUT)/quick/fits.json
	$(BUILD)/analysis/bedload-html $(QUICK_OUT)/REPORT.md $(QUICK_OUT)/report.html "Quick study"

# The physics guard: the quick scenes with 5 seeds, each seed fitted alone,
# compared with reference_data/baselines/ensemble.json by Welch's t-test per
# guarded quantity (Bonferroni, family-wise false alarms at most ENSEMBLE_ALPHA).
# ENSEMBLE_SETS='--set key=value' runs it with a changed model (the demonstration).
ENSEMBLE_OUT ?= $(OUT)/ensemble-check
ENSEMBLE_ALPHA ?= 0.01
ENSEMBLE_SETS ?=
ensemble-check: build
	+$(MAKE) --no-print-directory -f pipeline/run_study.mk STUDY=ci_ensemble OUT=$(ENSEMBLE_OUT) BUILD=$(BUILD) \
	  EXPAND_SETS="$(ENSEMBLE_SETS)" PROGRESS= runs
	$(BUILD)/analysis/bedload-ensemble fit $(ENSEMBLE_OUT)/ci_ensemble/runs --out $(ENSEMBLE_OUT)/ensemble.json
	$(BUILD)/analysis/bedload-ensemble compare reference_data/baselines/ensemble.json $(ENSEMBLE_OUT)/ensemble.json \
	  --alpha $(ENSEMBLE_ALPHA) --report $(ENSEMBLE_OUT)/REPORT.md > /dev/null
	@echo "wrote $(ENSEMBLE_OUT)/REPORT.md"

# regenerate the ensemble baseline and doc/tests.md's table of what it guards: only on
# purpose (a physics change), and read the diff
regen-ensemble: build
	rm -rf $(ENSEMBLE_OUT)
	+$(MAKE) --no-print-directory -f pipeline/run_study.mk STUDY=ci_ensemble OUT=$(ENSEMBLE_OUT) BUILD=$(BUILD) PROGRESS= runs
	$(BUILD)/analysis/bedload-ensemble fit $(ENSEMBLE_OUT)/ci_ensemble/runs --out reference_data/baselines/ensemble.json
	$(BUILD)/analysis/bedload-ensemble power reference_data/baselines/ensemble.json --alpha $(ENSEMBLE_ALPHA) --splice doc/tests.md
	@echo "reference_data/baselines/ensemble.json and doc/tests.md's guard table regenerated: review with git diff, commit"
# the guard against four deliberate physics changes (CI requires the first two; the drag and
# friction changes are reported): OUT/guard-demo/caught.md, the table of doc/tests.md
guard-demo: build
	bash tests/guard_catches_changes.sh $(CURDIR) $(abspath $(BUILD)) $(abspath $(OUT))/guard-demo $(JOBS) \
	  contact.restitution=0.3 flow.stress_scale=1.1 report:flow.drag_scale=1.1 \
	  report:contact.friction=0.5
.PHONY: ensemble-check regen-ensemble guard-demo

# regenerate the quick baselines: only on purpose, and read the diff
regen-baselines: build
	rm -rf $(QUICK_OUT)  # an engine code change alone does not rerun a run: never reuse old ones here
	+$(MAKE) --no-print-directory -f pipeline/run_study.mk STUDY=quick OUT=$(QUICK_OUT) BUILD=$(BUILD)
	$(BASELINE) $(QUICK_OUT)/quick/fits.json > reference_data/baselines/quick.json.tmp
	mv reference_data/baselines/quick.json.tmp reference_data/baselines/quick.json
	@echo "reference_data/baselines/quick.json regenerated: review with git diff"

clean-out:
	rm -rf $(OUT)

# The full run's summaries as a fit regression: after make all, record the
# small summaries of every fitted study and the two fits documents; CI refits
# the record in seconds and requires every fitted value and error to come out
# as recorded (guards the analysis code and the fits, apart from the engine).
RECORD_DIR := reference_data/summaries
RECORD_STUDIES := theta_sweep sigma_sweep roughness_chi roughness_hb
# studies recorded apart (not by make all): a re-record keeps them as they are, and the physics
# test (Fits.RecordedSummariesCarryTheEnginesPhysics) says when they are of another engine
RECORD_KEPT := matched_stage mask_test time_step_bias thresholds momentum estimator_twins
# (no prerequisites: it records what the last make all left in OUT, and must
# not re-expand the studies at another fidelity)
record-summaries:
	@test -f $(OUT)/paper/fits.json -a -f $(OUT)/roughness/fits.json || { echo "no fits in $(OUT): make all first"; exit 1; }
	@set -e; new=$(RECORD_DIR).new; rm -rf $$new; \
	for s in $(RECORD_STUDIES); do \
	  mkdir -p $$new/$$s; n=0; \
	  for f in $(OUT)/$$s/runs/p[0-9][0-9][0-9][0-9].summary.json; do cp "$$f" $$new/$$s/; n=$$((n + 1)); done; \
	  want=$$(ls $(OUT)/$$s/runs/p[0-9][0-9][0-9][0-9].json | wc -l); \
	  [ $$n = $$want ] || { echo "$(OUT)/$$s: $$n summaries for $$want runs: make all first"; rm -rf $$new; exit 1; }; \
	done; \
	cp $(OUT)/paper/fits.json $$new/paper_fits.json; cp $(OUT)/roughness/fits.json $$new/roughness_fits.json; \
	$(call record_report_inputs,$(OUT),$$new); \
	for s in $(RECORD_KEPT); do [ ! -d $(RECORD_DIR)/$$s ] || cp -r $(RECORD_DIR)/$$s $$new/; done; \
	rm -rf $(RECORD_DIR).old; [ ! -d $(RECORD_DIR) ] || mv $(RECORD_DIR) $(RECORD_DIR).old; \
	mv $$new $(RECORD_DIR); rm -rf $(RECORD_DIR).old
	+$(MAKE) --no-print-directory record-fit-outputs
	@echo "$(RECORD_DIR): $$(ls $(RECORD_DIR)/*/*.summary.json | wc -l) summaries and the fits recorded (review and commit)"
# what the report needs beyond the fitted studies (make report-recorded), from the tree $(1) into
# the record $(2): the runs of Figs. 3 and 5 (summary and data file), the data files of Figs. 1 and
# 12, the calibration scenes of COMPARE_READINGS, and a line saying where the records come from
define record_report_inputs
for s in fig03 fig05; do mkdir -p $(2)/$$s; cp $(1)/$$s/runs/p0000.summary.json $(2)/$$s/; done; \
cp $(1)/fig03/runs/p0000.series.dat $(2)/fig03/; cp $(1)/fig05/runs/p0000.profiles.dat $(2)/fig05/; \
mkdir -p $(2)/figure_data; cp $(1)/figures/data/fig01_*.dat $(1)/figures/data/fig12_*.dat $(2)/figure_data/; \
for r in $(COMPARE_READINGS); do mkdir -p $(2)/calibration/$$r; \
  cp $(1)/calibration/$$r/calibration/runs/p[0-9][0-9][0-9][0-9].summary.json $(2)/calibration/$$r/; done; \
echo "the runs of make all at $$(git describe --always --dirty 2>/dev/null || echo '?'), finished $$(date -u +%Y-%m-%d), on $$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1) ($$(nproc) cores)" > $(2)/RECORDED
endef
# the analysis of make all, rerun on the recorded summaries in a scratch folder laid out like
# out/ (same relative paths, so the outputs' texts are comparable): the fits documents whole
# (bedload-fit regress), the tables, the incision table and the long-term example
define refit_record
mkdir -p $(1)/out/paper $(1)/out/roughness $(1)/out/longterm; \
for s in $(RECORD_STUDIES); do mkdir -p $(1)/out/$$s; ln -s $(CURDIR)/$(RECORD_DIR)/$$s $(1)/out/$$s/runs; done; \
ln -s $(CURDIR)/reference_data/hydrograph_example.csv $(1)/hydrograph_example.csv; \
cd $(1) && \
$(abspath $(FIT)) out/theta_sweep/runs out/sigma_sweep/runs --out out/paper/fits.json \
  --tables out/paper/tables --keep-going 2> log && \
$(abspath $(FIT)) out/roughness_chi/runs out/roughness_hb/runs --theta-c-from out/paper/fits.json \
  --out out/roughness/fits.json --tables out/roughness/tables --keep-going 2>> log && \
$(abspath $(FIT)) incision-table out/paper/fits.json out/theta_sweep/runs out/sigma_sweep/runs \
  --csv out/paper/incision_table.csv --h5 out/paper/incision_table.h5 2>> log && \
$(abspath $(FIT)) longterm out/paper/fits.json out/theta_sweep/runs out/sigma_sweep/runs \
  --conditions hydrograph_example.csv --out out/longterm/example.json \
  --table out/longterm/example.dat > /dev/null 2>> log && \
mkdir -p out/thresholds out/matched_stage && ln -s $(CURDIR)/$(RECORD_DIR)/matched_stage out/matched_stage/runs && \
$(abspath $(FIT)) thresholds $(CURDIR)/$(THRESHOLD_RECORD) --out out/thresholds/thresholds.json > /dev/null && \
$(abspath $(FIT)) out/matched_stage/runs --theta-c-from out/thresholds/thresholds.json \
  --out out/matched_stage/fits.json --tables out/matched_stage/tables --keep-going 2>> log
endef
RECORD_OUTPUTS := $(RECORD_DIR)/outputs
fit-regression: build
	@test -f $(RECORD_DIR)/paper_fits.json || { echo "no record in $(RECORD_DIR): make all, then make record-summaries"; exit 1; }
	@set -e; d=$$(mktemp -d); trap 'rm -rf $$d' EXIT; ( $(call refit_record,$$d) ) || { cat $$d/log; exit 1; }; \
	$(FIT) regress $(RECORD_DIR)/paper_fits.json $$d/out/paper/fits.json; \
	$(FIT) regress $(RECORD_DIR)/roughness_fits.json $$d/out/roughness/fits.json; \
	$(FIT) regress $(RECORD_OUTPUTS)/longterm_example.json $$d/out/longterm/example.json; \
	$(FIT) regress $(RECORD_DIR)/matched_stage_fits.json $$d/out/matched_stage/fits.json; \
	diff -r $(RECORD_OUTPUTS)/matched_stage_tables $$d/out/matched_stage/tables; \
	diff -r $(RECORD_OUTPUTS)/paper_tables $$d/out/paper/tables; \
	diff -r $(RECORD_OUTPUTS)/roughness_tables $$d/out/roughness/tables; \
	diff $(RECORD_OUTPUTS)/incision_table.csv $$d/out/paper/incision_table.csv; \
	diff $(RECORD_OUTPUTS)/longterm_example.dat $$d/out/longterm/example.dat; \
	echo "fit-regression: fits (the sweeps', the roughness', the matched stage's), tables, incision table and long-term example as recorded"
# the fit outputs of the record, from the record itself (after make record-summaries, or
# when the record holds summaries only, or after a change of the analysis): the analysis as
# it stands, on the recorded runs, the two fits documents included
record-fit-outputs: build
	@set -e; d=$$(mktemp -d); trap 'rm -rf $$d' EXIT; ( $(call refit_record,$$d) ) || { cat $$d/log; exit 1; }; \
	rm -rf $(RECORD_OUTPUTS); mkdir -p $(RECORD_OUTPUTS); \
	cp -r $$d/out/paper/tables $(RECORD_OUTPUTS)/paper_tables; \
	cp -r $$d/out/roughness/tables $(RECORD_OUTPUTS)/roughness_tables; \
	cp $$d/out/paper/incision_table.csv $(RECORD_OUTPUTS)/incision_table.csv; \
	cp $$d/out/longterm/example.json $(RECORD_OUTPUTS)/longterm_example.json; \
	cp $$d/out/longterm/example.dat $(RECORD_OUTPUTS)/longterm_example.dat; \
	cp $$d/out/paper/fits.json $(RECORD_DIR)/paper_fits.json; \
	cp $$d/out/roughness/fits.json $(RECORD_DIR)/roughness_fits.json; \
	cp -r $$d/out/matched_stage/tables $(RECORD_OUTPUTS)/matched_stage_tables; \
	cp $$d/out/matched_stage/fits.json $(RECORD_DIR)/matched_stage_fits.json; \
	echo "$(RECORD_OUTPUTS) and the three fits documents: the fit outputs of the record (review and commit)"
.PHONY: record-summaries fit-regression record-fit-outputs

# speed against error: runs differing in one knob, compared with the reference
speed-error: $(addprefix study-,$(SPEED_STUDIES))
	@mkdir -p $(OUT)/speed $(OUT)/figures
	$(FIT) bias $(foreach s,$(BIAS_STUDIES),$(OUT)/$(s)/runs) --knob time.dt --reference 1e-6 \
	  --tied contact.stiffness --out $(OUT)/speed/time_step_bias.json \
	  --table $(OUT)/speed/time_step_bias.dat --markdown $(OUT)/speed/time_step_bias.md > /dev/null
	$(FIT) convergence $(OUT)/run_length/runs --knob time.duration --reference 22 --out $(OUT)/speed/run_length.json --table $(OUT)/speed/run_length.dat
	$(FIT) convergence $(OUT)/transient_scan/runs --knob time.transient --reference 4 --out $(OUT)/speed/transient_scan.json --table $(OUT)/speed/transient_scan.dat
	$(FIT) convergence $(OUT)/box_scan/runs --knob box.length_x --reference 2 --tied box.width_y --out $(OUT)/speed/box_scan.json --table $(OUT)/speed/box_scan.dat
	$(GNUPLOT) -e "out='$(OUT)'" figures/speed_error.gp
	@cat $(OUT)/speed/time_step_bias.md
	@echo "wrote $(OUT)/speed/ (time_step_bias.md: the bias table) and $(OUT)/figures/speed_error.png"
# the bias table of doc/speed.md, from the recorded summaries of the bias studies
BIAS_RECORD := reference_data/summaries/time_step_bias
# record what make speed-error left in OUT (every run of each bias study, or nothing)
record-bias:
	$(call record_studies,$(BIAS_STUDIES),$(BIAS_RECORD),speed-error)
doc-bias-table: build
	@mkdir -p $(OUT)
	$(FIT) bias $(BIAS_RECORD) --knob time.dt --reference 1e-6 --tied contact.stiffness \
	  --out $(OUT)/time_step_bias.json --markdown $(OUT)/time_step_bias.md > /dev/null
	$(call splice_doc_block,$(OUT)/time_step_bias.md,time-step-bias,doc/speed.md)
# the error model bedload plan reads: the bias table of the recorded bias studies
error-model: build
	$(FIT) bias $(BIAS_RECORD) --knob time.dt --reference 1e-6 --tied contact.stiffness \
	  --out reference_data/error_model.json > /dev/null
	@echo "reference_data/error_model.json: the bias table of $(BIAS_RECORD) (bedload plan reads it)"
.PHONY: speed-error doc-bias-table record-bias error-model

# the preset make all uses (standard: dt 2e-6 s, 10 s, 2 s transient; 12 seeds) against the
# paper preset (dt 1e-6 s, 60 s, 5 s transient; 3 seeds) in three scenes
preset-check: $(addprefix study-,$(PRESET_STUDIES))
	@mkdir -p $(OUT)/speed
	$(FIT) convergence $(OUT)/preset_check/runs $(OUT)/preset_check_paper/runs --knob time.duration --reference 60 \
	  --tied time.dt --tied time.transient --tied fidelity --out $(OUT)/speed/preset_check.json --table $(OUT)/speed/preset_check.dat
	@cat $(OUT)/speed/preset_check.dat
.PHONY: preset-check
include pipeline/calibration.mk
