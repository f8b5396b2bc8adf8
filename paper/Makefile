# Paper stage of capsim: the runs, figures, tables and report that reproduce
# Ruiz-Riancho et al., Processes 2021, 9, 354.  See ARTIFACT.md.
#
#   make -C paper [-j2]                    everything at the paper's resolution, the readings study included
#   make -C paper QUICK=1 -j2 all          reduced resolution (CI, first look)
#   make -C paper fig4                     one figure (runs only what it needs)
#   make -C paper runs                     the eleven simulations only
#   make -C paper claim-C4                 one claim of the report (its runs only)
#   make -C paper release                  the liquid-release figure
#   make -C paper analyze                  re-run the fracture/release analysis of the existing runs
#   make -C paper readings                 every claim under every reading of paper/readings.tsv
#                                          (READINGS="a b": only those readings; the others then come
#                                          from reference/readings-block0.tsv as recorded); at the
#                                          paper's resolution it makes readings-noise and inverse too
#   make -C paper readings-noise           the readings' noise floor: 16 runs of V and B (D66)
#   make -C paper inverse                  kb and r_max fitted to C1-C4 by capsim design (8 runs a capsule, the stage's lattice)
#   make -C paper preset                   fig4, fig7, fig8, table2, release and the claims under the
#                                          best reading, PRESET (scenes/$(PRESET)/; part of `all`)
#   make -C paper compare                  this stage's tables and claims against paper/reference/ within
#                                          the noise floor (prints what moved; QUICK=1 in CI)
#   make -C paper reference                keep this stage as the reference (paper/reference/)
#   make -C paper noise-floor              the noise floor of every value (two more stages; D61;
#                                          at the paper's resolution `reference` uses D66's instead)
#   make -C paper SKIP_READINGS=1          the full report without re-running the readings study
#                                          (it then shows paper/reference/readings.md)
#   make -C paper CAPSIM=/abs/path/capsim  another binary (render needs one
#                                          with the `render` subcommand)
#   make -C paper LAUNCH=slurm ...         every run as a SLURM job (sbatch --wait, THREADS cores each;
#                                          docs/cluster.md); LAUNCH=local (default) runs them here.
#                                          SBATCH_ARGS='--qos=x', SBATCH_PARTITION, SBATCH_ACCOUNT
#   make -C paper map [MAP_N=20]           the designer's map over kb x r_max (QUICK: 3 x 3)
#   make -C paper dist                     the source archive of HEAD, its sha256 and a deposit's metadata (../dist/)
#   make -C paper experiments              beyond the paper: capsim against shell theory and published
#                                          single-capsule experiments (docs/theory.md; QUICK=1 in CI)
#
# Runs depend on their scene file and on a stamp holding the run options and
# `capsim --version`, plus with RERUN_ON_BINARY=1 the binary's sha256: they
# re-run when one of these changes. RERUN_ON_BINARY defaults to 1 for QUICK
# (CI must test the binary it is given) and 0 at full resolution (a rebuild
# that does not bump the version keeps the 11 long runs; `make clean-runs`
# or `touch scenes/X.ini` forces them).

CAPSIM  ?= ../build/capsim
PYTHON  ?= /usr/bin/python3
THREADS ?= 1
QUICK   ?=
LAUNCH  ?= local
# Time limit of a SLURM job whose run has no completed earlier run to measure (minutes).
SLURM_DEFAULT_MINUTES ?= 240
SBATCH_ARGS ?=

override CAPSIM := $(abspath $(CAPSIM))

ifeq ($(filter $(LAUNCH),local slurm),)
  $(error LAUNCH=$(LAUNCH): expected one of local, slurm)
endif
ifneq ($(words $(LAUNCH)),1)
  $(error LAUNCH=$(LAUNCH): expected one of local, slurm)
endif

ifeq ($(QUICK),1)
  RERUN_ON_BINARY ?= 1
  MODE    := quick
  RUNDIR  := runs-quick
  FIGDIR  := figures-quick
  REPORT  := REPORT-quick
  RES_SET := --set lattice.spacing=1.6e-6
else
  RERUN_ON_BINARY ?= 0
  MODE    := full
  RUNDIR  := runs
  FIGDIR  := figures
  REPORT  := REPORT
  RES_SET :=
endif

# Frames every 1e-5 s = 1 um of plate travel (3.2 % of H0) at 0.1 m/s: enough
# frames to pick the stages of figs. 5 and 6 (DEVIATIONS.md D14). Output only.
RUN_SETS := $(RES_SET) --set output.frame_interval=1e-5

