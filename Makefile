# tapsim: the user's entry point.
#   make figures [SCALE=paper]  runs (or the archive), analyses, fits, Figures 1-11, the report (paper/pipeline.md: scales)
#   make archive | verify       rebuild data/archive from the runs | check it, fit its fits again, re-simulate archived runs (VERIFY=all)
#   make archive-scenes ARCHIVE_SCENES=...  add finished scenes to an archive (a long rerun, scene by scene)
#   make test                   install what is missing (.ci/deps.sh), build, run the test suite
#   make test-fast              the unit tier of the tests (kernels, rules, fits, analysis on small inputs)
#   make runs | analyses | report | figN | clean-figures   parts of the figure pipeline
#   make convergence            the artificial stopping thresholds tightened by 10 (data/convergence)
#   make budget | budget-status  what each open choice does to the headline numbers (data/budget) | what of it is stored
#   make bench | bench-lammps | bench-analyse | bench-fit  benchmarks (they print figures)
# Binaries are built by CMake into $(BUILD); run files go to $(RUNS_DIR);
# the figure layer is figures/figures.mk.

BUILD ?= build
JOBS  ?= 2
# What the build and the figures need, and what the tests need besides, as
# .ci/deps.sh reads them: a Debian package CMake's configure looks for,
# PACKAGE:PROGRAM, a program on PATH, or PACKAGE%MODULE, a module Debian's
# python3 imports (the citation test's YAML readers). Only what is not found
# is installed.
BUILD_NEEDS := cmake g++ make libcgal-dev libgsl-dev nlohmann-json3-dev libsqlite3-dev doctest-dev \
               libmpfr-dev nettle-dev libcli11-dev gnuplot-nox:gnuplot xz-utils:xz
TEST_NEEDS  := sqlite3:sqlite3 munge:munged slurm-wlm:slurmctld slurm-wlm:slurmd slurm-wlm:srun \
               python3-yaml%yaml python3-ruamel.yaml%ruamel.yaml

.PHONY: all build test test-fast bench figures runs analyses clean
# A recipe that fails leaves no target behind that looks complete.
.DELETE_ON_ERROR:

SCALE      ?= paper
SCENES_DIR ?= data/scenes
RUNS_DIR   ?= data/runs
LAUNCH     ?=
BIN        := $(BUILD)/bin
# The model version the scenes run under (engine/ModelVersion.h; a scene may
# name its own). The archive holds the paper scale under MODEL_paper, so the
# paper scale plans that version and `make figures` draws the archived runs;
# when the current model moves past it, MODEL=$(CURRENT_MODEL) SCALE=paper
# plans the current model at the study's scale, which simulates every run
# (hours: paper/pipeline.md, "Scales"). The other scales run the current model.
CURRENT_MODEL := $(shell sed -n 's/.*kModelVersion = "\(.*\)";/\1/p' engine/ModelVersion.h)
MODEL_paper := tapsim-model-4
# The engine that simulates a model version: this build's for the current
# one; for a past one (engine/ModelVersion.h, kPastModels: one entry a line)
# the engine of its commit, built from git on first use (`make engine`).
model_commit = $(shell sed -n 's/.*{"$(1)", "\([0-9a-f]*\)".*/\1/p' engine/ModelVersion.h)
engine_build = $(BUILD)/engines/$(call model_commit,$(1))/build
engine_bin = $(if $(filter $(CURRENT_MODEL),$(1)),$(BIN),$(call engine_build,$(1))/bin)
simulation_tools = $(call engine_bin,$(1))/settle $(call engine_bin,$(1))/tap $(BIN)/runinfo
MODEL       ?= $(MODEL_$(SCALE))
PLAN_DIR   ?= $(BUILD)/plan/$(SCALE)$(if $(MODEL),-$(MODEL))
PLAN       := $(PLAN_DIR)/plan.mk
# The archive (data/archive/README.md) holds the paper scale; runs it holds
# are read from it, the others are simulated.
ARCHIVE_DIR_paper := data/archive
# The current model's paper scale while it is simulated, if it is not
# MODEL_paper, archived scene by scene (make archive-scenes) until it
# replaces data/archive (data/archive/README.md).
ARCHIVE_DIR_next  := data/archive-$(subst tapsim-,,$(CURRENT_MODEL))
ARCHIVE_DIR       ?= $(ARCHIVE_DIR_$(SCALE))
ARCHIVE_UNPACKED  ?= $(BUILD)/archive/$(SCALE)
# The entries packed from the local runs (the figures' inputs), per plan.
ARCHIVE_WORK      ?= $(PLAN_DIR)/entries
VERIFY_WORK       ?= $(BUILD)/verify/$(SCALE)

