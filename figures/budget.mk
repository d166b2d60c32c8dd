# The uncertainty budget (included by the Makefile for `make budget`;
# README, "The uncertainty budget"): what each choice the study leaves open
# does to the headline numbers, each shift with its error from a bootstrap
# over runs paired between the two readings (stages/budget). The scenes are
# those of data/budget: X.base (scene X of data/scenes as the archive holds
# it: the same entries) and X.<choice>, the same scene with one choice
# changed: a window margin (the same runs, analysed again), or a rule of the
# simulation (16 runs on the seeds of X's first 16, read on the seeds the two
# share). The fit choices refit X.base's reading.
# Every result is kept with the figures (the store, below), so that a fresh
# clone computes only what a change touched. Writes $(FIG_OUT)/budget.tsv,
# the tornado chart $(FIG_OUT)/budget.png and the page paper/budget-$(SCALE).md.

BUDGET := $(FIG_WORK)/budget
BUDGET_TOOL := $(BIN)/budget
BUDGET_BOOTSTRAP_quick := 20
# (each replica refits both readings from the fit's own start: 50 keep a
# shift to about half a minute, its error good to about 10 %)
BUDGET_BOOTSTRAP_paper := 50
BUDGET_BOOTSTRAP ?= $(BUDGET_BOOTSTRAP_$(SCALE))
BUDGET_PAGE := paper/budget-$(SCALE).md

# The store (stages/budget/Store.h, budget --help: store). Each result (a
# shift, a mean, the creep's series) is a committed file whose first lines
# are "# key K" and "# code C": K hashes the result's identity, the command
# that made it (its files named without the build's folders) and what each
# input was collected from (collect's options and the entries' names, which
# name the runs' scene, seed, model version and analysis: stages/plan); C
# names the versions of the code that computed its numbers (the fit version,
# fit/VERSION, and the budget's own, stages/budget/VERSION: bumped when the
# pairing or the bootstrap of stages/budget changes a number, for a result
# made of fits; the budget's alone for a mean or the creep). A stored result
# whose key is the one this plan gives is up to date whether or not its
# inputs are here; any other is made again (budget-force), its runs simulated
# if they are missing. A change that moves no number (a message, a check of
# bad input, a comment) recomputes nothing; `make budget-status` lists the
# results made by other versions ("older code"), the page counts them,
# BUDGET_RECOMPUTE=code makes them again, and the test pipeline_budget_store
# recomputes one with the current code and compares it, byte for byte, with
# the stored one.
BUDGET_STORE := $(FIG_OUT)/shifts
BUDGET_VERSION := $(strip $(file <stages/budget/VERSION))
# The store's plan, written whole on every reading of this file (a temporary
# of this make's own, renamed once the plan is complete, below): the build's
# folders the keys leave out (another BUILD or FIG_WORK gives the same keys),
# then per result "result FILE fits|budget IDENTITY".
BUDGET_PLAN := $(BUDGET)/store-plan.txt
$(shell mkdir -p $(BUDGET))
$(file >$(BUDGET_PLAN).$(tmp))
plan_line = $(file >>$(BUDGET_PLAN).$(tmp),$(1))
$(foreach f,$(ARCHIVE_UNPACKED)/ $(ARCHIVE_WORK)/ $(BIN)/ $(BUDGET)/,$(call plan_line,folder $(f)))
# store_rule(file, inputs, identity, made by): the first line of a stored
# result's rule (order-only prerequisites follow; its inputs are added at the
# end of this file if it is to compute); identity is the command and what the
# inputs that are not readings were made from; made by: fits or budget.
readings_id = $(foreach f,$(1),$(READING_$(f)))
store_rule = $(call plan_line,result $(1) $(4) $(3) $(call readings_id,$(2)))$(eval STORED += $(1))$(eval \
  STORE_INPUTS_$(1) := $(2))$(1):
# store_write(work file): the recipe's last step, the result stored under its key and code
store_write = $(BUDGET_TOOL) store put $(BUDGET_PLAN) $(1) $@
# the stored file and the work file of a named result
store = $(BUDGET_STORE)/$(1).tsv
work = $(BUDGET)/shift/$(1).tsv
# stored_shift(name, inputs, command, message, made by): the rule of the
# stored result <name> (a shift or a mean), which command writes to its work file
define stored_shift
$(call store_rule,$(call store,$(1)),$(2),$(3),$(5)) | $(BUDGET_TOOL)
	@echo "budget   $(4)"
	@mkdir -p $(BUDGET)/shift $(BUDGET_STORE)
	@$(3) && $$(call store_write,$(call work,$(1)))
endef
.PHONY: budget-force budget-stored
budget-stored:
	@$(BUDGET_TOOL) store status $(BUDGET_PLAN) --store $(BUDGET_STORE) $(if $(filter code,$(BUDGET_RECOMPUTE)),--recompute code)