# Noise twins (DEVIATIONS.md D53, D61): NOISE=mass or NOISE=epsilon makes the stage again in
# RUNDIR-noise-NAME and FIGDIR-noise-NAME with one input that every scene file states alike times
# 1 + 1e-12 (scripts/noise_twin.py); `make noise-floor` makes both and their noise floor.
# NOISE=threads2 is the thread-count twin: the same inputs at 2 threads a run.
NOISE ?=
ifeq ($(NOISE),threads2)
  NOISE_SET :=
  override THREADS := 2
else ifneq ($(NOISE),)
  NOISE_SET := $(shell $(PYTHON) -B scripts/noise_twin.py $(NOISE) || echo FAILED)
  ifeq ($(lastword $(NOISE_SET)),FAILED)
    $(error NOISE=$(NOISE): no noise twin of that name (scripts/noise_twin.py says why above))
  endif
endif
ifneq ($(NOISE),)
  RUNDIR   := $(RUNDIR)-noise-$(NOISE)
  FIGDIR   := $(FIGDIR)-noise-$(NOISE)
  REPORT   := $(REPORT)-noise-$(NOISE)
  RUN_SETS += $(NOISE_SET)
endif

REF     := ../reference_data
SCRIPTS := scripts
COMMON  := $(SCRIPTS)/capsim_runs.py $(SCRIPTS)/run_folder.py $(SCRIPTS)/tables.py
# The figures' print style (width, fonts, units) and the reader of the renderer's colour bar as well.
FIGCOMMON := $(COMMON) $(SCRIPTS)/plot_style.py $(SCRIPTS)/render_key.py
REFDATA := $(REF)/paper_values.tsv

GRID := $(foreach kb,1.56 4.67 14,$(foreach r,1.03 1.2 1.27,grid-kb$(kb)-rmax$(r)))
RUNS := validation empty-shell $(GRID)
summ_in = $(foreach r,$(2),$(1)/$(r)/summary.json)
summ  = $(call summ_in,$(RUNDIR),$(1))
ALLSUMM := $(call summ,$(RUNS))

PY := $(PYTHON) -B
# Every capsim run goes through this (scripts/launch.py): here or as a SLURM job, and on a rerun it
# continues an interrupted run from its checkpoint and never repeats a finished one.
# SLURM_DEFAULT_MINUTES and SBATCH_ARGS reach it through the environment.
LAUNCHER = $(PY) $(SCRIPTS)/launch.py --launch $(LAUNCH) --capsim $(CAPSIM) --threads $(THREADS)
export SLURM_DEFAULT_MINUTES SBATCH_ARGS
args_of = --runs $(1) --mode $(MODE) --ref $(REF)
ARGS = $(call args_of,$(RUNDIR))

# The best reading of the readings study (its rule: most claims, then the smallest C1-C4 error;
# REPORT.md "Which reading reproduces the paper"), a preset with its own scene files
# (scenes/$(PRESET)/, written from readings.tsv by scripts/preset_scenes.py). Its runs are the
# readings study's runs of that reading; the report flags it when the study's best is another.
PRESET     := c0-1100-plate-1
PRESETRUNS := $(RUNDIR)/readings/$(PRESET)
PRESETFIG  := $(FIGDIR)/$(PRESET)
PRESETSUMM := $(call summ_in,$(PRESETRUNS),$(RUNS))

FIGS   := fig3 fig4 fig5 fig6 fig7 fig8
TABLES := table1 table2

.PHONY: all runs $(FIGS) $(TABLES) claims report clean clean-runs help check-capsim readings preset
.DELETE_ON_ERROR:

all: $(FIGS) $(TABLES) preset report

help:
	@sed -n '1,/^$$/p' Makefile

runs: $(ALLSUMM)

# ---------------------------------------------------------------- runs
check-capsim:
	@test -x "$(CAPSIM)" || { echo "error: capsim binary '$(CAPSIM)' not found or not executable; build it (scripts/build) or pass CAPSIM=/path/to/capsim" >&2; exit 1; }

# Rewritten only when its content changes, so runs are redone only then.
$(RUNDIR)/.run-options: check-capsim FORCE
	@mkdir -p $(RUNDIR)
	@printf '%s\n' "binary: $$($(CAPSIM) --version)" "options: $(RUN_SETS)" \
	  $(if $(filter 1,$(RERUN_ON_BINARY)),"sha256: $$(sha256sum < $(CAPSIM) | cut -d' ' -f1)") > $@.new
	@if cmp -s $@.new $@; then rm -f $@.new; else mv -f $@.new $@; echo "run options changed: $(RUNDIR)/.run-options"; fi

FORCE:

