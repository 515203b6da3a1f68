# The pipeline (filled in by the analysis and study issues).
OUT ?= out

all: build
	@mkdir -p $(OUT)/demo
	$(BEDLOAD) run pipeline/studies/demo.json --out $(OUT)/demo/demo.h5
	@echo "demonstration run written to $(OUT)/demo/"
