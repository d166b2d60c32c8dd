// The inputs of the claims table (Claims.h), read from the figure pipeline's
// files: the fits of each scene, the figures' data files, the budget's
// table. Every file is named in the error when it is not what is expected.
#pragma once

#include <string>
#include <vector>

#include "Claims.h"

namespace tapsim {

struct ClaimFiles {
    std::string fits;     // DIR: NAME.ml.json, NAME.se.json, NAME.runs.tsv (and for mobility NAME.mu.json, NAME.mean.tsv, NAME.mu.mean.tsv)
    std::string power;    // DIR: GRAINS.power.json
    std::string figures;  // DIR: fig4.tsv ... fig11.tsv and stopping.tsv
    std::string a2;       // the connectivity numbers at d_c = 1.02 d of the constant runs of Fig. 9(b)
    std::string budget;   // the budget's table ("": none)
    struct Scene {
        std::string name;
        double xi;  // percent
        int disks;
    };
    std::vector<Scene> scenes;
    std::vector<std::string> mobility;  // scenes with an Eq. 13 fit
    std::vector<std::string> arches;  // the arches' persistence at one intensity each (archtrack --persistence)
};

ClaimInputs readClaimInputs(const ClaimFiles& files);

// The blocks of a figure's data file (figures.mk's blocks: "# NAME" then a
// table, blocks apart by blank lines), by name; a file of one table without
// a heading is one block named `single`.
std::map<std::string, Block> readBlocks(const std::string& path, const std::string& single);

// A file of one table (a header line, then rows): InputError otherwise.
Block readTable(const std::string& path);

}  // namespace tapsim