# One simulation: written to NAME.tmp, moved into place only when complete. An interrupted NAME.tmp
# (a signal, a cancelled or timed-out job) is kept, and the next make continues it from its checkpoint.
$(RUNDIR)/%/summary.json: scenes/%.ini $(RUNDIR)/.run-options
	@echo "run $* ($(MODE), $(LAUNCH)) ..."
	@$(LAUNCHER) --out $(RUNDIR)/$*.tmp -- $< $(RUN_SETS) || { rc=$$?; echo "error: run $* ended with exit status $$rc; $(RUNDIR)/$*.tmp is kept (make again continues it from its checkpoint)" >&2; exit 1; }
	@grep -q '"status": "completed' $(RUNDIR)/$*.tmp/summary.json || { echo "error: run $* did not complete; see $(RUNDIR)/$*.tmp/summary.json" >&2; exit 1; }
	@rm -rf $(RUNDIR)/$* && mv $(RUNDIR)/$*.tmp $(RUNDIR)/$*
	@echo "run $* done: $$(grep -o '"wall_seconds": [0-9.]*' $@)"

# -------------------------------------------------------------- render
NEED_RENDER = @$(CAPSIM) render --help >/dev/null 2>&1 || { echo "error: $@ needs 'capsim render', which '$(CAPSIM)' does not have; build the renderer or pass CAPSIM=/path/to/capsim-with-render. No image written." >&2; exit 1; }

# ------------------------------------------------------------- figures
fig3: $(FIGDIR)/fig3.pdf
$(FIGDIR)/fig3.pdf $(FIGDIR)/fig3.png &: $(SCRIPTS)/fig3.py $(FIGCOMMON) $(call summ,validation)
	$(NEED_RENDER)
	$(PY) $(SCRIPTS)/fig3.py $(ARGS) --capsim $(CAPSIM) --out $(FIGDIR)/fig3

fig4: $(FIGDIR)/fig4.pdf

fig5: $(FIGDIR)/fig5.pdf
$(FIGDIR)/fig5.pdf $(FIGDIR)/fig5.png &: $(SCRIPTS)/fig5.py $(SCRIPTS)/stages.py $(FIGCOMMON) $(call summ,validation)
	$(NEED_RENDER)
	$(PY) $(SCRIPTS)/fig5.py $(ARGS) --capsim $(CAPSIM) --out $(FIGDIR)/fig5

fig6: $(FIGDIR)/fig6.pdf
$(FIGDIR)/fig6.pdf $(FIGDIR)/fig6.png &: $(SCRIPTS)/fig6.py $(SCRIPTS)/stages.py $(FIGCOMMON) $(call summ,validation)
	$(NEED_RENDER)
	$(PY) $(SCRIPTS)/fig6.py $(ARGS) --capsim $(CAPSIM) --out $(FIGDIR)/fig6

fig7: $(FIGDIR)/fig7.pdf
fig8: $(FIGDIR)/fig8.pdf

# The liquid release of the grid runs (fraction, direction, uniformity; D21-D23).
.PHONY: release analyze
all: release
release: $(FIGDIR)/release.pdf

# The outputs made from a full set of the paper stage's runs, for the literal runs and the preset's:
# $(1) the runs folder, $(2) the figures folder.
define run_set_outputs
$(2)/fig4.pdf $(2)/fig4.png &: $(SCRIPTS)/fig4.py $(FIGCOMMON) $(REFDATA) $(call summ_in,$(1),validation empty-shell)
	$$(PY) $(SCRIPTS)/fig4.py $(call args_of,$(1)) --out $(2)/fig4

$(2)/fig7.pdf $(2)/fig7.png &: $(SCRIPTS)/fig7.py $(FIGCOMMON) $(REFDATA) $(call summ_in,$(1),$(GRID))
	$$(PY) $(SCRIPTS)/fig7.py $(call args_of,$(1)) --out $(2)/fig7

$(2)/fig8.pdf $(2)/fig8.png &: $(SCRIPTS)/fig8.py $(SCRIPTS)/fig5.py $(SCRIPTS)/fracture_mode.py $(FIGCOMMON) $(call summ_in,$(1),$(GRID))
	$$(NEED_RENDER)
	$$(PY) $(SCRIPTS)/fig8.py $(call args_of,$(1)) --capsim $$(CAPSIM) --out $(2)/fig8

$(2)/release.pdf $(2)/release.png &: $(SCRIPTS)/release.py $(FIGCOMMON) $(call summ_in,$(1),$(GRID))
	$$(PY) $(SCRIPTS)/release.py $(call args_of,$(1)) --out $(2)/release

$(2)/table2.md $(2)/table2.tsv &: $(SCRIPTS)/table2.py $(SCRIPTS)/fracture_mode.py $(COMMON) $(REFDATA) $(call summ_in,$(1),$(RUNS))
	$$(PY) $(SCRIPTS)/table2.py $(call args_of,$(1)) --out $(2)/table2

$(2)/claims.tsv $(2)/claims.json &: $(SCRIPTS)/claims.py $(SCRIPTS)/fracture_mode.py $(SCRIPTS)/stages.py $(COMMON) $(CLAIMDATA) $(call summ_in,$(1),$(RUNS))
	$$(PY) $(SCRIPTS)/claims.py $(call args_of,$(1)) --out $(2)/claims
