# The figure layer of the DAG (included by the Makefile). Each figure reads the
# analysed runs of the scenes it names (data/scenes, via plan.mk), fits with
# `fit`, writes its data file figures/$(SCALE)/figN.tsv (gnuplot index
# blocks, each headed by a comment naming it) and draws figN.png and figN.pdf
# with figures/figN.gp.

FIG_OUT  ?= figures/$(SCALE)
FIG_WORK ?= $(BUILD)/figures/$(SCALE)
COLLECT  := $(BIN)/collect
FIT      := $(BIN)/fit
# Fit results are reused by content (fit --cache: the fit code, options and
# input bytes name them): from the archive's fits/ (FIT_CACHE_FROM; make
# verify empties it to fit every one again), else from FIT_CACHE.
FIT_CACHE ?= $(BUILD)/fit-cache
FIT_CACHE_FROM ?= $(if $(ARCHIVE_DIR),$(wildcard $(ARCHIVE_DIR)/fits))
FIT_CACHE_OPTIONS = --cache $(FIT_CACHE) $(if $(FIT_CACHE_FROM),--cache-from $(FIT_CACHE_FROM))
FIGURE_TOOLS := $(COLLECT) $(FIT) $(BIN)/archtrack
FIGURE_SOURCES := figures/style.gp figures/render.gp figures/figures.mk

# Make variable name of a scene (plan.mk): A-xi0.1 -> A_xi0_1
var = $(subst .,_,$(subst -,_,$(1)))
# The entries of a scene's runs (plan.mk): each run with its analysis, packed
# from the local runs or unpacked from the archive; a figure's prerequisites.
runs_of = $(RUNS_$(call var,$(1)))
analysed = $(foreach s,$(1),$(call runs_of,$(s)))
# param(fit.json, name [--error]): a fitted value for gnuplot; NaN where the
# fit did not converge or was not made (too few points: no fit.json); any
# other failure of `fit param` is printed (and gnuplot then fails on the
# missing value).
param = $$(if [ -f $(1) ]; then l=$$(mktemp) && { $(FIT) param $(1) $(2) 2> $$l || \
  { grep -q 'did not converge' $$l && echo NaN || cat $$l >&2; }; }; rm -f $$l; else echo NaN; fi)
# run_fit(label, log, options): fit (with the cache) writing its messages to
# `log`; a failure stops make with one line naming the fit and its log. (A fit
# that does not converge is no failure: its result says so, param gives NaN.)
run_fit = { $(FIT) $(FIT_CACHE_OPTIONS) $(3) 2> $(2) || { echo "fit      $(1)  FAILED, its log: $(2)" >&2; exit 1; }; }
# blocks(out, files): the files as gnuplot index blocks, each headed by its name
# (relative to FIG_WORK, so that the data file does not depend on where it was made).
blocks = for f in $(2); do echo "\# $${f\#$(FIG_WORK)/}"; cat $$f; printf '\n\n'; done > $(1).$(tmp) && mv $(1).$(tmp) $(1)
# figure(N, title): the progress line of a figure
announce = echo "figure $(1): $(2)"

# Replicas of the bootstrap over runs in every fit: its error estimate needs
# many runs and replicas; smoke and quick keep the figure stage short.
BOOTSTRAP_smoke := 0
BOOTSTRAP_quick := 20
BOOTSTRAP_paper := 200
BOOTSTRAP ?= $(BOOTSTRAP_$(SCALE))

# rho_series(scene, prefix): per-run and mean rho(t), the Mittag-Leffler fit
# (t >= 5, rho_0 the measured mean at t = 0: fit --help) and its curve, and
# the stretched exponential beside it (the claims table's C2).
rho_series = $(COLLECT) --table analysis_rho --x tap --y rho --out $(2).runs.tsv $(call runs_of,$(1)) && \
  $(COLLECT) --table analysis_rho --x tap --y rho --mean --out $(2).mean.tsv $(call runs_of,$(1)) && \
  $(call run_fit,$(1): the Mittag-Leffler law of rho(t),$(2).ml.log,--model mittag-leffler --in $(2).runs.tsv --x tap --y rho \
    --run run --out $(2).ml.json --curve $(2).ml.tsv --bootstrap $(BOOTSTRAP)) && \
  $(call run_fit,$(1): the stretched exponential of rho(t),$(2).se.log,--model stretched --in $(2).runs.tsv --x tap --y rho \
    --run run --out $(2).se.json --bootstrap $(BOOTSTRAP))

# The rho(t) series and Mittag-Leffler fit of each scene, shared by the
# figures that use it: $(SERIES)/<scene>.{runs,mean,ml}.tsv and .ml.json.
SERIES := $(FIG_WORK)/series
series = $(foreach s,$(1),$(SERIES)/$(s).ml.json)
define series_rule
$(SERIES)/$(1).ml.json: $(call analysed,$(1)) $(FIGURE_TOOLS)
	@echo "fit      $(1): the Mittag-Leffler law and the stretched exponential of rho(t)"
	@mkdir -p $(SERIES)
	@$(call rho_series,$(1),$(SERIES)/$(1))
endef