# The choices, by kind: data/budget/<choice>.json for the window and the
# simulation (no '.' in their names: a scene is <scene>.<choice>); the fit
# choices are options of the fit.
BUDGET_WINDOW := surface2 surface6 surface8 walls1 walls6 floor1 floor6
BUDGET_SIMULATION := tau-fixed net-tighter Etr-x10 Etr-tenth kick-gaussian fill-dilute N500 N2000
BUDGET_FIT := from10 from15 plateau uniform rho0-free rhoinf-steady
# Where the fit ends, in percent of the scene's taps (the slow creep: how
# rho_inf, tau and alpha depend on it), a table of its own.
BUDGET_ENDS := 20 40 60 80
# The headline scenes (rho_inf, tau, alpha; at 5 % rho_inf only) and the
# scenes of each power law (Fig. 2).
BUDGET_SCENES ?= A-xi0.5 A-xi3 A-xi5
BUDGET_GRAINS ?= A B
BUDGET_NUMBERS_A-xi5 := rho_inf
BUDGET_NUMBERS = $(or $(BUDGET_NUMBERS_$(1)),rho_inf tau alpha)
BUDGET_POWER_A := $(foreach x,0.1 0.5 0.7 1 2 3 5,A-xi$(x))
BUDGET_POWER_B := $(foreach x,0.1 0.5 1 2 3 5,B-xi$(x))

BUDGET_KIND_window := analysis
BUDGET_KIND_simulation := simulation
BUDGET_KIND_fit := fit
kind_of = $(if $(filter $(1),$(BUDGET_WINDOW)),analysis,$(if $(filter $(1),$(BUDGET_SIMULATION)),simulation,fit))

# Which (scene, choice) pairs data/budget plans: a simulation choice is
# measured on the scenes its file names (variant_of).
planned = $(filter $(PLANNED_SCENES),$(1))
budget_pairs = $(foreach s,$(BUDGET_SCENES),$(foreach c,$(BUDGET_WINDOW) $(BUDGET_SIMULATION),$(if \
  $(call planned,$(s).$(c)),$(s).$(c))) $(foreach c,$(BUDGET_FIT),$(s).$(c)))
BUDGET_PAIRS := $(budget_pairs)
BUDGET_END_PAIRS := $(foreach s,$(filter-out A-xi5,$(BUDGET_SCENES)),$(foreach e,$(BUDGET_ENDS),$(s).end$(e)))

# budget_collect(file, runs, collect's options): a per-run reading of those
# runs, READING_<file> what it is collected from (the store's keys);
# rewritten only when its content changes, so that a rebuilt collect refits
# nothing.
define budget_collect
READING_$(1) := $(3) $(notdir $(2))
$(1): $(2) $(FIGURE_TOOLS)
	@mkdir -p $(BUDGET)
	@$(COLLECT) $(3) --out $$@.new $(2) && { cmp -s $$@.new $$@ && rm $$@.new || mv $$@.new $$@; }
endef
# reading(scene, its runs): the per-run rho(t) of those runs
budget_reading = $(call budget_collect,$(BUDGET)/$(1).rho.tsv,$(2),--table analysis_rho --x tap --y rho)
$(foreach s,$(filter %.base $(foreach c,$(BUDGET_WINDOW),%.$(c)),$(PLANNED_SCENES)),$(eval \
  $(call budget_reading,$(s),$(call runs_of,$(s)))))
# A simulation choice c of scene X is read on the seeds it shares with X:
# its first first_runs(X, c) runs (its own, at most as many as X has), and
# X.base's as many. BUDGET_FIRSTS names each such set of X.base once, as
# X.firstN; first_of(X.firstN, reading) lists the first N runs of X.<reading>;
# paired_runs(X, c) the runs of X.c read.
first_runs = $(words $(wordlist 1,$(words $(call runs_of,$(1).$(2))),$(call runs_of,$(1).base)))
paired_runs = $(wordlist 1,$(call first_runs,$(1),$(2)),$(call runs_of,$(1).$(2)))
$(foreach s,$(filter $(foreach c,$(BUDGET_SIMULATION),%.$(c)),$(PLANNED_SCENES)),$(eval \
  $(call budget_reading,$(s),$(call paired_runs,$(basename $(s)),$(subst .,,$(suffix $(s)))))))
# The power law under a simulation choice reads the first BUDGET_POWER_RUNS
# of those runs at each intensity (most of Fig. 2's scenes have 8), as
# X.c.firstN against X.firstN: BUDGET_POWER_SIMS lists the X.c.
BUDGET_POWER_RUNS := 8
power_runs = $(words $(wordlist 1,$(BUDGET_POWER_RUNS),$(call paired_runs,$(1),$(2))))
BUDGET_POWER_SIMS := $(filter $(foreach s,$(BUDGET_POWER_A) $(BUDGET_POWER_B),$(foreach \
  c,$(BUDGET_SIMULATION),$(s).$(c))),$(PLANNED_SCENES))
power_first = $(basename $(1)).first$(call power_runs,$(basename $(1)),$(subst .,,$(suffix $(1))))
$(foreach p,$(BUDGET_POWER_SIMS),$(eval $(call budget_reading,$(p)$(suffix $(call power_first,$(p))),$(wordlist 1,$(subst \
  .first,,$(suffix $(call power_first,$(p)))),$(call runs_of,$(p))))))