endef
CLAIMDATA := $(REF)/claims.tsv $(REF)/claim_tolerances.tsv $(REFDATA)
$(eval $(call run_set_outputs,$(RUNDIR),$(FIGDIR)))
$(eval $(call run_set_outputs,$(PRESETRUNS),$(PRESETFIG)))

PRESET_OUTPUTS := $(foreach f,fig4 fig7 fig8 release,$(PRESETFIG)/$(f).png) $(PRESETFIG)/table2.md $(PRESETFIG)/claims.tsv
preset: $(PRESET_OUTPUTS)

# The preset's scene files are the literal ones with readings.tsv's overrides (a ctest runs this).
.PHONY: check-preset
check-preset:
	$(PY) $(SCRIPTS)/preset_scenes.py $(PRESET) --check

# Recomputes the fracture and release analysis of the existing runs in place
# (capsim analyze, about 1 s a run): for runs made by a capsim without it.
analyze: check-capsim
	@for r in $(RUNS); do if [ -f $(RUNDIR)/$$r/run.h5 ]; then $(CAPSIM) analyze $(RUNDIR)/$$r || exit 1; \
	  else echo "analyze: $(RUNDIR)/$$r: no run yet, skipped"; fi; done

# -------------------------------------------------------------- tables
table1: $(FIGDIR)/table1.md
$(FIGDIR)/table1.md $(FIGDIR)/table1.tsv &: $(SCRIPTS)/table1.py $(COMMON) $(REFDATA) DEVIATIONS.md $(call summ,validation)
	$(PY) $(SCRIPTS)/table1.py $(ARGS) --out $(FIGDIR)/table1

table2: $(FIGDIR)/table2.md

# -------------------------------------------------------------- report
claims: $(FIGDIR)/claims.tsv

# One claim, running only the simulations it needs: make claim-C4
.SECONDEXPANSION:
claim-C%: $(SCRIPTS)/claims.py $(COMMON) $(CLAIMDATA) $$(call summ,$$(shell $(PYTHON) -B $(SCRIPTS)/claims.py --runs-of C$$*))
	@$(PY) $(SCRIPTS)/claims.py $(ARGS) --only C$*

REPORT_INPUTS := $(foreach f,$(FIGS),$(FIGDIR)/$(f).png) $(FIGDIR)/table1.md $(FIGDIR)/table2.md $(FIGDIR)/claims.tsv
REPORT_INPUTS += $(FIGDIR)/release.png $(PRESET_OUTPUTS)
# At the paper's resolution the report includes the readings study (so `make -C paper` makes all of
# REPORT.md); the QUICK report includes it only when it has been made (CI runs a subset of it apart).
# Beyond the paper (`make -C paper experiments`, at the end of this file): in the report when made.
EXP_OUT := $(FIGDIR)/experiments
REPORT_INPUTS += $(wildcard $(EXP_OUT)/theory.md)
ifeq ($(QUICK),1)
  REPORT_INPUTS += $(wildcard $(FIGDIR)/readings.md) $(wildcard $(FIGDIR)/inverse.md)
else ifneq ($(SKIP_READINGS),1)
  REPORT_INPUTS += $(FIGDIR)/readings.md $(FIGDIR)/inverse.md
endif

report: $(REPORT).md
$(REPORT).md $(REPORT).html &: $(SCRIPTS)/report.py $(SCRIPTS)/preset_report.py $(SCRIPTS)/fracture_mode.py $(COMMON) $(CLAIMDATA) $(REPORT_INPUTS) $(ALLSUMM) DEVIATIONS.md
	$(PY) $(SCRIPTS)/report.py $(ARGS) --capsim $(CAPSIM) --figdir $(FIGDIR) --out $(REPORT) \
	  --preset $(PRESET) --preset-runs $(PRESETRUNS) --preset-figdir $(PRESETFIG)

# ----------------------------------------------------- reference outputs
# paper/reference/ (committed): the last full stage's report with its figures and tables, and for
# each mode the values of every table cell and claim (MODE/values.json, scripts/reference_values.py)
# with their noise floor (MODE/noise.json, scripts/noise_floor.py; D61). `make compare` checks a
# fresh stage against them and prints what moved; `make reference` keeps the current stage as the
# reference (scripts/keep_reference.py writes the commit and the machine beside it).
REFOUT     := reference
REF_VALUES := $(REFOUT)/$(MODE)/values.json
REF_NOISE  := $(REFOUT)/$(MODE)/noise.json
VALUES     := $(FIGDIR)/values.json