# The study's figures, by number (the report embeds those it finds).
FIGURE_NUMBERS := 1 2 3 4 5 6 7 8 9 10 11
FIGURES := $(foreach n,$(FIGURE_NUMBERS),$(FIG_OUT)/fig$(n).png)
REPORT ?= paper/$(SCALE).md
.PHONY: $(foreach n,$(FIGURE_NUMBERS),fig$(n)) clean-figures
$(foreach n,$(FIGURE_NUMBERS),$(eval fig$(n): $(FIG_OUT)/fig$(n).png))

figures: $(FIGURES) $(REPORT)
	@echo "figures: $(words $(FIGURES)) figures of SCALE=$(SCALE) in $(FIG_OUT), report $(REPORT)"

clean-figures:
	rm -rf $(FIG_OUT) $(FIG_WORK)

# ---- Figure 1 ---------------------------------------------------------------
FIG1_A := 0.1 0.7 2 3 5
FIG1_SCENES := $(foreach x,$(FIG1_A),A-xi$(x)) B-xi3
$(FIG_OUT)/fig1.png: $(call series,$(FIG1_SCENES)) figures/fig1.gp $(FIGURE_SOURCES)
	@$(call announce,1,rho(t) of grains A at $(FIG1_A) %; inset rho~ for A and B at 3 %)
	@mkdir -p $(FIG_OUT)
	@$(call blocks,$(FIG_OUT)/fig1.tsv,$(foreach x,$(FIG1_A),$(SERIES)/A-xi$(x).mean.tsv) \
	   $(foreach x,$(FIG1_A),$(SERIES)/A-xi$(x).ml.tsv) $(SERIES)/B-xi3.mean.tsv)
	@gnuplot -e "data='$(FIG_OUT)/fig1.tsv'; out='$(FIG_OUT)/fig1'; labels='$(FIG1_A)'; \
	   rinfA=$(call param,$(SERIES)/A-xi3.ml.json,rho_inf); r0A=$(call param,$(SERIES)/A-xi3.ml.json,rho_0); \
	   rinfB=$(call param,$(SERIES)/B-xi3.ml.json,rho_inf); r0B=$(call param,$(SERIES)/B-xi3.ml.json,rho_0)" \
	   figures/fig1.gp

# ---- Figure 2 ---------------------------------------------------------------
# tau and alpha of Eq. 6 against xi^(1/2) for A and B; power law tau = K xi^(-gamma/2)
# with xi in percent, as the study writes Eq. 9 (K in taps for xi in %).
FIG2_A := 0.1 0.5 0.7 1 2 3 5
FIG2_B := 0.1 0.5 1 2 3 5
FIG2_SCENES := $(foreach x,$(FIG2_A),A-xi$(x)) $(foreach x,$(FIG2_B),B-xi$(x))
# The errors of tau and alpha the figure draws and the power law is weighted
# by: the bootstrap over runs, which resamples whole runs (the covariance
# errors treat the taps of a run as independent and are 10-500 x smaller at
# the paper scale); the covariance ones only where the scale makes no bootstrap.
FIG2_ERROR := $(if $(filter 0,$(BOOTSTRAP)),error,bootstrap-error)
# fit_table(grains, xi list, series dir, out dir): xi in percent (the scene's
# own, plan: XI_PERCENT_VAR), tau, alpha and their errors of the converged fits
fit_table = { printf 'xi_percent\ttau\ttau_$(subst -,_,$(FIG2_ERROR))\talpha\talpha_$(subst -,_,$(FIG2_ERROR))\n'; \
  $(foreach x,$(2),j=$(3)/$(1)-xi$(x).ml.json; \
  t=$(call param,$$j,tau); [ "$$t" = NaN ] || printf '%s\t%s\t%s\t%s\t%s\n' $(XI_PERCENT_$(call var,$(1)-xi$(x))) \
  $$t $$($(FIT) param $$j tau --$(FIG2_ERROR)) $$($(FIT) param $$j alpha) $$($(FIT) param $$j alpha --$(FIG2_ERROR));) } > $(4)/$(1).tsv
$(FIG_OUT)/fig2.png: $(call series,$(FIG2_SCENES)) figures/fig2.gp $(FIGURE_SOURCES) $(FIGURE_TOOLS)
	@$(call announce,2,tau and alpha against xi^(1/2) for grains A and B)
	@mkdir -p $(FIG_WORK)/fig2 $(FIG_OUT)
	@$(call fit_table,A,$(FIG2_A),$(SERIES),$(FIG_WORK)/fig2) && $(call fit_table,B,$(FIG2_B),$(SERIES),$(FIG_WORK)/fig2)
	@for g in A B; do w=$(FIG_WORK)/fig2/$$g; if [ $$(wc -l < $$w.tsv) -gt 1 ]; then \
	   $(call run_fit,grains $$g: the power law of tau(xi),$$w.power.log,--model power --in $$w.tsv --x xi_percent --y tau \
	     --sigma tau_$(subst -,_,$(FIG2_ERROR)) --out $$w.power.json --curve $$w.power.tsv); else rm -f $$w.power.json; \
	   printf 'xi_percent\ttau\n' > $$w.power.tsv; fi; done
	@$(call blocks,$(FIG_OUT)/fig2.tsv,$(foreach f,A B A.power B.power,$(FIG_WORK)/fig2/$(f).tsv))
	@gnuplot -e "data='$(FIG_OUT)/fig2.tsv'; out='$(FIG_OUT)/fig2'; \
	   gA=$(call param,$(FIG_WORK)/fig2/A.power.json,gamma); gB=$(call param,$(FIG_WORK)/fig2/B.power.json,gamma)" \
	   figures/fig2.gp