BUDGET_FIRSTS := $(sort $(foreach p,$(filter $(foreach c,$(BUDGET_SIMULATION),%.$(c)),$(PLANNED_SCENES)),$(basename \
  $(p)).first$(call first_runs,$(basename $(p)),$(subst .,,$(suffix $(p))))) $(foreach \
  p,$(BUDGET_POWER_SIMS),$(call power_first,$(p))))
first_of = $(wordlist 1,$(subst .first,,$(suffix $(1))),$(call runs_of,$(basename $(1)).$(2)))
$(foreach f,$(BUDGET_FIRSTS),$(eval $(call budget_reading,$(basename $(f)).base$(suffix $(f)),$(call first_of,$(f),base))))

# (every fit starts at fit's default first tap, fit/Laws.h kTransientFrom, but
# for the from* choices)
budget_options = --bootstrap $(BUDGET_BOOTSTRAP)
# The two rho readings of (scene, choice): budget_inputs their files,
# budget_readings budget's options. A window choice reads the scene again, a
# simulation choice reads its own runs against the base's first as many, a
# fit choice (from*, plateau, end*, uniform) refits the base's reading.
budget_inputs = $(BUDGET)/$(1).base.rho.tsv \
  $(if $(filter $(2),$(BUDGET_WINDOW)),$(BUDGET)/$(1).$(2).rho.tsv) \
  $(if $(filter $(2),$(BUDGET_SIMULATION)),$(BUDGET)/$(1).$(2).rho.tsv $(BUDGET)/$(1).base.first$(call first_runs,$(1),$(2)).rho.tsv)
budget_readings = \
  $(if $(filter $(2),$(BUDGET_WINDOW)),--base $(BUDGET)/$(1).base.rho.tsv --variant $(BUDGET)/$(1).$(2).rho.tsv) \
  $(if $(filter $(2),$(BUDGET_SIMULATION)),--base $(BUDGET)/$(1).base.first$(call first_runs,$(1),$(2)).rho.tsv \
    --variant $(BUDGET)/$(1).$(2).rho.tsv) \
  $(if $(filter $(2),$(BUDGET_WINDOW) $(BUDGET_SIMULATION)),,--base $(BUDGET)/$(1).base.rho.tsv --variant $(BUDGET)/$(1).base.rho.tsv) \
  $(if $(filter from%,$(2)),--variant-from $(2:from%=%)) \
  $(if $(filter plateau,$(2)),--variant-to-plateau) \
  $(if $(filter end%,$(2)),--variant-to $$$$(( $(TAPS_$(call var,$(1).base)) * $(2:end%=%) / 100 )))$(call level_options,$(2))
# the levels of Eq. 6 a fit choice reads otherwise (fit --help: --rho-0, --rho-inf); nothing, not even a
# space, for the other choices, whose commands (and so the keys of their stored results) it leaves as they were
level_options = $(if $(filter rho0-free,$(1)), --variant-rho-0 free)$(if $(filter rhoinf-steady,$(1)), --variant-rho-inf steady)
# shift(scene, choice): the shift of scene's numbers by the choice
shift_command = $(BUDGET_TOOL) shift --model mittag-leffler $(budget_options) --out $(call work,$(1).$(2)) \
  $(call budget_readings,$(1),$(2)) $(if $(filter uniform,$(2)),--variant-weights uniform)
budget_shift = $(call stored_shift,$(1).$(2),$(call budget_inputs,$(1),$(2)),$(call shift_command,$(1),$(2)),$(1): \
  $(2),fits)
$(foreach p,$(BUDGET_PAIRS) $(BUDGET_END_PAIRS),$(eval $(call budget_shift,$(basename $(p)),$(subst .,,$(suffix $(p))))))

# k of Eq. 13 (Fig. 3's scenes): through the Mittag-Leffler tau and alpha of
# each rho reading, with the mu(t) of the scene's runs (X.base's; mu needs no
# window: a window or fit choice moves k through tau and alpha alone), or of
# a simulation choice's runs against X.base's first as many.
BUDGET_K_SCENES ?= A-xi0.5 A-xi3
BUDGET_K_PAIRS := $(foreach p,$(BUDGET_PAIRS),$(if $(and $(filter $(basename $(p)),$(BUDGET_K_SCENES)),$(filter-out \
  uniform,$(subst .,,$(suffix $(p))))),$(p)))
budget_mu = $(call budget_collect,$(BUDGET)/$(1).mu.tsv,$(2),--table analysis_mobility --x tap --y mobility)
$(foreach s,$(BUDGET_K_SCENES),$(eval $(call budget_mu,$(s),$(call runs_of,$(s).base))))
$(foreach p,$(filter $(foreach c,$(BUDGET_SIMULATION),%.$(c)),$(BUDGET_K_PAIRS)),$(eval $(call budget_mu,$(p),$(call \
  paired_runs,$(basename $(p)),$(subst .,,$(suffix $(p)))))))
$(foreach f,$(filter $(addsuffix .first%,$(BUDGET_K_SCENES)),$(BUDGET_FIRSTS)),$(eval $(call budget_mu,$(f),$(call \
  first_of,$(f),base))))