.PHONY: values compare noise-floor reference
values: $(VALUES)
$(VALUES): $(SCRIPTS)/reference_values.py $(COMMON) $(FIGDIR)/claims.json $(FIGDIR)/table1.tsv \
    $(FIGDIR)/table2.tsv $(PRESETFIG)/claims.json $(PRESETFIG)/table2.tsv
	$(PY) $(SCRIPTS)/reference_values.py --figdir $(FIGDIR) --preset $(PRESET) --mode $(MODE) --out $@

compare: $(VALUES)
	$(PY) $(SCRIPTS)/compare.py --mode $(MODE) --fresh $(VALUES) --reference $(REF_VALUES) --noise $(REF_NOISE)

# Two more stages (the twins), each as dear as the stage itself.
noise-floor: $(VALUES)
	$(MAKE) NOISE=mass values
	$(MAKE) NOISE=epsilon values
	@mkdir -p $(dir $(REF_NOISE))
	$(PY) $(SCRIPTS)/noise_floor.py --mode $(MODE) --base $(VALUES) \
	  --twins $(FIGDIR)-noise-mass/values.json $(FIGDIR)-noise-epsilon/values.json --out $(REF_NOISE)

# At the paper's resolution the floor comes from the readings' twins (scripts/stage_noise.py), not from
# two more stages: `make reference` keeps it beside the values.
reference: $(VALUES) $(REPORT).md $(if $(filter full,$(MODE)),$(FIGDIR)/readings-noise.json)
	$(PY) $(SCRIPTS)/keep_reference.py stage --mode $(MODE) --figdir $(FIGDIR) --preset $(PRESET) \
	  --report $(REPORT).md --runs $(RUNDIR) --preset-runs $(PRESETRUNS) --capsim $(CAPSIM) --out $(REFOUT)
ifeq ($(MODE),full)
	$(PY) $(SCRIPTS)/stage_noise.py --readings-noise $(FIGDIR)/readings-noise.json --values $(REF_VALUES) \
	  --preset $(PRESET) --out $(REF_NOISE)
	cp $(FIGDIR)/readings-noise.json $(FIGDIR)/readings-noise.md $(REFOUT)/$(MODE)/
endif

# The readings study alone as the reference's readings (reference/readings.*, its noise floor and the
# inverse reading), with the commit and binary that made it.
.PHONY: reference-readings
reference-readings: $(FIGDIR)/readings.md $(FIGDIR)/inverse.md
	$(PY) $(SCRIPTS)/keep_reference.py readings --figdir $(FIGDIR) --capsim $(CAPSIM) --out $(REFOUT)

# ------------------------------------------------------------ readings
# Which reading of the paper's gaps reproduces it (paper/readings.tsv,
# scripts/readings.py): the validation capsule, the r_max = 1.03 capsule and
# the empty shell under each reading, every claim, each reading's cost.
READING_SUMM := $(shell READINGS='$(READINGS)' $(PYTHON) -B -c "import sys; sys.path.insert(0, '$(SCRIPTS)'); import readings; print(' '.join(readings.run_targets('$(RUNDIR)')))")
READING_DEPS := $(SCRIPTS)/readings.py $(SCRIPTS)/reading_run.py readings.tsv $(REF)/claim_groups.tsv
# READINGS="plate-1 c0-1100-plate-1": only those (and the readings whose empty shell they use).
export READINGS
# READING_CAPSULES="V,B,E": those capsules only, the grid left out (scripts/readings.py).
export READING_CAPSULES

readings: $(FIGDIR)/readings.md

# The readings of an earlier study that this one does not run (READINGS= a selection) enter the table
# as recorded there (reference/readings-block0.tsv). At the paper's resolution the verdicts stand beside
# the readings' noise floor (readings-noise below; READINGS_NOISE= leaves it out).
RECORDED :=
ifeq ($(MODE),full)
  RECORDED := reference/readings-block0.tsv
  READINGS_NOISE ?= $(FIGDIR)/readings-noise.json
endif
$(FIGDIR)/readings.md $(FIGDIR)/readings.tsv &: $(READING_SUMM) $(READING_DEPS) $(SCRIPTS)/claims.py $(COMMON) $(CLAIMDATA) \
    $(RECORDED) $(READINGS_NOISE)
	$(PY) $(SCRIPTS)/readings.py $(ARGS) $(if $(RECORDED),--recorded $(RECORDED)) $(if $(READINGS_NOISE),--noise $(READINGS_NOISE)) \
	  --out $(FIGDIR)/readings

# The literal reading is the paper stage's own run.
$(RUNDIR)/readings/literal/%/summary.json: $(RUNDIR)/%/summary.json $(READING_DEPS)
	@$(PY) $(SCRIPTS)/reading_run.py $(CAPSIM) $(RUNDIR) literal/$* $(THREADS)