# ---- Figure 3 ---------------------------------------------------------------
# mu(t) and rho(t) for A at 0.5 % and 3 %, Eq. 6 fit of rho, Eq. 13 fit of mu.
FIG3_SCENES := A-xi0.5 A-xi3
# mobility_series(scene, prefix): per-run and mean mu(t), Eq. 13 with the
# tau and alpha of the Mittag-Leffler fit (an empty curve where that failed)
mobility_series = $(COLLECT) --table analysis_mobility --x tap --y mobility --out $(2).mu.runs.tsv $(call runs_of,$(1)) && \
  $(COLLECT) --table analysis_mobility --x tap --y mobility --mean --out $(2).mu.mean.tsv $(call runs_of,$(1)) && \
  { tau=$(call param,$(2).ml.json,tau); alpha=$(call param,$(2).ml.json,alpha); \
    if [ "$$tau" = NaN ] || [ "$$alpha" = NaN ]; then rm -f $(2).mu.json; printf 'tap\tmobility\n' > $(2).mu.fit.tsv; else \
    $(call run_fit,$(1): the mobility law (Eq. 13),$(2).mu.log,--model mobility --tau $$tau --alpha $$alpha --in $(2).mu.runs.tsv \
      --x tap --y mobility --run run --out $(2).mu.json --curve $(2).mu.fit.tsv --bootstrap $(BOOTSTRAP)); fi; }
$(FIG_OUT)/fig3.png: $(call series,$(FIG3_SCENES)) figures/fig3.gp $(FIGURE_SOURCES) $(FIGURE_TOOLS)
	@$(call announce,3,mobility and packing fraction of grains A at 0.5 % and 3 %)
	@mkdir -p $(FIG_WORK)/fig3 $(FIG_OUT)
	@$(foreach s,$(FIG3_SCENES),$(call mobility_series,$(s),$(SERIES)/$(s)) && ) true
	@$(call blocks,$(FIG_OUT)/fig3.tsv,$(foreach s,$(FIG3_SCENES),$(foreach k,mean ml mu.mean mu.fit,$(SERIES)/$(s).$(k).tsv)))
	@gnuplot -e "data='$(FIG_OUT)/fig3.tsv'; out='$(FIG_OUT)/fig3'" figures/fig3.gp

# ---- Figures 4 and 5 --------------------------------------------------------
FIG4_CUTOFFS := 1.02 1.04 1.06
$(FIG_OUT)/fig4.png: $(call analysed,A-xi3) figures/fig4.gp $(FIGURE_SOURCES) $(FIGURE_TOOLS)
	@$(call announce,4,mean coordination number of grains A at 3 % for three contact cut-offs)
	@mkdir -p $(FIG_WORK)/fig4 $(FIG_OUT)
	@for c in $(FIG4_CUTOFFS); do $(COLLECT) --table analysis_contacts --x tap --y mean_coordination \
	   --where cutoff=$$c --mean --out $(FIG_WORK)/fig4/$$c.tsv $(call runs_of,A-xi3) || exit 1; done
	@$(call blocks,$(FIG_OUT)/fig4.tsv,$(foreach c,$(FIG4_CUTOFFS),$(FIG_WORK)/fig4/$(c).tsv))
	@gnuplot -e "data='$(FIG_OUT)/fig4.tsv'; out='$(FIG_OUT)/fig4'; labels='$(FIG4_CUTOFFS)'" figures/fig4.gp

$(FIG_OUT)/fig5.png: $(call analysed,A-xi3) figures/fig5.gp $(FIGURE_SOURCES) $(FIGURE_TOOLS)
	@$(call announce,5,connectivity numbers of grains A at 3 %; d_c = 1.04 d)
	@mkdir -p $(FIG_OUT)
	@$(COLLECT) --table analysis_contacts --x tap --y n1,n2,n3,n4,n5,n6 --where cutoff=1.04 --mean \
	   --out $(FIG_OUT)/fig5.tsv $(call runs_of,A-xi3)
	@gnuplot -e "data='$(FIG_OUT)/fig5.tsv'; out='$(FIG_OUT)/fig5'; title='grains A, {/Symbol x} = 3 %, d_c = 1.04 d'" \
	   figures/fig5.gp

# ---- Figure 6 ---------------------------------------------------------------
FIG6_TAPS := 48 58 68 78
$(FIG_OUT)/fig6.png: $(call analysed,A-xi0.1) figures/fig6.gp $(FIGURE_SOURCES) $(FIGURE_TOOLS)
	@$(call announce,6,one arch of grains A at 0.1 % followed through taps $(FIG6_TAPS))
	@mkdir -p $(FIG_OUT)
	@$(BIN)/archtrack --taps $(shell echo $(FIG6_TAPS) | tr ' ' ,) --out $(FIG_OUT)/fig6.tsv $(firstword $(call runs_of,A-xi0.1))
	@gnuplot -e "data='$(FIG_OUT)/fig6.tsv'; out='$(FIG_OUT)/fig6'; taps='$(FIG6_TAPS)'" figures/fig6.gp