# the mu readings of (scene, choice): base, variant
budget_mus = $(if $(filter $(2),$(BUDGET_SIMULATION)),$(BUDGET)/$(1).first$(call first_runs,$(1),$(2)).mu.tsv \
  $(BUDGET)/$(1).$(2).mu.tsv,$(BUDGET)/$(1).mu.tsv $(BUDGET)/$(1).mu.tsv)
k_command = $(BUDGET_TOOL) mobility $(budget_options) --out $(call work,$(1).$(2).k) $(call budget_readings,$(1),$(2)) \
  --base-mu $(word 1,$(call budget_mus,$(1),$(2))) --variant-mu $(word 2,$(call budget_mus,$(1),$(2)))
budget_k = $(call stored_shift,$(1).$(2).k,$(call budget_inputs,$(1),$(2)) $(call budget_mus,$(1),$(2)),$(call \
  k_command,$(1),$(2)),$(1)$(comma) k: $(2),fits)
$(foreach p,$(BUDGET_K_PAIRS),$(eval $(call budget_k,$(basename $(p)),$(subst .,,$(suffix $(p))))))

# The other figures' analysis choices, each read as a steady-state mean (over
# the last fifth of the taps, plan: STEADY) of a per-tap number: the contact
# cut-off d_c (Figs. 4-5 and 10; default 1.04 d, Fig. 5's) on <N_c> and
# N_c^(6) of grains A at 3 % (X.creep's contacts, at every cut-off), and the
# arch rule's contact cut-off (Fig. 6; default 1.02 d: X.base against
# X.arches-tight and X.arches-loose, the same runs analysed again) on the
# share of disks in arches and the arches per tap of grains A at 0.1 %.
# The system size (BUDGET_SIZES, whose runs analyse order and contacts too)
# on <N_c>, N_c^(6) and the bulk's share of six-fold ordered disks of the
# same scenes, against X.creep's first as many runs.
BUDGET_CONTACTS ?= A-xi3
BUDGET_SIZES := N500 N2000
BUDGET_CUTOFFS := 1.02 1.06
BUDGET_ARCHES ?= A-xi0.1
BUDGET_ARCH_RULES := arches-tight arches-loose
BUDGET_MEAN_mean_coordination := <N_c>
BUDGET_MEAN_n6 := N_c^(6)
BUDGET_MEAN_share := share of disks in arches
BUDGET_MEAN_arches := arches per tap
BUDGET_MEAN_ordered_fraction := share of six-fold ordered bulk disks
contacts_at = --table analysis_contacts --x tap --y mean_coordination$(comma)n6 --where cutoff=$(1)
bulk_order = --table analysis_order --x tap --y ordered_fraction --where region=bulk
# size_runs(scene, size): the runs of that size, if planned
size_runs = $(if $(call planned,$(1).$(2)),$(call runs_of,$(1).$(2)))
$(foreach s,$(BUDGET_CONTACTS),$(foreach c,1.04 $(BUDGET_CUTOFFS),$(eval $(call budget_collect,$(BUDGET)/$(s).dc$(c).tsv,$(call \
  runs_of,$(s).creep),$(call contacts_at,$(c))))) \
  $(eval $(call budget_collect,$(BUDGET)/$(s).order.tsv,$(call runs_of,$(s).creep),$(bulk_order))) \
  $(foreach c,$(BUDGET_SIZES),$(if $(call size_runs,$(s),$(c)),\
    $(eval $(call budget_collect,$(BUDGET)/$(s).$(c).dc1.04.tsv,$(call size_runs,$(s),$(c)),$(call contacts_at,1.04))) \
    $(eval $(call budget_collect,$(BUDGET)/$(s).$(c).order.tsv,$(call size_runs,$(s),$(c)),$(bulk_order))))) \
  $(foreach n,$(sort $(foreach c,$(BUDGET_SIZES),$(words $(call size_runs,$(s),$(c))))),$(if $(filter-out 0,$(n)),\
    $(eval $(call budget_collect,$(BUDGET)/$(s).first$(n).dc1.04.tsv,$(call first_of,$(s).first$(n),creep),$(call contacts_at,1.04))) \
    $(eval $(call budget_collect,$(BUDGET)/$(s).first$(n).order.tsv,$(call first_of,$(s).first$(n),creep),$(bulk_order))))))
# (budget_arches(reading, scene): X.arches.tsv is X.base's arches)
budget_arches = $(call budget_collect,$(BUDGET)/$(1).tsv,$(call runs_of,$(2)),--table analysis_arches --x tap --y share$(comma)arches)
$(foreach s,$(BUDGET_ARCHES),$(eval $(call budget_arches,$(s).arches,$(s).base)) $(foreach c,$(BUDGET_ARCH_RULES),$(if \
  $(call planned,$(s).$(c)),$(eval $(call budget_arches,$(s).$(c),$(s).$(c))))))
# budget_mean(scene, y column, choice, base reading, variant reading): the
# stored shift <scene>.<y>.<choice>.mean, over the scene's last fifth
mean_command = $(BUDGET_TOOL) mean --name '$(2)' --y $(2) --bootstrap $(BUDGET_BOOTSTRAP) --base $(4) --variant $(5) \
  $(foreach r,base variant,--$(r)-from $(firstword $(subst :, ,$(STEADY_$(call var,$(1).base)))) \
  --$(r)-to $(lastword $(subst :, ,$(STEADY_$(call var,$(1).base))))) --out $(call work,$(1).$(2).$(3).mean)
