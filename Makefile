# tapsim: the user's entry point.
#   make figures [SCALE=paper]  runs (or the archive), analyses, fits, Figures 1-11, the report (README: scales)
#   make archive | verify       rebuild data/archive from the runs | re-simulate archived runs (VERIFY=all)
#   make test                   install missing Debian packages, build, run the test suite
#   make runs | analyses | report | figN | clean-figures   parts of the figure pipeline
#   make convergence            the artificial stopping thresholds tightened by 10 (data/convergence)
#   make bench | bench-analyse | bench-fit                 benchmarks (they print figures)
# Binaries are built by CMake into $(BUILD); run files go to $(RUNS_DIR);
# the figure layer is figures/figures.mk.

BUILD ?= build
JOBS  ?= 2
DEBIAN_PACKAGES := cmake g++ make libeigen3-dev libcgal-dev libgsl-dev \
                   nlohmann-json3-dev libsqlite3-dev doctest-dev gnuplot-nox \
                   libmpfr-dev sqlite3 xz-utils

.PHONY: all deps build test bench figures runs analyses clean

SCALE      ?= paper
SCENES_DIR ?= data/scenes
RUNS_DIR   ?= data/runs
LAUNCH     ?=
BIN        := $(BUILD)/bin
# The model version the scenes run under (engine/ModelVersion.h; a scene may
# name its own). The archive holds the paper scale under model 2, so the paper
# scale plans model 2 and `make figures` draws the archived runs; with
# MODEL=$(CURRENT_MODEL) SCALE=paper it plans the current model at the study's
# scale, which simulates every run (hours: README, "Scales"). The other
# scales run the current model.
CURRENT_MODEL := $(shell sed -n 's/.*kModelVersion = "\(.*\)";/\1/p' engine/ModelVersion.h)
MODEL_paper := tapsim-model-2
MODEL       ?= $(MODEL_$(SCALE))
PLAN_DIR   ?= $(BUILD)/plan/$(SCALE)$(if $(MODEL),-$(MODEL))
PLAN       := $(PLAN_DIR)/plan.mk
# The archive (data/archive/README.md) holds the paper scale; runs it holds
# are read from it, the others are simulated.
ARCHIVE_DIR_paper := data/archive
ARCHIVE_DIR       ?= $(ARCHIVE_DIR_$(SCALE))
ARCHIVE_UNPACKED  ?= $(BUILD)/archive/$(SCALE)
ARCHIVE_WORK      ?= $(BUILD)/archive-work/$(SCALE)

all: build