# What the archive keeps for each figure (the Makefile's pack_run): here the
# positions and arches of the first run at the drawn taps.
ARCHIVE_POSITIONS_A_xi0_1_0 := $(FIG6_TAPS)

# ---- Figures 7 and 8 --------------------------------------------------------
# The steady state of a scene, FIRST:LAST (plan: its last fifth of taps).
steady = $(STEADY_$(call var,$(1)))
# pore_histogram(runs, taps, out): the mean bulk-triangle count per bin of v over runs and taps
pore_histogram = $(COLLECT) --table analysis_pore_histogram --x v_lo --y count --where tap=$(2) --mean --out $(3) $(1)
# pooled_v0(runs, taps, out): the tail constant v0_pore of P(v) from the
# histograms of those runs and taps pooled (collect tail --help).
pooled_v0 = $(COLLECT) tail --taps $(2) --out $(3) $(1)
FIG7_A := 1 2 3 5
# The steady-state v0_pore of each intensity (the inset, and a table of the report).
FIG7_V0 := $(FIG_WORK)/fig7/v0.tsv
$(FIG7_V0): $(call analysed,$(foreach x,$(FIG7_A),A-xi$(x))) $(FIGURE_SOURCES) $(FIGURE_TOOLS)
	@mkdir -p $(FIG_WORK)/fig7
	@$(foreach x,$(FIG7_A),$(call pooled_v0,$(call runs_of,A-xi$(x)),$(call steady,A-xi$(x)),$(FIG_WORK)/fig7/$(x).v0.tsv) && ) \
	 { head -n 1 $(FIG_WORK)/fig7/$(firstword $(FIG7_A)).v0.tsv; for x in $(FIG7_A); do tail -n +2 $(FIG_WORK)/fig7/$$x.v0.tsv; done; } \
	   > $@.$(tmp) && mv $@.$(tmp) $@
$(FIG_OUT)/fig7.png: $(call analysed,$(foreach x,$(FIG7_A),A-xi$(x))) $(FIG7_V0) figures/fig7.gp $(FIGURE_SOURCES) $(FIGURE_TOOLS)
	@$(call announce,7,steady-state P(v) of grains A at $(FIG7_A) %; inset v0_pore)
	@mkdir -p $(FIG_WORK)/fig7 $(FIG_OUT)
	@$(foreach x,$(FIG7_A),$(call pore_histogram,$(call runs_of,A-xi$(x)),$(call steady,A-xi$(x)),$(FIG_WORK)/fig7/$(x).tsv) && ) true
	@$(call blocks,$(FIG_OUT)/fig7.tsv,$(foreach x,$(FIG7_A),$(FIG_WORK)/fig7/$(x).tsv) $(FIG7_V0))
	@gnuplot -e "data='$(FIG_OUT)/fig7.tsv'; out='$(FIG_OUT)/fig7'; labels='$(FIG7_A)'; bin=$(FREE_VOLUME_BIN_WIDTH)" figures/fig7.gp
$(foreach x,$(FIG7_A),$(eval ARCHIVE_HISTOGRAMS_A_xi$(x) += $(call steady,A-xi$(x))))

FIG8_TAPS := 5 10 20 30 40 100
fig8_taps = $(foreach t,$(FIG8_TAPS),$(if $(shell [ $(t) -le $(or $(TAPS_A_xi3),0) ] && echo y),$(t)))
$(FIG_OUT)/fig8.png: $(call analysed,A-xi3) figures/fig8.gp $(FIGURE_SOURCES) $(FIGURE_TOOLS)
	@$(call announce,8,P(v) of grains A at 3 % at taps $(fig8_taps); inset v0_pore(t))
	@mkdir -p $(FIG_WORK)/fig8 $(FIG_OUT)
	@$(foreach t,$(fig8_taps),$(call pore_histogram,$(call runs_of,A-xi3),$(t),$(FIG_WORK)/fig8/$(t).tsv) && ) true
	@$(COLLECT) tail --taps 0:$(TAPS_A_xi3) --every 5 --out $(FIG_WORK)/fig8/v0.tsv $(call runs_of,A-xi3)
	@$(call blocks,$(FIG_OUT)/fig8.tsv,$(foreach t,$(fig8_taps),$(FIG_WORK)/fig8/$(t).tsv) $(FIG_WORK)/fig8/v0.tsv)
	@gnuplot -e "data='$(FIG_OUT)/fig8.tsv'; out='$(FIG_OUT)/fig8'; labels='$(fig8_taps)'; bin=$(FREE_VOLUME_BIN_WIDTH)" figures/fig8.gp
# Every tap up to 100 (the curves, and Fig. 11's A2, found there) and every
# 5th (the inset).
ARCHIVE_HISTOGRAMS_A_xi3 += 0:100 0:$(TAPS_A_xi3):5