budget_mean = $(call stored_shift,$(1).$(2).$(3).mean,$(4) $(5),$(call mean_command,$(1),$(2),$(3),$(4),$(5)),$(1)$(comma) \
  $(BUDGET_MEAN_$(2)): $(3),budget)
# the (scene, y, choice, base, variant) of every mean, as scene|y|choice|base|variant words
BUDGET_MEANS := $(foreach s,$(BUDGET_CONTACTS),$(foreach y,mean_coordination n6,$(foreach c,$(BUDGET_CUTOFFS),\
    $(s)|$(y)|dc$(c)|$(BUDGET)/$(s).dc1.04.tsv|$(BUDGET)/$(s).dc$(c).tsv))) \
  $(foreach s,$(BUDGET_ARCHES),$(foreach y,share arches,$(foreach c,$(BUDGET_ARCH_RULES),$(if $(call planned,$(s).$(c)),\
    $(s)|$(y)|$(c)|$(BUDGET)/$(s).arches.tsv|$(BUDGET)/$(s).$(c).tsv)))) \
  $(foreach s,$(BUDGET_CONTACTS),$(foreach c,$(BUDGET_SIZES),$(if $(call size_runs,$(s),$(c)),$(foreach y,mean_coordination \
    n6,$(s)|$(y)|$(c)|$(BUDGET)/$(s).first$(words $(call size_runs,$(s),$(c))).dc1.04.tsv|$(BUDGET)/$(s).$(c).dc1.04.tsv) \
    $(s)|ordered_fraction|$(c)|$(BUDGET)/$(s).first$(words $(call size_runs,$(s),$(c))).order.tsv|$(BUDGET)/$(s).$(c).order.tsv)))
# the full base reading of each (scene, y) of a mean, whose own error the
# shifts are judged by (as scene|y|reading words)
BUDGET_MEAN_BASES := $(foreach s,$(BUDGET_CONTACTS),$(foreach y,mean_coordination n6,$(s)|$(y)|$(BUDGET)/$(s).dc1.04.tsv) \
    $(if $(filter $(s)|ordered_fraction|%,$(BUDGET_MEANS)),$(s)|ordered_fraction|$(BUDGET)/$(s).order.tsv)) \
  $(foreach s,$(BUDGET_ARCHES),$(foreach y,share arches,$(s)|$(y)|$(BUDGET)/$(s).arches.tsv))
mean_field = $(word $(2),$(subst |, ,$(1)))
$(foreach m,$(BUDGET_MEANS),$(eval $(call budget_mean,$(call mean_field,$(m),1),$(call mean_field,$(m),2),$(call \
  mean_field,$(m),3),$(call mean_field,$(m),4),$(call mean_field,$(m),5))))
mean_shift = $(call store,$(call mean_field,$(1),1).$(call mean_field,$(1),2).$(call mean_field,$(1),3).mean)

# power(grains, choice): the shift of K and gamma; the window choices need
# every scene of the power law analysed again, the fit choices refit, and a
# simulation choice is measured where its file names every scene of the
# power law (BUDGET_POWER_RUNS runs of each, as above).
BUDGET_POWER_CHOICES := $(BUDGET_WINDOW) $(BUDGET_SIMULATION) from10 from15 covariance rho0-free rhoinf-steady
# (per grains, BUDGET_POWER_CHOICES_A or _B on the command line: a part of the
# power law's choices, for a budget still being measured)
power_choices = $(or $(BUDGET_POWER_CHOICES_$(1)),$(BUDGET_POWER_CHOICES))
power_planned = $(if $(filter $(BUDGET_WINDOW) $(BUDGET_SIMULATION),$(2)),$(if $(filter-out \
  $(PLANNED_SCENES),$(addsuffix .$(2),$(BUDGET_POWER_$(1)))),,y),y)
# power_readings(scene, choice): its base and variant reading, as base:variant
power_readings = $(if $(filter $(2),$(BUDGET_SIMULATION)),$(BUDGET)/$(1).base.first$(call \
  power_runs,$(1),$(2)).rho.tsv:$(BUDGET)/$(1).$(2).first$(call power_runs,$(1),$(2)).rho.tsv,$(BUDGET)/$(1).base.rho.tsv:$(BUDGET)/$(1).$(if \
  $(filter $(2),$(BUDGET_WINDOW)),$(2),base).rho.tsv)
power_command = $(BUDGET_TOOL) power $(budget_options) --out $(call work,power-$(1).$(2)) \
  $(if $(filter from%,$(2)),--variant-from $(2:from%=%)) $(if $(filter covariance,$(2)),--variant-weights covariance)$(call level_options,$(2)) \
  $(foreach s,$(BUDGET_POWER_$(1)),--scene $(XI_PERCENT_$(call var,$(s).base)):$(call power_readings,$(s),$(2)))
