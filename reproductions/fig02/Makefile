# Fig. 2: a capsule pair in wall-bounded shear (paper §3.1, Table 1).
#   make              runs what is missing for the tier, then post-processes and plots
#   make -j2          independent runs side by side (one OpenMP thread each)
#   make RES=quick    tier: quick (CI, minutes) | default (2 cores, ~3/4 h) | fine (a = 8) | paper (a = 14.4, 180^3)
#   make FORCE=1      re-runs every scene of the tier (otherwise finished runs are reused)
#   make speed        the speed-accuracy study (sequential runs, 2 threads each, timed)
# Results: data/results/fig02/<tier>/ (runs, summary.json, figures).
ROOT := $(abspath ../..)
SOFTPAIR ?= $(ROOT)/build/softpair
RES ?= default
OUT := $(ROOT)/data/results/fig02/$(RES)
SCENE := $(CURDIR)/scenes/pair_shear.toml
REFERENCE := $(ROOT)/data/reference/shear_pair/doddi_bagchi_2008_fig8c_re3.csv

# Tiers: capsule radius a (lattice spacings) and mesh. numerics.max_mach in the
# scene keeps every tier at the paper's Mach number (tau <= 1).
ifeq ($(RES),quick)
  TIER := --set numerics.a=4.8 --set capsule.0.faces=1280 --set capsule.1.faces=1280 --set run.strain=24
else ifeq ($(RES),default)
  TIER := --set numerics.a=6.4 --set capsule.0.faces=1280 --set capsule.1.faces=1280
else ifeq ($(RES),fine)
  TIER := --set numerics.a=8 --set capsule.0.faces=1280 --set capsule.1.faces=1280
else ifeq ($(RES),paper)
  TIER :=
else
  $(error RES must be quick, default, fine or paper, not '$(RES)')
endif

RE_P := 0.125 0.375 0.575 0.75
VARIANTS := nh0 nh skalak
# Variants (Fig. 2a: neo-Hookean without and with bending; 2b: Skalak kappa_alpha = 2 with bending).
set_both = --set capsule.0.$(1) --set capsule.1.$(1)
VARIANT_nh0 := $(call set_both,kappa_b=0)
VARIANT_nh :=
VARIANT_skalak := $(call set_both,'law="skalak"') $(call set_both,kappa_alpha=2.0)
# The configuration of the digitised Doddi & Bagchi curve (its header: centres at
# (-4a, +0.2a) and (+4a, -0.2a)), for the quantitative comparison at Re_p = 0.75.
VARIANT_doddi := --set 'capsule.0.position=[4.0, 0.0, -0.2]' --set 'capsule.1.position=[-4.0, 0.0, 0.2]'

RUNS := $(foreach v,$(VARIANTS),$(foreach r,$(RE_P),$(v)_re$(r))) doddi_re0.75
DONE := $(foreach r,$(RUNS),$(OUT)/$(r)/done)

# One thread per run under make -j, all cores otherwise (results are bitwise the same).
# GNU make before 4.4 shows -j only to recipes (MAKEFLAGS holds a jobserver
# option or a "j" flag there), so the test runs in the recipe's shell.
THREADS = $$(case " $$MAKEFLAGS" in *jobserver*|*" -j"*|*" "[a-zA-Z]*j*) echo OMP_NUM_THREADS=1;; esac)

.PHONY: all runs plot speed force clean-tier
all: plot

ifeq ($(FORCE),1)
$(DONE): force
endif
force:

runs: $(DONE)

# A run dir with a checkpoint but no `done` was interrupted: resume it. A
# finished run drops its checkpoint (tens of MB) and keeps `done`; the scene is
# an order-only prerequisite, so a fresh clone's file times never trigger re-runs.
$(OUT)/%/done: | $(SCENE) $(SOFTPAIR)
	@variant=$(word 1,$(subst _re, ,$*)); re=$(word 2,$(subst _re, ,$*)); dir=$(OUT)/$*; \
	if [ -f $$dir/checkpoint.bin ] && [ "$(FORCE)" != 1 ]; then \
	  echo "resume $$dir"; env $(THREADS) $(SOFTPAIR) run --resume $$dir > $$dir/log.txt 2>&1 || { tail -3 $$dir/log.txt; exit 1; }; \
	else \
	  rm -rf $$dir; mkdir -p $(OUT); echo "run $$dir"; \
	  env $(THREADS) $(SOFTPAIR) run $(SCENE) --out $$dir $(TIER) --set flow.Re_p=$$re $(VARIANT_$(word 1,$(subst _re, ,$*))) > $(OUT)/$*.log 2>&1 \
	    || { tail -3 $(OUT)/$*.log; exit 1; }; mv $(OUT)/$*.log $$dir/log.txt; \
	fi; rm -f $$dir/checkpoint.bin; touch $@

$(OUT)/summary.json: $(DONE)
	$(SOFTPAIR) analyse shear-pair --out $(OUT) --reference $(REFERENCE) --reference-run doddi_re0.75 \
	  $(foreach r,$(RUNS),$(OUT)/$(r))

plot: $(OUT)/summary.json
	cd $(OUT) && gnuplot -e "res='$(RES)'" $(CURDIR)/fig02.gp
	@echo "fig02 ($(RES)): $(OUT)/fig02a.png fig02b.png fig02_lateral.png summary.json"

# Speed-accuracy study (issue 5, item 4): the Doddi & Bagchi case (Re_p = 0.75,
# neo-Hookean with bending, their start) at four resolutions and both precisions, one run at a
# time on 2 threads so that the wall times compare. The finest FP64 run is the reference.
SPEED_OUT := $(ROOT)/data/results/fig02/speed_accuracy
SPEED_A := 4 4.8 6.4 8
SPEED_RUNS := $(foreach a,$(SPEED_A),$(foreach p,fp64 fp32,a$(a)_$(p)))
# Sub-make with -j1: timed runs never share the cores.
speed:
	$(MAKE) -j1 $(SPEED_OUT)/speed_accuracy.json
	cd $(SPEED_OUT) && gnuplot $(CURDIR)/speed_accuracy.gp
	@echo "speed-accuracy: $(SPEED_OUT)/speed_accuracy.png, speed_accuracy.json"

$(SPEED_OUT)/%/done: | $(SCENE) $(SOFTPAIR)
	@a=$(patsubst a%,%,$(word 1,$(subst _, ,$*))); p=$(word 2,$(subst _, ,$*)); dir=$(SPEED_OUT)/$*; \
	rm -rf $$dir; mkdir -p $(SPEED_OUT); echo "run $$dir"; \
	OMP_NUM_THREADS=2 $(SOFTPAIR) run $(SCENE) --out $$dir --set numerics.a=$$a --set "numerics.precision=\"$$p\"" \
	  $(call set_both,faces=1280) $(VARIANT_doddi) --set flow.Re_p=0.75 --set run.strain=26 > $(SPEED_OUT)/$*.log 2>&1 \
	  || { tail -3 $(SPEED_OUT)/$*.log; exit 1; }; mv $(SPEED_OUT)/$*.log $$dir/log.txt; rm -f $$dir/checkpoint.bin; touch $@

$(SPEED_OUT)/speed_accuracy.json: $(foreach r,$(SPEED_RUNS),$(SPEED_OUT)/$(r)/done)
	$(SOFTPAIR) analyse speed-accuracy --out $(SPEED_OUT) --reference-run a8_fp64 --reference $(REFERENCE) \
	  $(foreach r,$(SPEED_RUNS),$(SPEED_OUT)/$(r))

clean-tier:
	rm -rf $(OUT)