# ---- Figures 9, 10, 11: the memory effect -----------------------------------
# For each switch the equal-density states (collect states): A1, the switched
# runs at their switch t_w (plan: SWITCH_VAR, from the scene's intensity
# schedule); A2, the constant-xi_2 runs at the first tap whose mean rho
# reaches rho(A1).
MEMORY := $(FIG_WORK)/memory
TW_A := $(SWITCH_A_switch_3_to_0_5)
TW_B := $(SWITCH_A_switch_0_5_to_3)
$(MEMORY)/states.stamp: $(call analysed,A-switch-3-to-0.5 A-switch-0.5-to-3 A-xi3 A-xi0.5) $(FIGURE_SOURCES) $(FIGURE_TOOLS)
	@mkdir -p $(MEMORY)
	@$(foreach s,A-switch-3-to-0.5 A-switch-0.5-to-3 A-xi3 A-xi0.5,$(COLLECT) --table analysis_rho --x tap --y rho --mean \
	   --out $(MEMORY)/$(s).tsv $(call runs_of,$(s)) && ) true
	@$(COLLECT) states --tw $(TW_A) --switched $(MEMORY)/A-switch-3-to-0.5.tsv --constant $(MEMORY)/A-xi0.5.tsv \
	   --out $(MEMORY)/a.states.tsv
	@$(COLLECT) states --tw $(TW_B) --switched $(MEMORY)/A-switch-0.5-to-3.tsv --constant $(MEMORY)/A-xi3.tsv \
	   --out $(MEMORY)/b.states.tsv
	@touch $@
A2_TAP = $$(grep '^A2' $(MEMORY)/b.states.tsv | cut -f 2)

$(FIG_OUT)/fig9.png: $(MEMORY)/states.stamp figures/fig9.gp $(FIGURE_SOURCES)
	@$(call announce,9,rho(t) when xi switches at t_w = $(if $(filter $(TW_A),$(TW_B)),$(TW_A),$(TW_A) and $(TW_B)); the equal-density states A1 and A2)
	@mkdir -p $(FIG_OUT)
	@$(call blocks,$(FIG_OUT)/fig9.tsv,$(foreach f,A-switch-3-to-0.5 A-xi3 A-xi0.5 a.states A-switch-0.5-to-3 b.states,$(MEMORY)/$(f).tsv))
	@gnuplot -e "data='$(FIG_OUT)/fig9.tsv'; out='$(FIG_OUT)/fig9'; twa=$(TW_A); twb=$(TW_B)" figures/fig9.gp

$(FIG_OUT)/fig10.png: $(MEMORY)/states.stamp figures/fig10.gp figures/fig5.gp $(FIGURE_SOURCES)
	@$(call announce,10,connectivity numbers for the switch 0.5 % -> 3 %; d_c = 1.02 d)
	@mkdir -p $(FIG_OUT)
	@$(COLLECT) --table analysis_contacts --x tap --y n1,n2,n3,n4,n5,n6 --where cutoff=1.02 --mean \
	   --out $(FIG_OUT)/fig10.tsv $(call runs_of,A-switch-0.5-to-3)
	@gnuplot -e "data='$(FIG_OUT)/fig10.tsv'; out='$(FIG_OUT)/fig10'; a1=$(TW_B); a2=$(A2_TAP); \
	   title='grains A, {/Symbol x}: 0.5 % {/Symbol \256} 3 % at t_w = $(TW_B), d_c = 1.02 d'" figures/fig10.gp

$(FIG_OUT)/fig11.png: $(MEMORY)/states.stamp figures/fig11.gp $(FIGURE_SOURCES)
	@$(call announce,11,P(v) of the equal-density states A1 and A2)
	@mkdir -p $(FIG_WORK)/fig11 $(FIG_OUT)
	@$(call pore_histogram,$(call runs_of,A-switch-0.5-to-3),$(TW_B),$(FIG_WORK)/fig11/A1.tsv)
	@a2=$(A2_TAP); if [ "$$a2" = NaN ]; then printf 'v_lo\tcount\n' > $(FIG_WORK)/fig11/A2.tsv; \
	   else $(call pore_histogram,$(call runs_of,A-xi3),$$a2,$(FIG_WORK)/fig11/A2.tsv); fi
	@$(call blocks,$(FIG_OUT)/fig11.tsv,$(FIG_WORK)/fig11/A1.tsv $(FIG_WORK)/fig11/A2.tsv)
	@gnuplot -e "data='$(FIG_OUT)/fig11.tsv'; out='$(FIG_OUT)/fig11'; a1='$(TW_B)'; a2='$(A2_TAP)'; bin=$(FREE_VOLUME_BIN_WIDTH)" \
	   figures/fig11.gp
ARCHIVE_HISTOGRAMS_A_switch_0_5_to_3 += $(TW_B)

# ---- the shared rho(t) fits -------------------------------------------------
$(foreach s,$(sort $(FIG1_SCENES) $(FIG2_SCENES) $(FIG3_SCENES)),$(eval $(call series_rule,$(s))))