all: build

# The build: CMake's, once its sources change or a binary is missing, after
# .ci/deps.sh has checked (by this configure) what it needs. $(BUILD)/built
# marks a finished build, so the binaries are up to date by it: `make -n`
# lists only real work.
CONFIGURE    := cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
# (VERSION files: the fit's and the budget's, compiled in)
BUILD_INPUTS := CMakeLists.txt $(shell find engine fit stages tests -type f \( -name '*.cpp' -o -name '*.h' -o -name CMakeLists.txt \
                  -o -name VERSION \))
STAGE_BINS   := $(patsubst stages/%/main.cpp,$(BIN)/%,$(wildcard stages/*/main.cpp))
.PHONY: FORCE
$(BUILD)/built: $(BUILD_INPUTS) $(if $(filter-out $(wildcard $(STAGE_BINS)),$(STAGE_BINS)),FORCE)
	@.ci/deps.sh --configure '$(CONFIGURE)' $(BUILD_NEEDS)
	@cmake --build $(BUILD) -j $(JOBS)
	@touch $@
build: $(BUILD)/built

test: build
	@.ci/deps.sh $(TEST_NEEDS)
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The unit tier (CTest label `unit`, tests/CMakeLists.txt): under 30 s.
test-fast: build
	@ctest --test-dir $(BUILD) -L unit --output-on-failure -j $(JOBS)

# bench: this engine beside the engine of commit BENCH_BASE (built once from
# it), interleaved, about a minute (BENCH_LONG=1: 10 rounds); then the scaling
# in N. The base is model 4's engine before the one system description
# (issue 30: mixtures, periodic sides, a rough floor), whose cost for today's
# scenes it measures. bench-lammps: the tap cycle in LAMMPS beside ours
# (about 15 min).
BENCH_BASE := eeb40e60e39eadfb482895e27c79c05c0ccd57be
.PHONY: bench-lammps
bench: build $(BUILD)/engines/$(BENCH_BASE)/build/tests/engine_bench
	@tests/bench/side_by_side.sh $(BUILD)/tests/engine_bench $(BUILD)/engines/$(BENCH_BASE)/build/tests/engine_bench \
	   $(if $(BENCH_LONG),--long)
	@$(BUILD)/tests/engine_bench --scaling
bench-lammps: build
	@tests/bench/compare_lammps.sh $(BUILD)

# ---- engines of past model versions -----------------------------------------
# `make engine MODEL=tapsim-model-3` builds the engine of a past model version
# from its commit (the git history of this clone) into build/engines/<commit>;
# the simulation rules and `make verify` use it for the scenes of that version.
.PHONY: engine
engine:
	@test -n "$(call model_commit,$(MODEL))" || { echo "make engine: MODEL=$(MODEL) is not a past model version \
	  (engine/ModelVersion.h lists them; the current one, $(CURRENT_MODEL), is built by make build)" >&2; exit 2; }
	@$(MAKE) --no-print-directory $(call engine_bin,$(MODEL))/tap
$(BUILD)/engines/%/build/bin/settle $(BUILD)/engines/%/build/bin/tap $(BUILD)/engines/%/build/tests/engine_bench:
	@git cat-file -e $*^{commit} 2>&1 || { echo "engine $*: not a commit of this checkout's history: \
	   build the engines of past model versions from a clone of the repository" >&2; exit 2; }; \
	 echo "engine   commit $$(echo $* | cut -c1-12) (engine/ModelVersion.h), once, into $(BUILD)/engines/$* (a few minutes)"; \
	 rm -rf $(BUILD)/engines/$* && mkdir -p $(BUILD)/engines/$*/src && \
	 git archive $* | tar -x -C $(BUILD)/engines/$*/src && \
	 cmake -S $(BUILD)/engines/$*/src -B $(BUILD)/engines/$*/build -DCMAKE_BUILD_TYPE=Release >/dev/null && \
	 cmake --build $(BUILD)/engines/$*/build -j $(JOBS) --target settle tap engine_bench >/dev/null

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
# The suffix of a temporary file of this make: its process id, so that two
# makes at once in one tree write their own temporaries and rename them into
# place (the same on every line of a recipe).
tmp := $(shell echo $$PPID).tmp

# (the budget's own goals, which `make budget` and `make budget-status` call)
BUDGET_GOALS := budget-page budget-shifts budget-stored
ifneq ($(filter runs analyses fig% figures clean-figures report archive archive-entries archive-index archive-fits archive-scenes verify-% check-table system-figure arches-tables $(BUDGET_GOALS),$(MAKECMDGOALS)),)
include $(PLAN)
include figures/figures.mk
include figures/stopping.mk
ifneq ($(filter system-figure,$(MAKECMDGOALS)),)
include figures/system.mk
endif
ifneq ($(filter arches-tables,$(MAKECMDGOALS)),)
include figures/arches.mk
endif
ifneq ($(filter $(BUDGET_GOALS),$(MAKECMDGOALS)),)
include figures/budget.mk
endif
current_paper = $(if $(filter $(CURRENT_MODEL),$(MODEL_paper)),archived in $(ARCHIVE_DIR_paper),$(if \
  $(wildcard $(ARCHIVE_DIR_next)/SHA256SUMS),archived scene by scene in $(ARCHIVE_DIR_next) while it is simulated \
  (data/archive/README.md),not archived))
# (said once a plan is there: of a SCALE or scenes plan refuses, plan's message is the first word)
$(if $(wildcard $(PLAN)),$(info tapsim: SCALE=$(SCALE) under model $(or $(MODEL),$(CURRENT_MODEL))$(if $(ARCHIVE_DIR),$(if \
  $(wildcard $(ARCHIVE_DIR)),$(if \
  $(filter-out $(CURRENT_MODEL),$(MODEL)), (the runs archived in $(ARCHIVE_DIR); the engine's current model \
  is $(CURRENT_MODEL), whose paper scale is $(current_paper): SCALE=quick simulates it in about 15 min with \
  -j2),$(comma) reading the runs archived in $(ARCHIVE_DIR) and simulating the rest),$(comma) $(ARCHIVE_DIR) \
  does not exist (no archive yet): every run is simulated))))
endif

ANALYSIS_TOOLS   := $(BIN)/analyse
ARCHIVE_TOOLS    := $(BIN)/archive

# Tools are built (by $(BUILD)/built) before any rule uses them; a rule
# that names one is remade when it is newer (a change that relinked it).
$(BIN)/%: | $(BUILD)/built ;

# quote(text): one shell word holding exactly `text`.
quote = '$(subst ','\'',$(1))'

# The plan is remade when a scene, what names the files or the archive changes.
# Its folders reach it quoted: plan refuses a name Make or the shell would read.
# A scene file whose name Make cannot hold as a prerequisite (a space, ':' or
# ';') is none; the folder is, so adding that file replans, and plan refuses it.
# (data/scenes: the scene files others extend.)
SCENE_FILES := $(foreach f,$(wildcard $(SCENES_DIR)/*.json data/scenes/*.json),$(if $(findstring :,$(f))$(findstring ;,$(f)),,$(wildcard $(f))))
# The plan's options are a prerequisite too (PLAN_DIR/plan.args, rewritten
# only when they change): another RUNS_DIR or ARCHIVE_DIR on the command line
# replans. An ARCHIVE_DIR that does not exist yet (a new model's archive,
# data/archive/README.md) is left out, and replans when it is made.
PLAN_ARGS = --scale $(call quote,$(SCALE)) --scenes $(call quote,$(SCENES_DIR)) --out-dir $(call quote,$(PLAN_DIR)) \
  --runs-dir $(call quote,$(RUNS_DIR)) $(if $(wildcard $(ARCHIVE_DIR)),--archive-dir $(call quote,$(ARCHIVE_DIR))) \
  $(if $(MODEL),--model $(call quote,$(MODEL)))
.PHONY: plan-args
$(PLAN_DIR)/plan.args: plan-args
	@mkdir -p $(dir $@) && printf '%s\n' $(PLAN_ARGS) > $@.$(tmp) && { cmp -s $@.$(tmp) $@ && rm $@.$(tmp) || mv $@.$(tmp) $@; }
$(PLAN): $(wildcard $(SCENES_DIR)) $(SCENE_FILES) stages/plan/main.cpp stages/common/RunName.cpp engine/ModelVersion.h \
         $(if $(ARCHIVE_DIR),$(wildcard $(ARCHIVE_DIR)/SHA256SUMS)) $(PLAN_DIR)/plan.args
	@$(MAKE) --no-print-directory build
	@$(BIN)/plan $(PLAN_ARGS)

# simulate(scene file, run index, run file, label, model version): settle once, tap to the
# end (resuming a killed run from its last complete tap), then publish the
# run file under its final name; a half-done run stays RUN.db.part, and is
# resumed only if it is this run (`runinfo --name` gives the name it was
# planned under; another scene's, run index's or model version's is refused
# with exit status 2). Each attempt appends to RUN.db.log: when, the messages
# of settle, tap and LAUNCH (without LAUNCH on a terminal they stay there, with
# tap's progress), how it ended. LAUNCH is read by the shell when a step runs
# (`launch`), so a LAUNCH the shell cannot read fails that run like any other
# failure. A failure prints one line naming the run and its log.
define simulate
	@mkdir -p $(dir $(3))
	@echo "run  $(4)  -> $(3)"
	@log=$(3).log; exec 3>&2; echo "== $$(date -u +%FT%TZ) $(4), make on $$(hostname)" >> $$log; \
	 if [ -e $(3).part ] && [ "$$($(BIN)/runinfo $(3).part --name 2>> $$log)" != $(notdir $(basename $(3))) ]; then \
	   msg="run  $(4)  FAILED, its log: $$log: $(3).part is not the run $(notdir $(basename $(3))) (another scene, run index or model version, or no run file: runinfo $(3).part); delete it (rm $(3).part) and run make again"; \
	   echo "== $$msg" >> $$log; echo "$$msg" >&3; exit 2; fi; \
	 launcher=$(call quote,$(LAUNCH)); launch() ( eval "$$launcher \"\$$@\"" ); \
	 $(if $(LAUNCH),,[ -t 2 ] && echo "(its messages went to the terminal)" >> $$log ||) exec 2>> $$log; \
	 { test -f $(3).part || launch $(call engine_bin,$(5))/settle --scene $(1) --run $(2) --out $(3).part >> $$log; } && \
	 launch $(call engine_bin,$(5))/tap $(3).part >> $$log && mv $(3).part $(3) && echo "== done" >> $$log || \
	 { echo "== failed (exit status $$?)" >> $$log; echo "run  $(4)  FAILED, its log: $$log" >&3; exit 1; }
endef

# analyse_run(scene file, run file, analysis file, label): the observables the
# scene's analysis settings ask for, into an analysis file of their own (the
# run file is only read, so scenes analysing one run differently share it).
define analyse_run
	@echo "analyse  $(4)"
	@$(BIN)/analyse $(2) --scene $(1) --out $(3)
endef

runs: $(PLANNED_RUNS)
	@echo "runs: all $(words $(PLANNED_RUNS)) runs of SCALE=$(SCALE) are complete"

analyses: $(PLANNED_ANALYSES)
	@echo "analyses: all $(words $(PLANNED_ANALYSES)) runs of SCALE=$(SCALE) are analysed"

# ---- convergence of the artificial rules; the engine against the previous one ----
# `make convergence`: the scenes of data/convergence (paper/pipeline.md, "Convergence"):
# each artificial threshold tightened by 10. `make core-check`: the scenes of
# data/core-check, 16 runs of grains A at 3 % and B at 0.5 % under this
# engine and under the previous model version's (the same physics, the same
# seeds). Quick scale unless CONVERGENCE_SCALE says otherwise: runs,
# analyses, fits, the stopping table and its page, paper/<set>-<scale>.md.
CONVERGENCE_SCALE ?= quick
.PHONY: convergence core-check
convergence core-check:
	@$(MAKE) --no-print-directory check-table CHECK_SET=$@ SCALE=$(CONVERGENCE_SCALE) SCENES_DIR=data/$@ \
	   PLAN_DIR=$(BUILD)/plan/$@-$(CONVERGENCE_SCALE) ARCHIVE_DIR= MODEL= \
	   FIG_OUT=figures/$@-$(CONVERGENCE_SCALE) FIG_WORK=$(BUILD)/figures/$@-$(CONVERGENCE_SCALE) \
	   STOPPING_SCENES='$$(PLANNED_SCENES)'

# ---- beyond the study's system ------------------------------------------------
# `make system`: the scenes of data/system (figures/system.mk): grains A at
# 3 % as the study's equal disks between walls on a flat floor, beside a size
# mixture, periodic sides and a rough floor; runs, analyses, fits and
# figures/system-$(SYSTEM_SCALE)/system.png and tap.gif (one tap of the
# mixture filmed). Smoke scale (100 taps, one run each, the scale of
# data/scenes: about a minute) unless SYSTEM_SCALE says otherwise; the paper
# scale reads the study's system from the archive and simulates 8 runs of
# 500 taps of each other (about 20 CPU minutes).
SYSTEM_SCALE ?= smoke
.PHONY: system
system:
	@$(MAKE) --no-print-directory system-figure SCALE=$(SYSTEM_SCALE) SCENES_DIR=data/system \
	   PLAN_DIR=$(BUILD)/plan/system-$(SYSTEM_SCALE) ARCHIVE_DIR=$(ARCHIVE_DIR_$(SYSTEM_SCALE)) MODEL= \
	   FIG_OUT=figures/system-$(SYSTEM_SCALE) FIG_WORK=$(BUILD)/figures/system-$(SYSTEM_SCALE)

# ---- how long an arch lives ---------------------------------------------------
# `make arches`: the scenes of data/arches (figures/arches.mk): grains A at
# 0.1, 0.5, 1 and 3 %, analysed for arches at every tap; how the arches of
# each tap of the second half live on at the next, for the claims table's
# C10. The paper scale (the default: 8 runs of 100 taps each, about 5 CPU
# minutes) writes figures/arches-paper/ (committed: the report's claims read
# it; the runs are not archived, `make arches` makes them again).
ARCHES_SCALE ?= paper
.PHONY: arches
arches:
	@$(MAKE) --no-print-directory arches-tables SCALE=$(ARCHES_SCALE) SCENES_DIR=data/arches \
	   PLAN_DIR=$(BUILD)/plan/arches-$(ARCHES_SCALE) ARCHIVE_DIR= MODEL= \
	   FIG_OUT=figures/arches-$(ARCHES_SCALE) FIG_WORK=$(BUILD)/figures/arches-$(ARCHES_SCALE)

# ---- the uncertainty budget ---------------------------------------------------
# `make budget`: the scenes of data/budget (paper/pipeline.md, "The uncertainty budget"):
# every headline number's shift by each choice the study leaves open, with
# its paired error (figures/budget.mk), as paper/budget-$(BUDGET_SCALE).md
# and figures/budget-$(BUDGET_SCALE)/budget.png. At the paper scale it reads
# the bases from the archive, and keeps every result it computes in
# figures/budget-$(BUDGET_SCALE)/shifts (committed): only what a change
# touches is computed again, and only its runs simulated (a window choice
# analyses the runs again, so it simulates its scenes' runs: about 40 CPU
# min for the 48 runs of grains B). `make budget-status` lists what is stored
# and what was made by older versions of the fits or the budget (fit/VERSION,
# stages/budget/VERSION), which BUDGET_RECOMPUTE=code makes again.
BUDGET_SCALE ?= paper
.PHONY: budget budget-status
# (built first: the budget's fragment asks budget what its store holds)
budget budget-status: build
	@$(MAKE) --no-print-directory $(if $(filter budget,$@),budget-page,budget-stored) SCALE=$(BUDGET_SCALE) SCENES_DIR=data/budget \
	   PLAN_DIR=$(BUILD)/plan/budget-$(BUDGET_SCALE) ARCHIVE_DIR=$(ARCHIVE_DIR_$(BUDGET_SCALE)) MODEL= \
	   FIG_OUT=figures/budget-$(BUDGET_SCALE) FIG_WORK=$(BUILD)/figures/budget-$(BUDGET_SCALE)

# ---- the archive (data/archive/README.md) ------------------------------------
# comma_list(words): the words joined by commas (tap lists, scene lists)
comma_list = $(subst $(space),$(comma),$(strip $(1)))

# unpack_sh(entry.db.xz, file): shell commands that check an archive entry
# against its line in SHA256SUMS (exit status 2 if it is not listed or differs)
# and only then decompress it to `file`. Every reading of an entry goes
# through them.
unpack_sh = (cd $(ARCHIVE_DIR) && grep -qxF "$$(sha256sum runs/$(notdir $(1)))" SHA256SUMS) || \
  { echo "$(1): not the file $(ARCHIVE_DIR)/SHA256SUMS lists (damaged, changed or unlisted): restore it (git checkout -- $(1)) or check the archive (make verify)" >&2; exit 2; }; \
  xz -dc $(1) > $(2).$(tmp) && mv $(2).$(tmp) $(2)

# unpack(entry.db.xz, file): an archive entry, ready for the figure tools.
define unpack
	@mkdir -p $(dir $(2))
	@$(call unpack_sh,$(1),$(2))
endef

# pack_run(scene file, run file, analysis file, entry, scene variable, run
# index, label): the entry of an analysed run, what the figures read and the
# archive keeps: the per-tap observables, with the pore histograms and
# positions only at the taps the figures read (figures/figures.mk,
# ARCHIVE_HISTOGRAMS_<scene>, ARCHIVE_POSITIONS_<scene>_<run>).
define pack_run
	@mkdir -p $(dir $(4))
	@echo "pack     $(7)"
	@$(BIN)/archive pack $(2) --analysis $(3) --scene $(1) --out $(4) \
	   --histogram-taps '$(call comma_list,$(ARCHIVE_HISTOGRAMS_$(5)))' --position-taps '$(call comma_list,$(ARCHIVE_POSITIONS_$(5)_$(6)))'
endef

# An entry compressed for the archive, into $(ARCHIVE_WORK)/runs; `archive-index`
# and `archive-scenes` move them into the archive with their checksums.
compressed = $(foreach e,$(1),$(dir $(e))runs/$(notdir $(e)).xz)
# The planned entries the archive does not hold yet: only these are packed and
# compressed; an archived entry is kept as it is (its checksum, which `plan`
# checked, unchanged), so that re-indexing an archive re-packs nothing.
UNARCHIVED_ENTRIES = $(foreach e,$(PLANNED_ENTRIES),$(if $(wildcard $(ARCHIVE_DIR)/runs/$(notdir $(e)).xz),,$(e)))
# What the figures read of every planned run, decompressed: its archived
# entry unpacked, or the entry packed from its run.
PLANNED_INPUTS = $(foreach s,$(PLANNED_SCENES),$(RUNS_$(call var,$(s))))
$(ARCHIVE_WORK)/runs/%.db.xz: | $(ARCHIVE_WORK)/%.db
	@mkdir -p $(dir $@)
	@xz -9e -T1 -c $(ARCHIVE_WORK)/$*.db > $@.$(tmp) && mv $@.$(tmp) $@

# verify_run(entry.db.xz, run index, taps, label, model version): re-simulate
# a run from its archived scene and seed up to `taps` with the engine of its
# model version, analyse it, compare bit for bit.
define verify_run
	@d=$(VERIFY_WORK)/$(notdir $(1)); rm -rf $$d && mkdir -p $$d && { $(call unpack_sh,$(1),$$d/entry.db); } && \
	 $(BIN)/archive scene $$d/entry.db --out $$d/scene.json && \
	 $(call engine_bin,$(5))/settle --scene $$d/scene.json --run $(2) --out $$d/run.db && \
	 $(call engine_bin,$(5))/tap $$d/run.db --until $(3) && \
	 $(BIN)/analyse $$d/run.db --scene $$d/scene.json && \
	 if r=$$($(BIN)/archive compare $$d/entry.db $$d/run.db); then echo "verify   $(4), taps 0..$(3): $${r#*): }"; \
	 rm -rf $$d; else echo "verify   $(4), taps 0..$(3): $$r" >&2; exit 1; fi
endef

.PHONY: archive archive-entries archive-index verify verify-runs
archive:
	@test -n "$(ARCHIVE_DIR)" || { echo "make archive: SCALE=$(SCALE) has no archive; the archive ($(ARCHIVE_DIR_paper)) holds SCALE=paper" >&2; exit 2; }
	@rm -rf $(ARCHIVE_WORK)
	@$(MAKE) --no-print-directory archive-entries
	@$(MAKE) --no-print-directory figures
	@$(call collect_fits,$(FIG_WORK))
	@$(MAKE) --no-print-directory archive-index
	@$(MAKE) --no-print-directory report

# archive-index: the packed entries ($(ARCHIVE_WORK)/runs) and fits
# ($(ARCHIVE_WORK)/fits, if `archive` collected them) into the archive, the
# entries no scene plans any longer out of it, then the scenes, the metadata
# and SHA256SUMS. Until it runs the archive is left as it was.
archive-index: archive-entries $(PLANNED_INPUTS)
	@test -n "$(ARCHIVE_DIR)" || { echo "make archive-index: SCALE=$(SCALE) has no archive" >&2; exit 2; }
	@mkdir -p $(ARCHIVE_DIR)/runs && for f in $(ARCHIVE_WORK)/runs/*.db.xz; do [ ! -e "$$f" ] || mv $$f $(ARCHIVE_DIR)/runs/; done
	@for f in $(ARCHIVE_DIR)/runs/*; do [ -e "$$f" ] || continue; case " $(notdir $(PLANNED_ENTRIES)) " in \
	   *" $$(basename $$f .xz) "*) ;; *) echo "archive  removing $$f (no longer planned)"; rm -f $$f;; esac; done
	@[ ! -d $(ARCHIVE_WORK)/fits ] || { rm -rf $(ARCHIVE_DIR)/fits && mv $(ARCHIVE_WORK)/fits $(ARCHIVE_DIR)/fits; }
	@rm -rf $(ARCHIVE_DIR)/scenes && mkdir -p $(ARCHIVE_DIR)/scenes && \
	 for s in $(PLANNED_SCENES); do cp $(PLAN_DIR)/$$s.json $(ARCHIVE_DIR)/scenes/; done
	@$(BIN)/archive metadata --out-dir $(ARCHIVE_DIR) --entries $(ARCHIVE_DIR)/runs \
	   --commit "$$(git describe --always --dirty 2>/dev/null || echo unknown)" \
	   --date "$$(git log -1 --format=%cs 2>/dev/null || date -u +%F)" $(PLANNED_INPUTS)
	@$(write_sums)
	@echo "archive: $(words $(PLANNED_ENTRIES)) runs in $(ARCHIVE_DIR), $$(du -sb $(ARCHIVE_DIR) | cut -f1) bytes; largest file $$(find $(ARCHIVE_DIR) -type f -printf '%s\n' | sort -n | tail -1) bytes"
archive-entries: $(call compressed,$(UNARCHIVED_ENTRIES))

# collect_fits(work folder): the fits the figures drawn there read (the
# cache keys of their fit results), from the archive's fits/ or FIT_CACHE,
# into $(ARCHIVE_WORK)/fits.
collect_fits = rm -rf $(ARCHIVE_WORK)/fits && mkdir -p $(ARCHIVE_WORK)/fits && \
  for k in $$(grep -rhoE '"cache_key": "[0-9a-f]{64}"' $(1) | grep -oE '[0-9a-f]{64}' | sort -u); do \
    for f in $(ARCHIVE_DIR)/fits/$$k.json $(ARCHIVE_DIR)/fits/$$k.curve.tsv $(FIT_CACHE)/$$k.json $(FIT_CACHE)/$$k.curve.tsv; do \
      [ ! -f $$f ] || cp $$f $(ARCHIVE_WORK)/fits/; done; done

# archive-fits: the archive's fits made again by the current fit code, its
# runs, scenes and metadata left as they are. The fit version (fit/VERSION,
# bumped when a fit's numbers can change) names every cached fit, so after a
# bump, or a new fit of the figures, a fresh clone's `make figures` finds
# those fits missing from the archive and makes them (about 20 min for all;
# pipeline_paper_figures fails on it). The figures are drawn,
# the fits they read replace the archive's, SHA256SUMS is rewritten and the
# report, which cites it, remade: commit data/archive, figures/paper and
# paper/paper.md.
.PHONY: archive-fits
archive-fits:
	@test -n "$(ARCHIVE_DIR)" || { echo "make archive-fits: SCALE=$(SCALE) has no archive; the archive ($(ARCHIVE_DIR_paper)) holds SCALE=paper" >&2; exit 2; }
	@$(MAKE) --no-print-directory figures
	@$(call collect_fits,$(FIG_WORK))
	@rm -rf $(ARCHIVE_DIR)/fits && mv $(ARCHIVE_WORK)/fits $(ARCHIVE_DIR)/fits
	@$(write_sums)
	@echo "archive: $$(ls $(ARCHIVE_DIR)/fits | grep -c '\.json$$') fits in $(ARCHIVE_DIR)/fits, SHA256SUMS rewritten"
	@$(MAKE) --no-print-directory report

# write_sums: SHA256SUMS of every other file of the archive, written whole.
write_sums = cd $(ARCHIVE_DIR) && find . -type f ! -name SHA256SUMS ! -name '*.tmp' | sed 's|^\./||' | LC_ALL=C sort | \
  xargs sha256sum > SHA256SUMS.$(tmp) && mv SHA256SUMS.$(tmp) SHA256SUMS

# archive-scenes: the entries of the finished scenes ARCHIVE_SCENES into the
# archive, the other entries left as they are, with SHA256SUMS: a long rerun
# is archived (and committed) scene by scene, and `plan` reads those runs
# from it instead of simulating them. `make archive` then rebuilds it whole
# (metadata, fits, scenes; entries no scene plans removed).
.PHONY: archive-scenes
archive-scenes: $(foreach s,$(ARCHIVE_SCENES),$(call compressed,$(ENTRIES_$(call var,$(s)))))
	@test -n "$(ARCHIVE_DIR)" -a -n "$(ARCHIVE_SCENES)" || { echo "make archive-scenes: name the archive (ARCHIVE_DIR) and \
	   the finished scenes (ARCHIVE_SCENES='A-xi3 ...')" >&2; exit 2; }
	@mkdir -p $(ARCHIVE_DIR)/runs && for f in $(ARCHIVE_WORK)/runs/*.db.xz; do [ ! -e "$$f" ] || mv $$f $(ARCHIVE_DIR)/runs/; done
	@$(write_sums)
	@echo "archive: $(ARCHIVE_SCENES) in $(ARCHIVE_DIR), now $$(ls $(ARCHIVE_DIR)/runs | wc -l) entries, $$(du -sb $(ARCHIVE_DIR) | cut -f1) bytes"

# verify: first every check of the archive that is cheap (`archive check`:
# SHA256SUMS complete and matching, the RO-Crate's checksums, every entry's
# name against its content and every table holding its taps, every cached
# fit a fit result named by its key), before anything is planned from it;
# then (verify-fits) every fit the report draws, made again from the archived
# runs by the figure rules without the archive's fits and compared with them
# (`archive fits`: minutes at the paper scale); then (verify-runs) the
# re-simulated runs: a sample (the first run of each scene up to its
# smoke-scale taps) or, with VERIFY=all, every run in full. Its last lines say
# what was made again and what rests on checksums only.
VERIFIED_all = all $(words $(VERIFY_ALL)) archived runs of the planned scenes re-simulated in full from their seeds: \
  every archived value, results digest and analysis digest identical
VERIFIED_sample = $(words $(VERIFY_SAMPLE)) of $(ARCHIVED_RUNS) archived runs re-simulated from their seeds (the first \
  run of each scene, up to its smoke-scale taps): every archived value at those taps identical; the other runs and \
  taps are checked by their checksums only (make verify VERIFY=all re-simulates every run in full)
VERIFY_FITS = $(VERIFY_WORK)/fits
verify: | $(ARCHIVE_TOOLS)
	@test -n "$(ARCHIVE_DIR)" || { echo "make verify: SCALE=$(SCALE) has no archive; the archive ($(ARCHIVE_DIR_paper)) holds SCALE=paper" >&2; exit 2; }
	@$(BIN)/archive check $(ARCHIVE_DIR) $(if $(MODEL),--model $(MODEL))
	@$(MAKE) --no-print-directory verify-fits
	@$(MAKE) --no-print-directory verify-runs
	@echo "verify: resting on their SHA-256 only: $(if $(filter all,$(VERIFY)),,the archived runs and taps not \
	   re-simulated (VERIFY=all re-simulates them), )the text of datacite.json and ro-crate-metadata.json; the \
	   budget's stored results (figures/budget-$(SCALE), outside the archive) are not checked here"
# verify-fits: the report's fits made again into a fit cache of their own
# (the figures and report drawn beside it, in VERIFY_WORK), compared with the
# archive's. Only where the archive holds fits and every planned run (else
# the report would simulate).
.PHONY: verify-fits
cached_fits = $(wildcard $(ARCHIVE_DIR)/fits)
verify-fits:
	@$(if $(cached_fits),$(if $(filter $(ARCHIVED_RUNS),$(words $(PLANNED_RUNS))),true,{ echo "verify: fits not made \
	   again: $(ARCHIVED_RUNS) of the $(words $(PLANNED_RUNS)) planned runs are archived$(comma) and the report would simulate \
	   the others" >&2; exit 1; }),echo "verify: $(ARCHIVE_DIR) holds no fits/: no cached fit to make again")
	$(if $(cached_fits),@rm -rf $(VERIFY_FITS) && mkdir -p $(VERIFY_FITS) && $(MAKE) --no-print-directory report FIG_OUT=$(VERIFY_FITS)/figures FIG_WORK=$(VERIFY_FITS)/work \
	   REPORT=$(VERIFY_FITS)/report.md FIT_CACHE=$(VERIFY_FITS)/cache FIT_CACHE_FROM= > $(VERIFY_FITS)/make.log 2>&1 || \
	   { tail -20 $(VERIFY_FITS)/make.log >&2; echo "verify: the figure rules failed making the fits again$(comma) their \
	     log: $(VERIFY_FITS)/make.log" >&2; exit 1; })
	$(if $(cached_fits),@echo "verify: $$(ls $(VERIFY_FITS)/cache | grep -c '\.json$$') fits made again from the archived \
	   runs by the figure rules$(comma) with the figures and report$(comma) into $(VERIFY_FITS)" && \
	 $(BIN)/archive fits $(ARCHIVE_DIR) --refitted $(VERIFY_FITS)/cache)
verify-runs: $(if $(filter all,$(VERIFY)),$(VERIFY_ALL),$(VERIFY_SAMPLE))
	@test "$(ARCHIVED_RUNS)" -gt 0 || { echo "make verify: no archived runs for SCALE=$(SCALE) in '$(ARCHIVE_DIR)'" >&2; exit 2; }
	@echo "verify: $(if $(filter all,$(VERIFY)),$(VERIFIED_all),$(VERIFIED_sample))"
	@echo "verify: SHA-256 of $(ARCHIVE_DIR)/SHA256SUMS $$(sha256sum $(ARCHIVE_DIR)/SHA256SUMS | cut -c1-64) (the report cites the one it was drawn from: paper/$(SCALE).md, Provenance)"

clean:
	rm -rf $(BUILD)
