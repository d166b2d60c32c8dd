// Mobility (paper/model.md, "Mobility"; Eq. 10): mu(t) = -(1/N) sum_i [y_i(t+1) - y_i(t)] / d,
// in disk diameters per tap, for one run (the average over runs is taken
// downstream). The sum over all disks is N times the change of the mean
// centre height, so mu(t) = -(com(t+1) - com(t)) / d with com the run file's
// taps.com_height: no positions are needed, and every tap has it.
#pragma once

namespace tapsim {

inline double mobility(double comHeightNow, double comHeightNext, double d) {
    return -(comHeightNext - comHeightNow) / d;
}

}  // namespace tapsim