# ---- error against run time ------------------------------------------------
ERRORS := $(FIG_WORK)/errors
COVERAGE := $(FIG_WORK)/coverage
COVERAGE_SCENES := A-xi0.5 A-xi3
COVERAGE_SET_RUNS_paper := 8
COVERAGE_SET_RUNS_quick := 2
COVERAGE_SET_RUNS_smoke := 1
COVERAGE_SET_RUNS ?= $(COVERAGE_SET_RUNS_$(SCALE))
# How the errors of tau and rho_inf (scene ERR_SCENE) fall with the number of
# runs fitted (its first n runs), against the CPU time those runs cost.
ERR_SCENE := A-xi3
ERR_RUNS = $(words $(call runs_of,$(ERR_SCENE)))
ERR_SUBSETS = $(foreach n,1 2 4 8 16 32 64 80,$(if $(shell [ $(n) -le $(ERR_RUNS) ] && echo y),$(n)))
# One line per subset of the first n runs (each its own target, so that -j
# fits them side by side): runs, their CPU seconds, tau and rho_inf with their
# covariance and bootstrap errors.
$(ERRORS)/first-%.tsv: $(call analysed,$(ERR_SCENE)) $(FIGURE_TOOLS)
	@mkdir -p $(ERRORS)
	@sub="$(wordlist 1,$*,$(call runs_of,$(ERR_SCENE)))"; j=$(ERRORS)/first-$*.json; \
	 $(COLLECT) --table analysis_rho --x tap --y rho --out $(ERRORS)/first-$*.rho.tsv $$sub && \
	 $(COLLECT) --table timings --x tap --y cpu_seconds --out $(ERRORS)/first-$*.cpu.tsv $$sub && \
	 $(call run_fit,$(ERR_SCENE) first $* runs: the Mittag-Leffler law,$(ERRORS)/first-$*.log,--model mittag-leffler \
	   --in $(ERRORS)/first-$*.rho.tsv --x tap --y rho --run run --bootstrap $(BOOTSTRAP) --out $$j) && \
	 printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' $* $$(awk 'NR > 1 { s += $$3 } END { print s }' $(ERRORS)/first-$*.cpu.tsv) \
	   $(call param,$$j,tau) $(call param,$$j,tau --error) $(call param,$$j,tau --bootstrap-error) \
	   $(call param,$$j,rho_inf) $(call param,$$j,rho_inf --error) $(call param,$$j,rho_inf --bootstrap-error) \
	   > $@.$(tmp) && mv $@.$(tmp) $@
$(ERRORS)/runs.tsv: $(foreach n,$(ERR_SUBSETS),$(ERRORS)/first-$(n).tsv)
	@echo "errors   tau and rho_inf of $(ERR_SCENE) against the number of runs and their CPU time"
	@{ printf 'runs\tcpu_seconds\ttau\ttau_error\ttau_bootstrap_error\trho_inf\trho_inf_error\trho_inf_bootstrap_error\n'; \
	   cat $^; } > $@.$(tmp) && mv $@.$(tmp) $@
$(FIG_OUT)/errors.png: $(ERRORS)/runs.tsv $(COVERAGE)/coverage.tsv figures/errors.gp $(FIGURE_SOURCES)
	@mkdir -p $(FIG_OUT)
	@gnuplot -e "data='$<'; coverage='$(COVERAGE)/coverage.tsv'; out='$(FIG_OUT)/errors'; scene='$(ERR_SCENE)'; \
	   setruns=$(COVERAGE_SET_RUNS)" figures/errors.gp

# ---- honest errors: fits of disjoint sets of runs ---------------------------
# The runs of each COVERAGE_SCENES scene, in run order, split into disjoint
# sets of COVERAGE_SET_RUNS runs, each fitted as the scene is (its bootstrap
# included). The spread of those fits is the measured error of a fit of that
# many runs; `fit coverage` sets it beside the errors the fits quote.
# (COVERAGE and the scenes and set size: above, with ERRORS.)
# (none at a scale without a set size: a SCALE plan refuses, which it says first)
coverage_sets = $(if $(COVERAGE_SET_RUNS),$(shell seq 1 $$(( $(words $(call runs_of,$(1))) / $(COVERAGE_SET_RUNS) ))))
define coverage_rule
$(COVERAGE)/$(1)-set%.json: $(call analysed,$(1)) $(FIGURE_TOOLS)
	@mkdir -p $(COVERAGE)
	@sub="$$$$(echo $(call runs_of,$(1)) | tr ' ' '\n' | sed -n "$$$$(( ($$*-1) * $(COVERAGE_SET_RUNS) + 1 )),$$$$(( $$* * $(COVERAGE_SET_RUNS) ))p")"; \
	 $(COLLECT) --table analysis_rho --x tap --y rho --out $(COVERAGE)/$(1)-set$$*.rho.tsv $$$$sub && \
	 $$(call run_fit,$(1) set $$* of $(COVERAGE_SET_RUNS) runs: the Mittag-Leffler law,$(COVERAGE)/$(1)-set$$*.log,--model mittag-leffler \
	   --in $(COVERAGE)/$(1)-set$$*.rho.tsv --x tap --y rho --run run --bootstrap $(BOOTSTRAP) --out $$@)
