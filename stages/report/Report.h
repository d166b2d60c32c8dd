// The Markdown page of one scale's reproduction (the report stage),
// generated from the fit results and the run files, never typed: every
// figure, the fitted quantities with their errors and the CPU time of the
// runs behind them.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace tapsim {

// A scene of the page: its name (its fit: FITS/NAME.ml.json) and its run files.
struct SceneRuns {
    std::string name;
    std::vector<std::string> runs;
};

// (title, file or value) pairs of the options TITLE=FILE and WHAT=VALUE
using TitledItems = std::vector<std::pair<std::string, std::string>>;

// What the page holds, in its order. The caller has checked the options
// (each scene has run files and is given once, no file given twice, the
// figures exist, the page is none of the inputs); the page checks what it
// reads.
struct ReportContent {
    std::string title, scale;
    std::filesystem::path fits;      // the folder of the NAME.ml.json fits
    std::vector<SceneRuns> scenes;
    std::vector<std::string> extras;  // 'FIT.json[=SCENE,...]'
    TitledItems tables, images, provenance;
    std::vector<std::string> includes;
    bool figures = false;                          // the section of the figures
    std::vector<std::filesystem::path> figurePngs;  // FIGURES/figN.png
    std::filesystem::path out;                     // the page: links are relative to its folder
};

// The page. InputError if the run files of a scene are not complete runs of
// one scene and model version, each run index once, as many as its fit has
// runs; for a fit that is not a result of `fit` (NAME.ml.json not one of the
// mittag-leffler law); for an --extra naming a scene the page does not hold;
// for a --tsv table whose rows do not have the columns of its header.
std::string reportPage(const ReportContent& content);

}  // namespace tapsim