# Check first, install only what is missing (apt-get as root, else sudo).
deps:
	@missing=$$(for p in $(DEBIAN_PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; \
	  done); \
	if [ -n "$$missing" ]; then \
	  echo "deps: installing $$missing"; \
	  if [ "$$(id -u)" -eq 0 ]; then SUDO=; else SUDO=sudo; fi; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing >/dev/null || \
	  { echo "deps: could not install $$missing; install them and rerun" >&2; exit 1; }; \
	fi

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	@$(BUILD)/tests/engine_bench && tests/bench/compare_lammps.sh $(BUILD)

.PHONY: bench-fit
bench-fit: build
	@$(BUILD)/tests/fit/fit_bench figures/mlf_work_precision.tsv && gnuplot -e "out='figures/mlf_work_precision.png'" figures/mlf_work_precision.gp

.PHONY: bench-analyse
bench-analyse: build
	@$(BUILD)/tests/analysis/analysis_bench


# ---- the simulation DAG ----------------------------------------------------
# plan (stages/plan) writes one rule per run file, named by the hash of what
# determines the run; an existing run file is up to date by its name, so
# reruns follow content, never timestamps. Binaries are order-only
# prerequisites: rebuilding them reruns nothing unless the model version
# (part of every name) changes.
comma := ,
space := $(subst ,, )

ifneq ($(filter runs analyses fig% figures clean-figures report archive archive-entries verify verify-% convergence-table,$(MAKECMDGOALS)),)
include $(PLAN)
include figures/figures.mk
include figures/stopping.mk
$(info tapsim: SCALE=$(SCALE) under model $(or $(MODEL),$(CURRENT_MODEL))$(if $(ARCHIVE_DIR),$(if \
  $(filter-out $(CURRENT_MODEL),$(MODEL)), (the runs archived in $(ARCHIVE_DIR); the engine's current model \
  is $(CURRENT_MODEL), whose paper scale is not archived: SCALE=quick simulates it in about 45 min with -j2), \
  reading the runs archived in $(ARCHIVE_DIR) and simulating the rest)))
endif

SIMULATION_TOOLS := $(BIN)/settle $(BIN)/tap
ANALYSIS_TOOLS   := $(BIN)/analyse
ARCHIVE_TOOLS    := $(BIN)/archive

# Tools are built (by the phony `build`) before any rule uses them; rules
# name them as order-only prerequisites.
$(BIN)/%: build ;

# The plan is remade when a scene, what names the files or the archive changes.
$(PLAN): $(wildcard $(SCENES_DIR)/*.json data/scenes/*.json) stages/plan/main.cpp engine/ModelVersion.h \
         $(if $(ARCHIVE_DIR),$(wildcard $(ARCHIVE_DIR)/SHA256SUMS))
	@$(MAKE) --no-print-directory build
	@$(BIN)/plan --scale $(SCALE) --scenes $(SCENES_DIR) --out-dir $(PLAN_DIR) --runs-dir $(RUNS_DIR) \
	   $(if $(ARCHIVE_DIR),--archive-dir $(ARCHIVE_DIR)) $(if $(MODEL),--model $(MODEL))

# simulate(scene file, run index, run file, label): settle once, tap to the
# end (resuming a killed run from its last complete tap), then publish the
# run file under its final name; a half-done run stays RUN.db.part. Each
# attempt appends to RUN.db.log: when, the messages of settle, tap and
# LAUNCH (without LAUNCH on a terminal they stay there, with tap's progress),
# how it ended. A failure prints one line naming the run and its log.
define simulate
	@mkdir -p $(dir $(3))
	@echo "run  $(4)  -> $(3)"
	@log=$(3).log; exec 3>&2; echo "== $$(date -u +%FT%TZ) $(4), make on $$(hostname)" >> $$log; \
	 $(if $(LAUNCH),,[ -t 2 ] && echo "(its messages went to the terminal)" >> $$log ||) exec 2>> $$log; \
	 { test -f $(3).part || $(LAUNCH) $(BIN)/settle --scene $(1) --run $(2) --out $(3).part >> $$log; } && \
	 $(LAUNCH) $(BIN)/tap $(3).part >> $$log && mv $(3).part $(3) && echo "== done" >> $$log || \
	 { echo "== failed (exit status $$?)" >> $$log; echo "run  $(4)  FAILED, its log: $$log" >&3; exit 1; }
endef

# analyse_run(scene file, run file, stamp, label): the observables the
# scene's analysis settings ask for, into the run file's analysis tables; the
# stamp holds the digest of those tables.
define analyse_run
	@echo "analyse  $(4)"
	@$(BIN)/analyse $(2) --scene $(1)
	@$(BIN)/analyse $(2) --digest > $(3).tmp && mv $(3).tmp $(3)
endef

runs: $(PLANNED_RUNS)
	@echo "runs: all $(words $(PLANNED_RUNS)) runs of SCALE=$(SCALE) are complete"

analyses: $(PLANNED_ANALYSES)
	@echo "analyses: all $(words $(PLANNED_ANALYSES)) runs of SCALE=$(SCALE) are analysed"

# ---- convergence of the artificial rules ---------------------------------------
# The scenes of data/convergence (README, "Convergence"), quick scale unless
# CONVERGENCE_SCALE says otherwise: runs, analyses, fits, the table and its page.
CONVERGENCE_SCALE ?= quick
.PHONY: convergence
convergence:
	@$(MAKE) --no-print-directory convergence-table SCALE=$(CONVERGENCE_SCALE) SCENES_DIR=data/convergence \
	   PLAN_DIR=$(BUILD)/plan/convergence-$(CONVERGENCE_SCALE) ARCHIVE_DIR= MODEL= \
	   FIG_OUT=figures/convergence-$(CONVERGENCE_SCALE) FIG_WORK=$(BUILD)/figures/convergence-$(CONVERGENCE_SCALE) \
	   STOPPING_SCENES='$$(PLANNED_SCENES)'

# ---- the archive (data/archive/README.md) ------------------------------------
tap_list = $(subst $(space),$(comma),$(strip $(1)))

# unpack(entry.db.xz, file): an archive entry, ready for the figure tools.
define unpack
	@mkdir -p $(dir $(2))
	@xz -dc $(1) > $(2).tmp && mv $(2).tmp $(2)
endef

# pack_run(scene file, run file, entry, scene variable, run index, label): the
# archive entry of an analysed run, with the pore histograms and positions at
# the taps the figures read (figures/figures.mk, ARCHIVE_HISTOGRAMS_<scene>,
# ARCHIVE_POSITIONS_<scene>_<run>), compressed into the archive.
define pack_run
	@mkdir -p $(dir $(3)) $(ARCHIVE_DIR)/runs
	@echo "archive  $(6)"
	@$(BIN)/archive pack $(2) --scene $(1) --out $(3) --histogram-taps '$(call tap_list,$(ARCHIVE_HISTOGRAMS_$(4)))' \
	   --position-taps '$(call tap_list,$(ARCHIVE_POSITIONS_$(4)_$(5)))'
	@xz -9e -T1 -c $(3) > $(ARCHIVE_DIR)/runs/$(notdir $(3)).xz.tmp && mv $(ARCHIVE_DIR)/runs/$(notdir $(3)).xz.tmp $(ARCHIVE_DIR)/runs/$(notdir $(3)).xz
endef

# verify_run(entry.db.xz, run index, taps, label): re-simulate a run from its
# archived scene and seed up to `taps`, analyse it, compare bit for bit.
define verify_run
	@d=$(BUILD)/verify/$(notdir $(1)); rm -rf $$d && mkdir -p $$d && xz -dc $(1) > $$d/entry.db && \
	 $(BIN)/archive scene $$d/entry.db --out $$d/scene.json && \
	 $(BIN)/settle --scene $$d/scene.json --run $(2) --out $$d/run.db && $(BIN)/tap $$d/run.db --until $(3) && \
	 $(BIN)/analyse $$d/run.db --scene $$d/scene.json && \
	 if r=$$($(BIN)/archive compare $$d/entry.db $$d/run.db); then echo "verify   $(4), taps 0..$(3): $${r#*): }"; \
	 rm -rf $$d; else echo "verify   $(4), taps 0..$(3): $$r" >&2; exit 1; fi
endef

.PHONY: archive archive-entries verify
archive:
	@test -n "$(ARCHIVE_DIR)" || { echo "make archive: SCALE=$(SCALE) has no archive; the archive ($(ARCHIVE_DIR_paper)) holds SCALE=paper" >&2; exit 2; }
	@rm -rf $(ARCHIVE_WORK)
	@$(MAKE) --no-print-directory archive-entries
	@for f in $(ARCHIVE_DIR)/runs/*.db.xz; do [ -e "$$f" ] || continue; case " $(notdir $(PLANNED_ENTRIES)) " in \
	   *" $$(basename $$f .xz) "*) ;; *) echo "archive  removing $$f (no longer planned)"; rm -f $$f;; esac; done
	@rm -rf $(ARCHIVE_DIR)/scenes && mkdir -p $(ARCHIVE_DIR)/scenes && \
	 for s in $(PLANNED_SCENES); do cp $(PLAN_DIR)/$$s.json $(ARCHIVE_DIR)/scenes/; done
	@$(MAKE) --no-print-directory figures
	@rm -rf $(ARCHIVE_WORK)/fits && mkdir -p $(ARCHIVE_WORK)/fits && \
	 for k in $$(grep -rhoE '"cache_key": "[0-9a-f]{64}"' $(FIG_WORK) | grep -oE '[0-9a-f]{64}' | sort -u); do \
	   for f in $(ARCHIVE_DIR)/fits/$$k.json $(ARCHIVE_DIR)/fits/$$k.curve.tsv $(FIT_CACHE)/$$k.json $(FIT_CACHE)/$$k.curve.tsv; do \
	     [ ! -f $$f ] || cp $$f $(ARCHIVE_WORK)/fits/; done; done && \
	 rm -rf $(ARCHIVE_DIR)/fits && mv $(ARCHIVE_WORK)/fits $(ARCHIVE_DIR)/fits
	@$(BIN)/archive metadata --out-dir $(ARCHIVE_DIR) --entries $(ARCHIVE_DIR)/runs \
	   --commit "$$(git describe --always --dirty 2>/dev/null || echo unknown)" \
	   --date "$$(git log -1 --format=%cs 2>/dev/null || date -u +%F)" $(PLANNED_ENTRIES)
	@cd $(ARCHIVE_DIR) && find . -type f ! -name SHA256SUMS ! -name '*.tmp' | sed 's|^\./||' | LC_ALL=C sort | \
	   xargs sha256sum > SHA256SUMS.tmp && mv SHA256SUMS.tmp SHA256SUMS
	@echo "archive: $(words $(PLANNED_ENTRIES)) runs in $(ARCHIVE_DIR), $$(du -sb $(ARCHIVE_DIR) | cut -f1) bytes; largest file $$(find $(ARCHIVE_DIR) -type f -printf '%s\n' | sort -n | tail -1) bytes"
archive-entries: $(PLANNED_ENTRIES)

verify: $(if $(filter all,$(VERIFY)),$(VERIFY_ALL),$(VERIFY_SAMPLE))
	@test "$(ARCHIVED_RUNS)" -gt 0 || { echo "make verify: no archived runs for SCALE=$(SCALE) in '$(ARCHIVE_DIR)'" >&2; exit 2; }
	@cd $(ARCHIVE_DIR) && sha256sum -c --quiet SHA256SUMS && echo "verify: SHA256SUMS of $(ARCHIVE_DIR) match"
	@echo "verify: $(words $^) archived runs re-simulated from their seeds, every archived value identical"

clean:
	rm -rf $(BUILD)