# A reading's run depends on its scene file (a preset's own, scenes/READING/NAME.ini, or the
# literal scenes/NAME.ini), on the reading's overrides (a stamp rewritten only when they change)
# and on the run options.
reading_of = $(firstword $(subst /, ,$(1)))
$(RUNDIR)/readings/%/summary.json: $$(wildcard scenes/$$*.ini) scenes/$$(notdir $$*).ini \
    $(RUNDIR)/readings/.sets/$$(call reading_of,$$*) $(SCRIPTS)/reading_run.py $(RUNDIR)/.run-options
	@echo "reading run $* ($(MODE)) ..."
	@$(PY) $(SCRIPTS)/reading_run.py --launch $(LAUNCH) $(CAPSIM) $(RUNDIR) $* $(THREADS) $(RUN_SETS)

.PRECIOUS: $(RUNDIR)/readings/.sets/%
$(RUNDIR)/readings/.sets/%: FORCE
	@mkdir -p $(@D)
	@$(PY) -c "import sys; sys.path.insert(0, '$(SCRIPTS)'); import readings; sys.stdout.write(readings.sets_stamp('$*'))" > $@.new
	@if cmp -s $@.new $@; then rm -f $@.new; else mv -f $@.new $@; fi

# The readings' noise floor (paper/PREREGISTRATION.md): twins of the validation and r_max = 1.03
# capsules under the literal and the best reading, three inputs times 1 + 1e-12 at 1 thread and the
# same inputs at 2 threads; scripts/readings_noise.py turns them into each claim's floor.
NOISE_READINGS := literal $(PRESET)
NOISE_CAPSULES := validation grid-kb4.67-rmax1.03
NOISE_TWINS    := mass epsilon density
twin_summ = $(foreach r,$(NOISE_READINGS),$(foreach c,$(NOISE_CAPSULES),$(RUNDIR)-noise-$(1)/readings/$(r)/$(c)/summary.json))
base_summ = $(foreach r,$(NOISE_READINGS),$(foreach c,$(NOISE_CAPSULES) empty-shell,$(RUNDIR)/readings/$(r)/$(c)/summary.json))
.PHONY: readings-noise readings-twins
readings-noise: $(FIGDIR)/readings-noise.json
readings-twins:
	$(foreach t,$(NOISE_TWINS) threads2,$(MAKE) NOISE=$(t) $(call twin_summ,$(t)) &&) true
$(FIGDIR)/readings-noise.json: $(call base_summ) $(SCRIPTS)/readings_noise.py $(SCRIPTS)/claims.py $(READING_DEPS) | readings-twins
	@mkdir -p $(@D)
	$(PY) $(SCRIPTS)/readings_noise.py $(ARGS) --readings $(NOISE_READINGS) --twins $(NOISE_TWINS) \
	  --threads-twin threads2 --out $@

# ------------------------------------------------------------ inverse reading
# kb and r_max free (scripts/inverse.py): `capsim design` on each kb 4.67 capsule of the best reading, at
# the stage's own lattice (the paper's; dL = 1.6 um with QUICK=1), eight runs a capsule; bounds wide enough
# for forces 4-40 x the literal ones. The searches rerun when these arguments change (the .args stamp).
INVERSE_SETS := $(RES_SET) --set run.end_displacement=0.75
INVERSE_ARGS := --free kb,r_max --bounds kb=1:500,r_max=1.01:1.6 --tolerance 0.05 --jobs 2 --max-runs 8 --noise-runs 0 $(INVERSE_SETS)
.PHONY: inverse
inverse: $(FIGDIR)/inverse.md
$(RUNDIR)/inverse/.args: FORCE
	@mkdir -p $(@D)
	@echo "$(INVERSE_ARGS)" > $@.new
	@if cmp -s $@.new $@; then rm -f $@.new; else mv -f $@.new $@; fi
$(RUNDIR)/inverse/V/design.json: scenes/$(PRESET)/validation.ini $(RUNDIR)/.run-options $(RUNDIR)/inverse/.args
	rm -rf $(@D) && mkdir -p $(dir $(@D))
	$(CAPSIM) design $< --target-peak-force 1.46e-3 --target-displacement 0.54 $(INVERSE_ARGS) -o $(@D) || test -f $@
$(RUNDIR)/inverse/B/design.json: scenes/$(PRESET)/grid-kb4.67-rmax1.03.ini $(RUNDIR)/.run-options $(RUNDIR)/inverse/.args
	rm -rf $(@D) && mkdir -p $(dir $(@D))
	$(CAPSIM) design $< --target-peak-force 0.54e-3 --target-displacement 0.45 $(INVERSE_ARGS) -o $(@D) || test -f $@
$(FIGDIR)/inverse.md: $(RUNDIR)/inverse/V/design.json $(RUNDIR)/inverse/B/design.json $(SCRIPTS)/inverse.py
	@mkdir -p $(@D)
	$(PY) $(SCRIPTS)/inverse.py --design V=$(RUNDIR)/inverse/V/design.json B=$(RUNDIR)/inverse/B/design.json \
	  --out $(FIGDIR)/inverse

