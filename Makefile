# SoftPair: the two commands a fresh machine needs are `make demo` and `make test`.
BUILD ?= build
JOBS ?= 2
# Debian packages the project uses (README: Dependencies).
DEB_PACKAGES := cmake g++ make libeigen3-dev libhdf5-dev libgsl-dev libgtest-dev libtoml11-dev gnuplot-nox hdf5-tools python3-h5py munge slurmctld slurmd slurm-client

.PHONY: all deps build test validate demo bench clean paper fig2-speed fig4-stability fig4-speed fig12-critical fig8 fig10 fig12 fig15 fig17 fig18 fig19 fig7-convergence

all: build

# Installs only what is missing (root on the project's machines; sudo otherwise).
deps:
	@missing=""; for p in $(DEB_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# Unit tests and the quick validation ladder.
test: build
	cd $(BUILD) && ctest --output-on-failure -j 1

# The full validation ladder (longer than CI).
validate: build
	$(BUILD)/softpair validate fluid --json > $(BUILD)/validate_fluid.json
	$(BUILD)/softpair validate membrane --json > $(BUILD)/validate_membrane.json
	$(BUILD)/softpair validate capsule-shear --json > $(BUILD)/validate_capsule_shear.json
	$(BUILD)/softpair validate shear-pair --json > $(BUILD)/validate_shear_pair.json
	$(BUILD)/softpair validate duct-migration --json > $(BUILD)/validate_duct_migration.json

# The main job on a shipped scene: one capsule in shear (HDF5 + CSV + plot),
# then the capsule-free duct profile.
demo: build
	rm -rf out/demo
	$(BUILD)/softpair run data/scenes/demo_capsule_shear.toml --out out/demo
	gnuplot -e "datafile='out/demo/capsule0.csv'; reffile='data/reference/capsule_shear/ramanujan_pozrikidis_1998_ca0.1.csv'; outfile='out/demo/deformation.png'; label='Ca = 0.1'" validation/capsule_shear/deformation.gp
	$(BUILD)/softpair duct --out out/demo
	gnuplot -e "datafile='out/demo/duct_profile.csv'; outfile='out/demo/duct_profile.png'" validation/fluid/duct_profile.gp
	@echo "demo: out/demo/series.h5, capsule0.csv, deformation.png, duct_profile.csv, duct_profile.png"

# Paper figures, one folder each under reproductions/ (README there): one
# mechanism for all, `softpair sweep` on the figure's sweep.toml.
#   make fig2 [RES=quick|default|fine|paper] [JOBS=2]   runs what is missing, then plots
#   [OUT=DIR] results elsewhere than data/results/figNN/RES; [ONLY=NAME,...] some rows
# On a Slurm cluster (reproductions/README.md, "On a cluster"):
#   make fig7 SCHEDULER=slurm [RES=paper] [SLURM_TIME=24:00:00] [SLURM_PARTITION=P]
#        [THREADS=8] [SLURM_SIGNAL=300] [SLURM_MAX_PARALLEL=N] [SLURM_ARGS='--account=x ...']
# submits the missing runs as one job array and returns; `make fig7` afterwards post-processes.
RES ?= default
SCHEDULER ?= local
THREADS ?= 1
SWEEP_ARGS = --tier $(RES) -j $(JOBS) $(if $(OUT),--out $(OUT)) $(if $(ONLY),--only $(ONLY))
ifeq ($(SCHEDULER),slurm)
SWEEP_ARGS += --submit slurm --threads $(THREADS) $(if $(SLURM_TIME),--slurm-time $(SLURM_TIME)) \
  $(if $(SLURM_PARTITION),--slurm-partition $(SLURM_PARTITION)) $(if $(SLURM_SIGNAL),--slurm-signal $(SLURM_SIGNAL)) \
  $(if $(SLURM_MAX_PARALLEL),--slurm-max-parallel $(SLURM_MAX_PARALLEL)) $(foreach a,$(SLURM_ARGS),--slurm-arg $(a))
else ifneq ($(SCHEDULER),local)
$(error SCHEDULER=$(SCHEDULER): give local (the default) or slurm)
endif
fig%: build
	$(BUILD)/softpair sweep reproductions/fig$(shell printf %02d '$*')/sweep.toml $(SWEEP_ARGS)

# Fig. 8 is drawn from Fig. 7's runs by its sweep's post-processing.
fig8: fig7 ; @:
# Figs. 10 and 12 are drawn from Fig. 9's runs (set A) by its sweep's post-processing.
fig10 fig12: fig9 ; @:
# Fig. 15 is drawn from Fig. 14's runs (set C).
fig15: fig14 ; @:
# Figs. 17-19 combine the pair-dynamics sets A (fig9), D (fig16) and C (fig14;
# its table is written once set A has run: reproductions/fig14/README.md).
fig17 fig18 fig19: fig9 fig16 fig14
	$(if $(filter slurm,$(SCHEDULER)),@echo "$@: plotted once the submitted runs have ended (make $@)",mkdir -p data/results/$@/$(RES) && cd data/results/$@/$(RES) && gnuplot -e "res='$(RES)'" ../../../../reproductions/$@/$@.gp)

# The convergence check that chooses Fig. 7's tier (reproductions/fig07/README.md).
fig7-convergence: build
	$(BUILD)/softpair sweep reproductions/fig07/convergence.toml -j $(JOBS)

# The Re_c = 100 stability map of the Fig. 4 scene (reproductions/fig04/README.md).
fig4-stability: build
	$(BUILD)/softpair sweep reproductions/fig04/stability.toml -j $(JOBS)

# Speed against accuracy of the Fig. 4 scene (reproductions/fig04/README.md): 8 runs, one core each.
fig4-speed: build
	$(BUILD)/softpair sweep reproductions/fig04/speed.toml -j $(JOBS)

# The single capsule's critical La from growth rates at the centreline (reproductions/fig12/critical_la.toml).
fig12-critical: build
	$(BUILD)/softpair sweep reproductions/fig12/critical_la.toml $(SWEEP_ARGS)

# The speed-accuracy study of the Fig. 2 scene (timed runs, one at a time, all threads).
fig2-speed: build
	$(BUILD)/softpair sweep reproductions/fig02/speed.toml -j 1

# The reproduction report, paper/README.md, from the committed summaries
# (paper/report.toml, paper/report.md.in); seconds; fails on a missing summary.
paper:
	/usr/bin/python3 paper/make_report.py

bench: build
	$(BUILD)/softpair bench --size 128 --precision fp64 --threads 2 --json
	$(BUILD)/softpair bench --size 128 --precision fp32 --threads 2 --json

clean:
	rm -rf $(BUILD)
