# What the stopping rules did, per scene (included by the Makefile): rho at
# taps 10, 50 and the last, the events per tap, the disks each stopping path
# (data/README.md, "Zeno runs") stopped or touched and, where the scene
# analyses pores, the tail constant v0_pore of its steady-state P(v), in
# figures/$(SCALE)/stopping.tsv, a table of the report. `make convergence`
# draws the same table for data/convergence (each scene of data/scenes with
# one artificial threshold tightened by 10, or under model 2's rule, on the
# same seeds and so the same kicks) as the page paper/convergence-$(SCALE).md,
# with the fits of rho(t) beside it; `make core-check` for data/core-check
# (this engine against the previous model version's) as paper/core-check-$(SCALE).md.

STOPPING := $(FIG_WORK)/stopping
CHECK_SET ?= convergence
CONVERGENCE_PAGE := paper/$(CHECK_SET)-$(SCALE).md
CHECK_TITLE_convergence := Convergence of the artificial rules at scale \`$(SCALE)\` (make convergence)
CHECK_TITLE_core-check := This engine against the previous model version's at scale \`$(SCALE)\` (make core-check)
# The scenes of the table: those of the report (one intensity each), or with
# `make convergence` every scene of data/convergence.
STOPPING_SCENES ?= $(sort $(REPORT_SCENES) $(ETR_SCENES))
$(foreach s,$(filter-out $(REPORT_SCENES),$(STOPPING_SCENES)),$(eval $(call series_rule,$(s))))

# Per tap, mean over the taps 1..T of every run (collect groups them all under
# the scene's one xi): events and, from model 3 on, the disks each path touched.
PATHS_tapsim-model-2 := events,stopped_outright
PATHS_tapsim-model-3 := events,stopped_outright,net_stopped,detached_disks,slowed_disks,net_slowed_disks
PATHS_$(CURRENT_MODEL) := $(PATHS_tapsim-model-3)
# model 2 has no other paths: NaN in their columns
PAD_tapsim-model-2 := \tNaN\tNaN\tNaN\tNaN
# the mean columns of collect --mean (x, then y and y_sem pairs, then rows)
means_of = cut -f $(shell seq -s, 2 2 $$(( 2 * $(words $(subst $(comma), ,$(1))) )))
# rho_at(scene, tap, out): rho at a tap, mean and standard error over runs (NaN past the last tap)
rho_at = $(if $(shell [ $(2) -le $(or $(TAPS_$(call var,$(1))),0) ] && echo y),$(COLLECT) --table analysis_rho --x tap --y rho \
  --where tap=$(2) --mean --out $(3) $(call runs_of,$(1)),printf 'tap\trho\trho_sem\trows\n$(2)\tNaN\tNaN\t0\n' > $(3))

# stopping_v0(scene): its steady-state v0_pore (pooled_v0) in
# $(STOPPING)/scene/v0.tsv; NaN where its analysis computes no pores.
stopping_v0 = $(if $(filter pores,$(OBSERVABLES_$(call var,$(1)))),$(call pooled_v0,$(call runs_of,$(1)),$(call \
  steady,$(1)),$(STOPPING)/$(1)/v0.tsv),printf 'xi\tv0_pore\tv0_pore_error\ttail triangles\nNaN\tNaN\tNaN\t0\n' > $(STOPPING)/$(1)/v0.tsv)

define stopping_row
$(STOPPING)/$(1).tsv: $(call analysed,$(1)) $(FIGURE_TOOLS)
	@mkdir -p $(STOPPING)/$(1)
	@$(foreach t,10 50 $(TAPS_$(call var,$(1))),$(call rho_at,$(1),$(t),$(STOPPING)/$(1)/rho-$(t).tsv) && ) \
	 $(COLLECT) --table taps --x xi --y $(PATHS_$(MODEL_$(call var,$(1)))) --where tap=1:$(TAPS_$(call var,$(1))) \
	   --mean --out $(STOPPING)/$(1)/paths.tsv $(call runs_of,$(1)) && $$(call stopping_v0,$(1)) && \
	 { printf '%s\t%s\t%s' $(1) $(MODEL_$(call var,$(1))) $(words $(call runs_of,$(1))); \
	   for t in 10 50 $(TAPS_$(call var,$(1))); do printf '\t'; tail -n 1 $(STOPPING)/$(1)/rho-$$$$t.tsv | cut -f 2,3 | tr -d '\n'; done; \
	   printf '\t'; tail -n 1 $(STOPPING)/$(1)/paths.tsv | $(call means_of,$(PATHS_$(MODEL_$(call var,$(1))))) | tr -d '\n'; \
	   printf '$(PAD_$(MODEL_$(call var,$(1))))'; \
	   printf '\t'; tail -n 1 $(STOPPING)/$(1)/v0.tsv | cut -f 2,3 | tr -d '\n'; \
	   echo; } | awk -F'\t' -v OFS='\t' '{ for (i = 4; i <= NF; i++) if ($$$$i != "NaN") \
	     $$$$i = $$$$i < 10 ? sprintf("%.4f", $$$$i) : sprintf("%.0f", $$$$i); print }' > $$@.$(tmp) && mv $$@.$(tmp) $$@
endef
$(foreach s,$(STOPPING_SCENES),$(eval $(call stopping_row,$(s))))

$(FIG_OUT)/stopping.tsv: $(foreach s,$(STOPPING_SCENES),$(STOPPING)/$(s).tsv)
	@echo "stopping paths of $(words $(STOPPING_SCENES)) scenes: $@"
	@mkdir -p $(FIG_OUT)
	@{ printf 'scene\tmodel\truns\trho(10)\tsem\trho(50)\tsem\trho(last tap)\tsem\tevents per tap'; \
	   printf '\tstopped outright per tap\tnet stops per tap\tdisks detached per tap\tdisks slowed (study) per tap'; \
	   printf '\tdisks slowed (net) per tap\tv0_pore (last fifth of taps)\terror\n'; cat $^; } > $@.$(tmp) && mv $@.$(tmp) $@

STOPPING_TITLE = What the stopping rules did: rho at taps 10, 50 and the last (mean and standard error over runs); per tap (mean over taps 1 to the last and over runs) the events and the disks each path stopped or touched (model 2 counts only its outright stops); v0_pore of P(v) over the last fifth of taps (Fig. 7's estimator)

.PHONY: check-table
check-table: $(CONVERGENCE_PAGE)
	@echo "$(CHECK_SET): $(words $(STOPPING_SCENES)) scenes of $(SCENES_DIR) at SCALE=$(SCALE): $(CONVERGENCE_PAGE)"
$(CONVERGENCE_PAGE): $(FIG_OUT)/stopping.tsv $(call series,$(STOPPING_SCENES)) $(BIN)/report
	@$(BIN)/report --scale $(SCALE) --out $@ --fits $(SERIES) \
	   --title "$(CHECK_TITLE_$(CHECK_SET))" \
	   --tsv "$(STOPPING_TITLE)=$<" $(foreach s,$(STOPPING_SCENES),--scene $(s) $(call runs_of,$(s)))
