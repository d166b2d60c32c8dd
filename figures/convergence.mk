# Convergence of the artificial rules (included by the Makefile for `make
# convergence`). The scenes are data/convergence: each a scene of data/scenes
# (model 3, default thresholds), or that scene with one artificial threshold
# tightened by 10, or under model 2's rule, on the same seeds and so the same
# kicks. Writes figures/$(SCALE)/convergence.tsv and the page
# paper/convergence-$(SCALE).md: per scene the fits of rho(t) (report's
# table, bootstrap errors over runs), rho at taps 10, 50 and the last, the
# cost per tap and what each stopping path touched.

CONVERGENCE := $(FIG_WORK)/convergence
CONVERGENCE_PAGE := paper/convergence-$(SCALE).md
$(foreach s,$(PLANNED_SCENES),$(eval $(call series_rule,$(s))))

# Per tap, mean over the taps 1..T of every run (collect groups them all under
# their one xi): events and, for model 3, the disks each path touched.
PATHS_tapsim-model-2 := events,stopped_outright
PATHS_tapsim-model-3 := events,stopped_outright,net_stopped,detached_disks,slowed_disks,net_slowed_disks
# the mean columns of collect --mean (x, then y and y_sem pairs, then rows)
means_of = cut -f $(shell seq -s, 2 2 $$(( 2 * $(words $(subst $(comma), ,$(1))) )))

define convergence_row
$(CONVERGENCE)/$(1).tsv: $(call analysed,$(1)) | $(FIGURE_TOOLS)
	@mkdir -p $(CONVERGENCE)/$(1)
	@$(foreach t,10 50 $(TAPS_$(call var,$(1))),$(COLLECT) --table analysis_rho --x tap --y rho --where tap=$(t) \
	   --mean --out $(CONVERGENCE)/$(1)/rho-$(t).tsv $(call runs_of,$(1)) && ) \
	 $(COLLECT) --table taps --x xi --y $(PATHS_$(MODEL_$(call var,$(1)))) --where tap=1:$(TAPS_$(call var,$(1))) \
	   --mean --out $(CONVERGENCE)/$(1)/paths.tsv $(call runs_of,$(1)) && \
	 $(COLLECT) --table timings --x host --y cpu_seconds --where tap=1:$(TAPS_$(call var,$(1))) --mean \
	   --out $(CONVERGENCE)/$(1)/cpu.tsv $(call runs_of,$(1)) && \
	 { printf '%s\t%s\t%s' $(1) $(MODEL_$(call var,$(1))) $(words $(call runs_of,$(1))); \
	   for t in 10 50 $(TAPS_$(call var,$(1))); do printf '\t'; tail -n 1 $(CONVERGENCE)/$(1)/rho-$$$$t.tsv | cut -f 2,3 | tr -d '\n'; done; \
	   printf '\t'; tail -n 1 $(CONVERGENCE)/$(1)/cpu.tsv | cut -f 2 | tr -d '\n'; \
	   printf '\t'; tail -n 1 $(CONVERGENCE)/$(1)/paths.tsv | $(call means_of,$(PATHS_$(MODEL_$(call var,$(1))))) | tr -d '\n'; \
	   echo; } > $$@.tmp && mv $$@.tmp $$@
endef
$(foreach s,$(PLANNED_SCENES),$(eval $(call convergence_row,$(s))))

$(FIG_OUT)/convergence.tsv: $(foreach s,$(PLANNED_SCENES),$(CONVERGENCE)/$(s).tsv)
	@mkdir -p $(FIG_OUT)
	@{ printf 'scene\tmodel\truns\trho(10)\tsem\trho(50)\tsem\trho(last tap)\tsem\tCPU s per tap\tevents per tap'; \
	   printf '\tstopped outright per tap\tnet stops per tap\tdisks detached per tap\tdisks slowed (study) per tap'; \
	   printf '\tdisks slowed (net) per tap\n'; cat $^; } > $@.tmp && mv $@.tmp $@

.PHONY: convergence-table
convergence-table: $(CONVERGENCE_PAGE)
	@echo "convergence: $(words $(PLANNED_SCENES)) scenes of $(SCENES_DIR) at SCALE=$(SCALE): $(FIG_OUT)/convergence.tsv, $(CONVERGENCE_PAGE)"
$(CONVERGENCE_PAGE): $(FIG_OUT)/convergence.tsv $(call series,$(PLANNED_SCENES)) | $(BIN)/report
	@$(BIN)/report --scale $(SCALE) --out $@ --fits $(SERIES) \
	   --title "Convergence of the artificial rules at scale \`$(SCALE)\` (make convergence)" \
	   --tsv "rho at taps 10, 50 and the last (mean and standard error over runs); cost and the stopping paths, per tap (mean over taps 1 to the last and over runs; disks of N = 1000)=$<" \
	   $(foreach s,$(PLANNED_SCENES),--scene $(s) $(call runs_of,$(s)))
