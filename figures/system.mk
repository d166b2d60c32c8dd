# Beyond the study's system (`make system`, data/system; included by the
# Makefile): grains A at 3 % as equal disks between walls on a flat floor,
# beside a size mixture, periodic sides and a rough floor (engine/System.h).
# One figure: rho(t) of each, and the last packing of each new one drawn
# (disks by species, the rough floor's fixed disks dark). The entries keep
# positions at that tap only.
SYSTEM_SCENES := A-xi3 A-xi3-bidisperse A-xi3-periodic A-xi3-rough
SYSTEM_DRAWN := $(wordlist 2,4,$(SYSTEM_SCENES))
# (A-xi3's series is figures.mk's, of Fig. 1)
$(foreach s,$(filter-out $(FIG1_SCENES),$(SYSTEM_SCENES)),$(eval $(call series_rule,$(s))))
$(foreach s,$(SYSTEM_DRAWN),$(eval ARCHIVE_POSITIONS_$(call var,$(s))_0 := $(TAPS_$(call var,$(s)))))

.PHONY: system-figure
system-figure: $(FIG_OUT)/system.png
	@echo "system: $(words $(SYSTEM_SCENES)) scenes of data/system at SCALE=$(SCALE): $(FIG_OUT)/system.png"
$(FIG_OUT)/system.png: $(call series,$(SYSTEM_SCENES)) $(call analysed,$(SYSTEM_DRAWN)) figures/system.gp \
                       $(FIGURE_SOURCES) $(BIN)/runinfo
	@$(call announce,system,rho(t) of four systems and the last packing of three)
	@mkdir -p $(FIG_OUT) $(FIG_WORK)/system
	@$(foreach s,$(SYSTEM_DRAWN),$(BIN)/runinfo $(firstword $(call runs_of,$(s))) --export $(TAPS_$(call var,$(s))) \
	   --tsv --out $(FIG_WORK)/system/$(s).tsv &&) true
	@$(call blocks,$(FIG_OUT)/system.tsv,$(foreach s,$(SYSTEM_SCENES),$(SERIES)/$(s).mean.tsv) \
	   $(foreach s,$(SYSTEM_DRAWN),$(FIG_WORK)/system/$(s).tsv))
	@gnuplot -e "data='$(FIG_OUT)/system.tsv'; out='$(FIG_OUT)/system'" figures/system.gp

# One tap of the mixture filmed (A-xi3-bidisperse-tap: the scene's key
# "frames"), as an animated GIF.
SYSTEM_FILMED := A-xi3-bidisperse-tap
system-figure: $(FIG_OUT)/tap.gif
$(FIG_OUT)/tap.gif: $(call analysed,$(SYSTEM_FILMED)) figures/tap.gp $(BIN)/runinfo
	@$(call announce,tap,one tap of the mixture filmed from the kick to rest)
	@mkdir -p $(FIG_OUT) $(FIG_WORK)/system
	@$(BIN)/runinfo $(firstword $(call runs_of,$(SYSTEM_FILMED))) --frames --out $(FIG_WORK)/system/tap.tsv
	@gnuplot -e "data='$(FIG_WORK)/system/tap.tsv'; out='$(FIG_OUT)/tap'; what='a 1 : 1.4 mixture, tap 10 at 3 %'" figures/tap.gp