budget_power = $(call stored_shift,power-$(1).$(2),$(sort $(foreach s,$(BUDGET_POWER_$(1)),$(subst :, ,$(call \
  power_readings,$(s),$(2))))),$(call power_command,$(1),$(2)),grains $(1)$(comma) the power law: $(2),fits)
BUDGET_POWER_PAIRS := $(foreach g,$(BUDGET_GRAINS),$(foreach c,$(call power_choices,$(g)),$(if $(call power_planned,$(g),$(c)),power-$(g).$(c))))
$(foreach p,$(BUDGET_POWER_PAIRS),$(eval $(call budget_power,$(subst power-,,$(basename $(p))),$(subst .,,$(suffix $(p))))))

# Each number's own error: the bootstrap error of its base reading, from the
# base fitted against itself (the pseudo-choice `own`: a shift of exactly 0,
# whose base_error is the standard deviation of the number over the same
# replicas that give the shifts' errors). A shift matters when it exceeds it.
BUDGET_OWN := $(foreach s,$(BUDGET_SCENES),$(call store,$(s).own)) \
  $(foreach g,$(BUDGET_GRAINS),$(call store,power-$(g).own)) \
  $(foreach s,$(BUDGET_K_SCENES),$(call store,$(s).own.k)) \
  $(foreach m,$(BUDGET_MEAN_BASES),$(call store,$(call mean_field,$(m),1).$(call mean_field,$(m),2).own.mean))
$(foreach s,$(BUDGET_SCENES),$(eval $(call budget_shift,$(s),own)))
$(foreach g,$(BUDGET_GRAINS),$(eval $(call budget_power,$(g),own)))
$(foreach s,$(BUDGET_K_SCENES),$(eval $(call budget_k,$(s),own)))
$(foreach m,$(BUDGET_MEAN_BASES),$(eval $(call budget_mean,$(call mean_field,$(m),1),$(call mean_field,$(m),2),own,$(call \
  mean_field,$(m),3),$(call mean_field,$(m),3))))

# Only the shifts (of BUDGET_SCENES and the power laws of BUDGET_GRAINS;
# these, BUDGET_SIMULATION and CREEP_SCENES can be given on the command line:
# a part of the budget whose runs are complete).
.PHONY: budget-shifts
budget-shifts: $(foreach p,$(BUDGET_PAIRS) $(BUDGET_POWER_PAIRS) $(BUDGET_END_PAIRS),$(call store,$(p))) $(BUDGET_OWN) \
  $(foreach p,$(BUDGET_K_PAIRS),$(call store,$(p).k)) $(foreach m,$(BUDGET_MEANS),$(call mean_shift,$(m)))

# The table: one row per (number, choice), the numbers in the order of the
# headline list, the choices by kind, each row with the number's own error.
xi_label = $(if $(filter A-% B-%,$(1)),$(firstword $(subst -, ,$(1))) $(XI_PERCENT_$(call var,$(1).base)) %)
BUDGET_SHIFTS := $(foreach p,$(BUDGET_PAIRS) $(BUDGET_POWER_PAIRS),$(call store,$(p))) \
  $(foreach p,$(BUDGET_K_PAIRS),$(call store,$(p).k)) $(foreach m,$(BUDGET_MEANS),$(call mean_shift,$(m)))