endef
$(foreach s,$(COVERAGE_SCENES),$(eval $(call coverage_rule,$(s))))
$(COVERAGE)/coverage.tsv: $(call series,$(COVERAGE_SCENES)) \
                          $(foreach s,$(COVERAGE_SCENES),$(foreach k,$(call coverage_sets,$(s)),$(COVERAGE)/$(s)-set$(k).json))
	@echo "errors   quoted errors against the spread of fits of disjoint sets of $(COVERAGE_SET_RUNS) runs ($(COVERAGE_SCENES))"
	@mkdir -p $(COVERAGE)
	@$(foreach s,$(COVERAGE_SCENES),$(if $(word 2,$(call coverage_sets,$(s))),$(FIT) coverage --reference $(SERIES)/$(s).ml.json \
	   --scene $(s) --out $(COVERAGE)/$(s).tsv $(foreach k,$(call coverage_sets,$(s)),$(COVERAGE)/$(s)-set$(k).json),\
	   printf '# %s: fewer than 2 sets of %s runs at this scale\n' $(s) $(COVERAGE_SET_RUNS) > $(COVERAGE)/$(s).tsv) && ) true
	@awk '!/^(#|scene\t)/ || !seen[$$0]++' $(foreach s,$(COVERAGE_SCENES),$(COVERAGE)/$(s).tsv) > $@.$(tmp) && mv $@.$(tmp) $@

# The engine's own trade: rho after a fixed number of taps and the cost per
# tap when the stopping thresholds E_tr are divided or multiplied by 10 (the
# scenes share A-xi3's seed, so the kicks are the same).
ETR_SCENES := A-xi3-Etr-low A-xi3 A-xi3-Etr-high
ETR_TAPS = $(TAPS_A_xi3_Etr_low)
ETR_RUNS = $(words $(call runs_of,A-xi3-Etr-low))
etr_runs = $(wordlist 1,$(ETR_RUNS),$(call runs_of,$(1)))
$(ERRORS)/thresholds.tsv: $(call analysed,$(ETR_SCENES)) $(FIGURE_TOOLS)
	@echo "errors   rho and cost per tap against the stopping thresholds"
	@mkdir -p $(ERRORS)
	@printf 'E_tr factor\truns\trho at tap %s\tsem\tCPU ms per tap\tevents per tap\n' $(ETR_TAPS) > $@.$(tmp)
	@$(foreach s,$(ETR_SCENES),$(COLLECT) --table analysis_rho --x tap --y rho --where tap=$(ETR_TAPS) --mean \
	   --out $(ERRORS)/$(s).rho.tsv $(call etr_runs,$(s)) && \
	 $(COLLECT) --table timings --x tap --y cpu_seconds --where tap=1:$(ETR_TAPS) --out $(ERRORS)/$(s).cpu.tsv $(call etr_runs,$(s)) && \
	 $(COLLECT) --table taps --x tap --y events --where tap=1:$(ETR_TAPS) --out $(ERRORS)/$(s).events.tsv $(call etr_runs,$(s)) && \
	 printf '%s\t%s\t%s\t%s\t%s\t%s\n' $(if $(findstring low,$(s)),0.1,$(if $(findstring high,$(s)),10,1)) $(ETR_RUNS) \
	   $$(awk 'NR == 2 { print $$2, $$3 }' $(ERRORS)/$(s).rho.tsv) \
	   $$(awk 'NR > 1 { s += $$3; n++ } END { printf "%.1f", 1000 * s / n }' $(ERRORS)/$(s).cpu.tsv) \
	   $$(awk 'NR > 1 { s += $$3; n++ } END { printf "%.0f", s / n }' $(ERRORS)/$(s).events.tsv) >> $@.$(tmp) && ) true
	@mv $@.$(tmp) $@

# ---- the report -------------------------------------------------------------
REPORT_SCENES := $(sort $(FIG1_SCENES) $(FIG2_SCENES) $(FIG3_SCENES))