# --------------------------------------------------------------- clean
clean:
	rm -rf $(FIGDIR) $(if $(filter quick,$(MODE)),$(REPORT).md $(REPORT).html)

clean-runs:
	rm -rf $(RUNDIR)

# --------------------------------------------------------- convergence
# Speed against error (docs/convergence.md, DEVIATIONS.md D50-D54):
# each numerical choice swept alone around the validation preset. Not part
# of `all`.
#   make -C paper QUICK=1 -j2 convergence      coarse capsule (dL = 1.6 um), 540 s of CPU, ~5 min on 2 idle cores
#   make -C paper -j2 convergence              paper resolution: about 3.5 h of CPU (dt = 1e-10 s, dL = 0.5 um)
#   make -C paper -j2 convergence-points P="base preset-fast"   some points only
#   make -C paper convergence-partial          figure and table from the points run so far
CONV_POINTS := $(SCRIPTS)/convergence_points.py
# (a RUNDIR given on the command line, e.g. an absolute one, gets its convergence runs beside it)
CONVDIR     := $(if $(filter runs%,$(RUNDIR)),$(patsubst runs%,runs-convergence%,$(RUNDIR)),$(RUNDIR)-convergence)
CONV_NAMES  := $(shell $(PYTHON) -B $(CONV_POINTS) --mode $(MODE) --names)
CONV_SUMM    = $(foreach p,$(1),$(CONVDIR)/$(p)/summary.json)
CONV_OUT    := $(FIGDIR)/convergence
CONV_ARGS    = --runs $(CONVDIR) --mode $(MODE) --out $(CONV_OUT) --capsim $(CAPSIM)

.PHONY: convergence convergence-points convergence-partial clean-convergence
.PRECIOUS: $(CONVDIR)/.sets/%

convergence: $(CONV_OUT).png
convergence-points: $(call CONV_SUMM,$(P))
convergence-partial: check-capsim
	$(PY) $(SCRIPTS)/convergence.py $(CONV_ARGS) --allow-missing

$(CONVDIR)/.run-options: check-capsim FORCE
	@mkdir -p $(CONVDIR)
	@printf '%s\n' "binary: $$($(CAPSIM) --version)" \
	  $(if $(filter 1,$(RERUN_ON_BINARY)),"sha256: $$(sha256sum < $(CAPSIM) | cut -d' ' -f1)") > $@.new
	@if cmp -s $@.new $@; then rm -f $@.new; else mv -f $@.new $@; echo "run options changed: $@"; fi

# The scene, the --set arguments and the scene's checksum of one point,
# rewritten only when they change (so an edited preset file re-runs).
$(CONVDIR)/.sets/%: FORCE
	@mkdir -p $(@D)
	@{ s=$$($(PY) $(CONV_POINTS) --mode $(MODE) --scene $*) && echo "$$s" && \
	  $(PY) $(CONV_POINTS) --mode $(MODE) --sets $* && sha256sum "$$s"; } > $@.new
	@if cmp -s $@.new $@; then rm -f $@.new; else mv -f $@.new $@; fi

$(CONVDIR)/%/summary.json: $(CONVDIR)/.sets/% $(CONVDIR)/.run-options
	@echo "convergence point $* ($(MODE)) ..."
	$(PY) $(SCRIPTS)/convergence_run.py --launch $(LAUNCH) --capsim $(CAPSIM) --threads $(THREADS) \
	  --scene "$$(sed -n 1p $<)" --sets-line "$$(sed -n 2p $<)" --out $(CONVDIR)/$*