# budget_row(number, choice, kind, quantity, shift file, own file): the row of
# the table for that quantity of that shift file (budget --help: table; the
# choice's label is its file's, data/budget/<choice>.json, or budget's own)
budget_row = --row '$(1)|$(strip $(2))|$(strip $(3))|$(strip $(4))|$(strip $(5))|$(strip $(6))'
choice_of = $(subst .,,$(suffix $(1)))
$(FIG_OUT)/budget.tsv: $(BUDGET_SHIFTS) $(BUDGET_OWN) $(wildcard $(SCENES_DIR)/*.json) $(BUDGET_TOOL)
	@echo "budget   the table: $(words $(BUDGET_SHIFTS)) shifts, $(FIG_OUT)/budget.tsv"
	@mkdir -p $(FIG_OUT)
	@$(BUDGET_TOOL) table --choices $(SCENES_DIR) --out $@ \
	   $(foreach s,$(BUDGET_SCENES),$(foreach q,$(call BUDGET_NUMBERS,$(s)),$(foreach p,$(filter $(s).%,$(BUDGET_PAIRS)),\
	     $(call budget_row,$(q) ($(call xi_label,$(s))),$(call choice_of,$(p)),$(call kind_of,$(call choice_of,$(p))),$(q),\
	       $(call store,$(p)),$(call store,$(s).own))))) \
	   $(foreach g,$(BUDGET_GRAINS),$(foreach q,K gamma,$(foreach p,$(filter power-$(g).%,$(BUDGET_POWER_PAIRS)),\
	     $(call budget_row,$(q) (grains $(g)),$(call choice_of,$(p)),$(call kind_of,$(call choice_of,$(p))),$(q),\
	       $(call store,$(p)),$(call store,power-$(g).own))))) \
	   $(foreach s,$(BUDGET_K_SCENES),$(foreach p,$(filter $(s).%,$(BUDGET_K_PAIRS)),\
	     $(call budget_row,k ($(call xi_label,$(s))),$(call choice_of,$(p)),$(call kind_of,$(call choice_of,$(p))),k,\
	       $(call store,$(p).k),$(call store,$(s).own.k)))) \
	   $(foreach m,$(BUDGET_MEANS),$(call budget_row,$(BUDGET_MEAN_$(call mean_field,$(m),2)) ($(call xi_label,$(call \
	     mean_field,$(m),1)), steady state),$(call mean_field,$(m),3),$(if $(filter $(call mean_field,$(m),3),\
	     $(BUDGET_SIMULATION)),simulation,analysis),$(call mean_field,$(m),2),$(call \
	     mean_shift,$(m)),$(call store,$(call mean_field,$(m),1).$(call mean_field,$(m),2).own.mean)))

# What holds (budget --help: holds): per number, its value and own error, the
# range of its value under the choices, the choices that move it by more than
# its own error and by more than twice the shift's error, those whose shift
# exceeds its own error but not twice the shift's error (not resolved: more
# runs would tell), and whether it holds under every choice. The range adds
# each shift to the value of all the base's runs by the current code (the own
# reading's base); a shift made by older versions of the fits or the budget
# (its code, not the current one) is marked so: measured as the difference of
# two readings fitted alike, it carries over approximately.
$(FIG_OUT)/budget-holds.tsv: $(FIG_OUT)/budget.tsv $(BUDGET_TOOL)
	@$(BUDGET_TOOL) holds $< --out $@

# Where the fit ends: rho_inf, tau and alpha of the fits ending at 20 .. 80 %
# of the taps, beside the fit to the last tap (base).
$(FIG_OUT)/budget-ends.tsv: $(foreach p,$(BUDGET_END_PAIRS),$(call store,$(p)))
	@mkdir -p $(FIG_OUT)
	@{ printf 'scene\tfit ends at tap\tquantity\tvalue\tshift from the fit to the last tap\tshift_error\n'; \
	   $(foreach p,$(BUDGET_END_PAIRS),awk -F'\t' -v OFS='\t' -v s='$(basename $(p))' \
	     -v t=$$(( $(TAPS_$(call var,$(basename $(p)).base)) * $(subst .end,,$(suffix $(p))) / 100 )) \
	     '$$1 == "rho_inf" || $$1 == "tau" || $$1 == "alpha" { print s, t, $$1, sprintf("%.5g", $$3), sprintf("%.3g", $$4), sprintf("%.2g", $$5) }' $(call store,$(p)) &&) \
	   true; } > $@.tmp && mv $@.tmp $@

# The slow creep (data/budget/creep.json: X.creep, the runs of X analysed for
# rho, the six-fold order per region and the contacts): per scene the mean
# rho(t), the share of ordered disks (|psi6| >= 0.7) in the floor band, the
# wall bands and the bulk, the bulk's |mean psi6| (one crystal: 1) and the
# share of bulk disks with six contacts within 1.04 d, against t.
CREEP_SCENES ?= $(patsubst %.creep,%,$(filter %.creep,$(PLANNED_SCENES)))
CREEP_SERIES := rho floor walls bulk n6
creep_series = $(COLLECT) --table analysis_rho --x tap --y rho --mean --out $(BUDGET)/$(1).creep.rho.tsv $(2) && \
  $(foreach r,floor walls bulk,$(COLLECT) --table analysis_order --x tap --y ordered_fraction,global_psi6 --where region=$(r) \
    --mean --out $(BUDGET)/$(1).creep.$(r).tsv $(2) && ) \
  $(COLLECT) --table analysis_contacts --x tap --y n6 --where cutoff=1.04 --mean --out $(BUDGET)/$(1).creep.n6.tsv $(2)
CREEP_RUNS = $(foreach s,$(CREEP_SCENES),$(call runs_of,$(s).creep))
creep_command = $(foreach s,$(CREEP_SCENES),$(call creep_series,$(s),$(call runs_of,$(s).creep)) && ) true
define creep_rule
$(call store_rule,$(FIG_OUT)/creep.tsv,$(CREEP_RUNS),$(creep_command) $(CREEP_SERIES),budget) | $(FIGURE_TOOLS) $(BUDGET_TOOL)
	@echo "budget   the slow creep: order and contacts of $(CREEP_SCENES)"
	@mkdir -p $(BUDGET) $(FIG_OUT)
	@$(creep_command)
	@$$(call blocks,$(BUDGET)/creep.tsv,$(foreach s,$(CREEP_SCENES),$(foreach k,$(CREEP_SERIES),$(BUDGET)/$(s).creep.$(k).tsv)))
	@$$(call store_write,$(BUDGET)/creep.tsv)
endef
$(eval $(creep_rule))
$(FIG_OUT)/creep.png: $(FIG_OUT)/creep.tsv figures/creep.gp $(FIGURE_SOURCES)
	@gnuplot -e "data='$<'; out='$(FIG_OUT)/creep'; scenes='$(CREEP_SCENES)'" figures/creep.gp

# The tornado charts: per number a block of its choices (choice, shift, error,
# the number's own error; a choice whose fit did not converge labelled so, at
# 0), the numbers' names
# one a line in $(BUDGET)/numbers.txt.
$(FIG_OUT)/budget.png: $(FIG_OUT)/budget.tsv figures/budget.gp $(FIGURE_SOURCES)
	@mkdir -p $(BUDGET)
	@awk -F'\t' 'NR > 1 { if (!($$1 in seen)) { seen[$$1] = ++n; name[n] = $$1 } \
	   if ($$6 == "NaN") { $$2 = $$2 ": no fit"; $$6 = 0; $$7 = 0 } rows[seen[$$1]] = rows[seen[$$1]] $$2 "\t" $$6 "\t" $$7 "\t" $$9 "\n" } \
	   END { for (k = 1; k <= n; k++) { print name[k] > "$(BUDGET)/numbers.txt"; printf "%s\n\n", rows[k] } }' $< > $(BUDGET)/tornado.tsv
	@gnuplot -e "data='$(BUDGET)/tornado.tsv'; names='$(BUDGET)/numbers.txt'; out='$(FIG_OUT)/budget'" figures/budget.gp

# The bases' own fits (the report's, with drift and cost), for the page.
$(foreach s,$(BUDGET_SCENES),$(eval $(call series_rule,$(s).base)))

BUDGET_TITLE = The uncertainty budget at scale \`$(SCALE)\` (make budget)
$(BUDGET_PAGE): $(FIG_OUT)/budget.tsv $(FIG_OUT)/budget-holds.tsv $(FIG_OUT)/budget.png $(FIG_OUT)/budget-ends.tsv $(FIG_OUT)/creep.png paper/budget.md $(BIN)/report \
    $(call series,$(addsuffix .base,$(BUDGET_SCENES)))
	@$(BIN)/report --scale $(SCALE) --out $@ --fits $(SERIES) --title "$(BUDGET_TITLE)" --include paper/budget.md \
	   $(foreach s,$(BUDGET_SCENES),--scene $(s).base $(call runs_of,$(s).base)) \
	   --tsv "Each choice's shift of each headline number (variant - base), with its error from a bootstrap over runs paired between the two readings ($(BUDGET_BOOTSTRAP) replicas; replicas: those in which both fits converged)=$<" \
	   --tsv "What holds: per number, the choices that move it by more than its own bootstrap error (and by more than twice the shift's error), and those the runs measured do not resolve=$(FIG_OUT)/budget-holds.tsv" \
	   --image "The budget as tornado charts: each shift with its error bar, per number; the grey band is the number's own bootstrap error=$(FIG_OUT)/budget.png" \
	   --tsv "Where the fit ends (the slow creep): the Mittag-Leffler fit from the default first tap (fit --help) to a fraction of the taps, against the fit to the last tap=$(FIG_OUT)/budget-ends.tsv" \
	   --provenance "measured=the scenes $(BUDGET_SCENES); the power laws of grains $(or $(foreach g,$(BUDGET_GRAINS),$(g) (choices $(call power_choices,$(g)))),(none)); k of $(BUDGET_K_SCENES); the contact cut-offs of $(BUDGET_CONTACTS) and the arch cut-offs of $(BUDGET_ARCHES); the simulation choices $(or $(BUDGET_SIMULATION),(none)); the creep of $(or $(CREEP_SCENES),(none))" \
	   --provenance "stored results made by older code=$(words $(BUDGET_OLDER)) of $(words $(STORED)), by other versions of the fits (fit/VERSION: now $(strip $(file <fit/VERSION))) or of budget (stages/budget/VERSION) than the current ones (make budget-status lists them; the variable BUDGET_RECOMPUTE set to code makes them again)" \
	   --image "The slow creep: rho, the share of six-fold ordered disks by region, the bulk's |mean psi6| and the bulk disks with six contacts within 1.04 d, against t=$(FIG_OUT)/creep.png"
.PHONY: budget-page
budget-page: $(BUDGET_PAGE)
	@echo "budget: $(words $(BUDGET_SHIFTS)) shifts of SCALE=$(SCALE): $(BUDGET_PAGE), $(FIG_OUT)/budget.png"

# Where each planned result stands, once the plan is complete (budget store
# list): one not stored under the key the plan gives (or, with
# BUDGET_RECOMPUTE=code, made by older code) is made again, its inputs first.
# (Without a plan yet, this reading of the Makefile is only the one before
# the plan is made: make reads it again then.)
$(shell mv -f $(BUDGET_PLAN).$(tmp) $(BUDGET_PLAN))
ifneq ($(wildcard $(PLAN)),)
ifeq ($(wildcard $(BUDGET_TOOL)),)
$(error figures/budget.mk: $(BUDGET_TOOL) is not built, so what the store holds is not known: make build, then this goal again)
endif
BUDGET_TO_COMPUTE := $(shell $(BUDGET_TOOL) store list $(BUDGET_PLAN) --state compute $(if $(filter \
  code,$(BUDGET_RECOMPUTE)),--recompute code))
BUDGET_OLDER := $(shell $(BUDGET_TOOL) store list $(BUDGET_PLAN) --state older)
$(foreach f,$(BUDGET_TO_COMPUTE),$(eval $(f): $(STORE_INPUTS_$(f)) budget-force))
endif