# The study's claims judged on these results (stages/claims, paper/claims.md)
# and the steady state of each scene read both ways; the connectivity at
# d_c = 1.02 d of the constant runs of Fig. 9(b), where A2 is, for C14.
CLAIMS := $(FIG_WORK)/claims
CLAIMS_BUDGET = $(if $(REPORT_BUDGET),$(wildcard figures/budget-$(SCALE)/budget.tsv))
# how long an arch lives at each intensity (`make arches`, committed in
# figures/arches-$(SCALE), made under the current model), for C10, where that scale has it
CLAIMS_ARCHES = $(if $(filter $(CURRENT_MODEL),$(or $(MODEL),$(CURRENT_MODEL))),$(wildcard figures/arches-$(SCALE)/*.persistence.tsv))
$(CLAIMS)/claims.tsv: $(FIGURES) $(FIG_OUT)/stopping.tsv $(call series,$(REPORT_SCENES)) $(CLAIMS_BUDGET) $(CLAIMS_ARCHES) \
                      $(FIGURE_TOOLS) $(BIN)/claims
	@echo "claims   the study's claims C1-C18 against these results"
	@mkdir -p $(CLAIMS)
	@$(COLLECT) --table analysis_contacts --x tap --y n1,n2,n3,n4,n5,n6 --where cutoff=1.02 --mean \
	   --out $(CLAIMS)/A2-connectivity.tsv $(call runs_of,A-xi3)
	@$(BIN)/claims --out $@ --steady $(CLAIMS)/steady.tsv --fits $(SERIES) --power $(FIG_WORK)/fig2 --figures $(FIG_OUT) \
	   --a2 $(CLAIMS)/A2-connectivity.tsv $(if $(CLAIMS_BUDGET),--budget $(CLAIMS_BUDGET)) \
	   $(foreach f,$(CLAIMS_ARCHES),--arches $(f)) \
	   $(foreach s,$(REPORT_SCENES),--scene $(s):$(XI_PERCENT_$(call var,$(s))):$(DISKS_$(call var,$(s)))) \
	   $(foreach s,$(FIG3_SCENES),$(if $(wildcard $(SERIES)/$(s).mu.json),--mobility $(s)))
# extra_from(fit.json, scenes): report's --extra argument, the fit and the scenes it is fitted from
extra_from = $(1)=$(call comma_list,$(2))
# The uncertainty budget of this scale (`make budget`, committed in
# figures/budget-$(SCALE)), a section of the report when the report's runs
# are of the model the budget measures: the current one.
REPORT_BUDGET := $(if $(filter $(CURRENT_MODEL),$(or $(MODEL),$(CURRENT_MODEL))),$(wildcard \
  figures/budget-$(SCALE)/budget-holds.tsv figures/budget-$(SCALE)/budget.png))
.PHONY: report
report: $(REPORT)
# (it cites the SHA-256 of the archive's SHA256SUMS: redrawn when that changes)
$(REPORT): $(FIGURES) $(ERRORS)/runs.tsv $(FIG_OUT)/errors.png $(COVERAGE)/coverage.tsv $(ERRORS)/thresholds.tsv $(FIG_OUT)/stopping.tsv \
           $(CLAIMS)/claims.tsv $(FIG7_V0) paper/claims.md paper/choices.md $(BIN)/report $(wildcard $(ARCHIVE_DIR)/SHA256SUMS) $(REPORT_BUDGET)
	@echo "report: $@"
	@mkdir -p $(dir $@)
	@$(BIN)/report --scale $(SCALE) --out $@ --figures $(FIG_OUT) --fits $(SERIES) \
	   --include paper/claims.md \
	   --tsv "The study's claims, verdict by verdict (claims --help; the rules: paper/claims.md)=$(CLAIMS)/claims.tsv" \
	   --tsv "The steady state read both ways: the plateau that ends the fast rise (fit/Drift.h), the mean over the last fifth of the taps and the fitted rho_inf, with the creep after the rise (mean and standard error over runs)=$(CLAIMS)/steady.tsv" \
	   --tsv "Error of tau and rho_inf against the runs fitted and their CPU time ($(ERR_SCENE))=$(ERRORS)/runs.tsv" \
	   --tsv "Do the quoted errors mean what they claim? Fits of disjoint sets of $(COVERAGE_SET_RUNS) runs=$(COVERAGE)/coverage.tsv" \
	   --image "Relative errors against CPU time ($(ERR_SCENE))=$(FIG_OUT)/errors.png" \
	   --tsv "The engine's trade: stopping thresholds E_tr against rho and cost (grains A, 3 %)=$(ERRORS)/thresholds.tsv" \
	   --tsv "$(STOPPING_TITLE)=$(FIG_OUT)/stopping.tsv" \
	   --tsv "Steady-state tail constant v0_pore of P(v) (grains A, Fig. 7; maximum likelihood over the bulk triangles with v >= the scenes' analysis.pores.tail_from, pooled over the runs and the last fifth of taps: collect tail)=$(FIG7_V0)" \
	   $(foreach g,A B,$(if $(wildcard $(FIG_WORK)/fig2/$(g).power.json),--extra $(call extra_from,$(FIG_WORK)/fig2/$(g).power.json,$(foreach x,$(FIG2_$(g)),$(g)-xi$(x))))) \
	   $(foreach s,$(FIG3_SCENES),$(if $(wildcard $(SERIES)/$(s).mu.json),--extra $(call extra_from,$(SERIES)/$(s).mu.json,$(s)))) \
	   $(if $(wildcard $(ARCHIVE_DIR)/SHA256SUMS),--provenance "archive=$(ARCHIVE_DIR): $(ARCHIVED_RUNS) of $(words $(PLANNED_RUNS)) runs read from it; SHA-256 of its SHA256SUMS $$(sha256sum $(ARCHIVE_DIR)/SHA256SUMS | cut -c1-64)") \
	   $(foreach f,$(filter %.tsv,$(REPORT_BUDGET)),--tsv "The uncertainty budget (make budget; every shift with its error in paper/budget-$(SCALE).md): per headline number, the choices the study leaves open that move it by more than its own bootstrap error=$(f)") \
	   $(foreach f,$(filter %.png,$(REPORT_BUDGET)),--image "The uncertainty budget as tornado charts: each choice's shift with its paired error; grey, the number's own bootstrap error=$(f)") \
	   --include paper/choices.md \
	   $(foreach s,$(REPORT_SCENES),--scene $(s) $(call runs_of,$(s)))
