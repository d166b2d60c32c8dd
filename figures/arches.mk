# How long an arch lives (`make arches`, data/arches; included by the
# Makefile): grains A at four intensities, analysed for arches at every tap;
# for each scene, how the arches of each tap of the second half live on at
# the next (archtrack --persistence), the claims table's C10. The entries
# keep positions and arch members at those taps only.
ARCHES_SCENES := A-xi0.1-arches A-xi0.5-arches A-xi1-arches A-xi3-arches
# persistence_taps(scene): the taps of its second half, T/2 .. T
persistence_taps = $(shell seq $$(( $(TAPS_$(call var,$(1))) / 2 )) $(TAPS_$(call var,$(1))))
$(foreach s,$(ARCHES_SCENES),$(foreach r,$(shell seq 0 $$(( $(words $(call runs_of,$(s))) - 1 ))),$(eval \
  ARCHIVE_POSITIONS_$(call var,$(s))_$(r) := $(call persistence_taps,$(s)))))

.PHONY: arches-tables
arches-tables: $(foreach s,$(ARCHES_SCENES),$(FIG_OUT)/$(s).persistence.tsv)
	@echo "arches: the persistence of $(words $(ARCHES_SCENES)) scenes of data/arches at SCALE=$(SCALE) in $(FIG_OUT)"
$(foreach s,$(ARCHES_SCENES),$(eval $(FIG_OUT)/$(s).persistence.tsv: $(call analysed,$(s)) $(BIN)/archtrack ; \
  @echo "arches   $(s): how the arches live on from tap to tap" && mkdir -p $(FIG_OUT) && \
  $(BIN)/archtrack --persistence --taps $$(call comma_list,$(call persistence_taps,$(s))) --out $$@ $(call runs_of,$(s))))