$(CONV_OUT).png $(CONV_OUT).pdf $(CONV_OUT).md $(CONV_OUT).tsv &: $(SCRIPTS)/convergence.py $(wildcard ../presets/*.ini) $(CONV_POINTS) $(COMMON) $(call CONV_SUMM,$(CONV_NAMES))
	$(PY) $(SCRIPTS)/convergence.py $(CONV_ARGS)

clean-convergence:
	rm -rf $(CONVDIR) $(CONV_OUT).*

# ----------------------------------------------------------------- map
# The designer's map (scripts/map.py, docs/cluster.md): the validation capsule to 70 % of H0 over
# MAP_N x MAP_N points of kb (log-spaced over MAP_KB, N/m) and r_max (MAP_RMAX), each point one run
# through the launcher; rupture force, rupture displacement, fracture mode and release uniformity.
# Not part of `all`.
#   make -C paper QUICK=1 -j2 map                  3 x 3 at dL = 1.6 um
#   make -C paper LAUNCH=slurm -j400 map MAP_N=20  400 runs at the paper's resolution, on a cluster
.PHONY: map clean-map
MAP_N    ?= $(if $(filter 1,$(QUICK)),3,20)
MAP_KB   ?= 1:20
MAP_RMAX ?= 1.03:1.3
MAPDIR   := $(RUNDIR)/map
MAP_GRID := --n $(MAP_N) --kb $(MAP_KB) --rmax $(MAP_RMAX)
ifneq ($(filter map,$(MAKECMDGOALS)),)
  MAP_POINTS := $(shell $(PYTHON) -B $(SCRIPTS)/map.py --points $(MAP_GRID) || echo MAP-ERROR)
  ifneq ($(filter MAP-ERROR,$(MAP_POINTS)),)
    $(error the map's grid: see the map.py error above)
  endif
endif
MAP_OUT  := $(FIGDIR)/map-$(MAP_N)

map: $(MAP_OUT).png

$(MAPDIR)/%/summary.json: scenes/validation.ini $(SCRIPTS)/map.py $(RUNDIR)/.run-options
	@echo "map point $* ($(MODE), $(LAUNCH)) ..."
	@$(PY) $(SCRIPTS)/map.py --run $* --rundir $(MAPDIR) --capsim $(CAPSIM) --threads $(THREADS) \
	  --launch $(LAUNCH) -- $< $(RUN_SETS)

$(MAP_OUT).png $(MAP_OUT).pdf $(MAP_OUT).tsv &: $(foreach p,$(MAP_POINTS),$(MAPDIR)/$(p)/summary.json)
	$(PY) $(SCRIPTS)/map.py --plot --rundir $(MAPDIR) $(MAP_GRID) --mode $(MODE) --out $(MAP_OUT)

clean-map:
	rm -rf $(MAPDIR) $(FIGDIR)/map-*

# ------------------------------------------------- beyond the paper: theory and experiments
# capsim against shell theory (Reissner, the constant-volume membrane model) and against published
# single-capsule burst data across diameters (scripts/experiments.py: the points, each one run through
# the launcher; scripts/theory_compare.py: figures, table and the report's section; docs/theory.md).
# Uses the paper stage's validation runs of the literal reading and the preset and its empty shell too.
# Not part of `all`.
#   make -C paper QUICK=1 experiments              coarse points (CI)
#   make -C paper experiments                      the paper's spacing (the diameter series keep its
#                                                  particles per diameter)
.PHONY: experiments clean-experiments
EXPDIR     := $(RUNDIR)/experiments
EXP_SCRIPT := $(SCRIPTS)/experiments.py
EXP_POINTS := $(shell $(PYTHON) -B $(EXP_SCRIPT) --names --mode $(MODE))

experiments: $(EXP_OUT)/theory.md

# A point re-runs when its scene file, its overrides or the run options change (a stamp rewritten only
# then), not on every edit of the script.
.PRECIOUS: $(EXPDIR)/.sets/%
$(EXPDIR)/.sets/%: FORCE
	@mkdir -p $(@D)
	@{ $(PY) $(EXP_SCRIPT) --describe $* --mode $(MODE) && \
	  sha256sum "$$($(PY) $(EXP_SCRIPT) --scene $* --mode $(MODE))"; } > $@.new
	@if cmp -s $@.new $@; then rm -f $@.new; else mv -f $@.new $@; fi

$(EXPDIR)/%/summary.json: $(EXPDIR)/.sets/% $(RUNDIR)/.run-options
	@echo "experiments point $* ($(MODE), $(LAUNCH)) ..."
	@$(PY) $(EXP_SCRIPT) --run $* --rundir $(EXPDIR) --capsim $(CAPSIM) --threads $(THREADS) \
	  --launch $(LAUNCH) --mode $(MODE) -- $(RUN_SETS)

$(EXP_OUT)/theory.md $(EXP_OUT)/theory.tsv &: $(SCRIPTS)/theory_compare.py $(SCRIPTS)/shell_theory.py \
    $(EXP_SCRIPT) $(SCRIPTS)/claims.py $(COMMON) $(REF)/experiments.tsv \
    $(foreach p,$(EXP_POINTS),$(EXPDIR)/$(p)/summary.json) $(call summ,validation empty-shell) \
    $(PRESETRUNS)/validation/summary.json
	$(PY) $(SCRIPTS)/theory_compare.py --runs $(EXPDIR) --literal $(RUNDIR)/validation \
	  --preset $(PRESETRUNS)/validation --empty $(RUNDIR)/empty-shell --ref $(REF) --mode $(MODE) --out $(EXP_OUT)

clean-experiments:
	rm -rf $(EXPDIR) $(EXP_OUT)

# ---------------------------------------------------------------- dist
# The source archive of HEAD with its sha256 and a deposit's metadata, in ../dist/ (scripts/dist;
# refuses a tree with uncommitted changes).
.PHONY: dist
dist:
	$(PY) ../scripts/dist
