// packing_tool: the glue between tapsim packings and the LAMMPS benchmark
// (tests/bench/compare_lammps.sh). Built by that script with g++ against the
// project's own engine/analysis/Window.cpp, so that the packing fraction of
// a LAMMPS packing is measured by exactly the definition `analyse` uses
// (bulk window: WindowRule defaults, exact disk areas inside the window).
//
//   packing_tool to-data PACKING.json OUT.data
//       a tapsim-packing/1 document -> a LAMMPS data file (atom_style sphere,
//       2d box [0, width] x [0, 1.5 width], z slab [-0.5, 0.5]); diameter d,
//       density 1 (the input sets every mass to 1 afterwards).
//   packing_tool rho FILE [d width]
//       packing fraction in the bulk window. FILE is either a tapsim-packing/1
//       document (d and width read from it) or a LAMMPS dump written by
//       `write_dump all custom FILE id x y` (d and width then required).
//       Prints: rho window_yLo window_yHi surface_height disks_in_window
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Packing.h"
#include "Window.h"

using tapsim::Packing;
using tapsim::Vec2;

namespace {

// Equal disks of diameter d at the given centres, in a box of the given width
// (side walls, flat floor).
Packing equalDisks(std::vector<Vec2> positions, double d, double width) {
    const int n = static_cast<int>(positions.size());
    tapsim::Geometry box;
    box.width = width;
    return {std::move(positions), tapsim::equalBodies(n, d), std::vector<int>(static_cast<std::size_t>(n), 0), box, d};
}

Packing readJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    const auto j = nlohmann::json::parse(in);
    if (j.at("format") != "tapsim-packing/1") throw std::runtime_error(path + ": not tapsim-packing/1");
    std::vector<Vec2> positions;
    for (const auto& xy : j.at("positions")) positions.push_back({xy.at(0).get<double>(), xy.at(1).get<double>()});
    return equalDisks(std::move(positions), j.at("d").get<double>(), j.at("box").at("right").get<double>());
}

// LAMMPS `write_dump ... custom FILE id x y`: header lines "ITEM: ...", then
// "ITEM: ATOMS id x y" followed by one line per atom (any order).
Packing readDump(const std::string& path, double d, double width) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::string line;
    int n = -1;
    while (std::getline(in, line)) {
        if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
            std::getline(in, line);
            n = std::stoi(line);
        } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
            break;
        }
    }
    if (n <= 0) throw std::runtime_error(path + ": no atoms");
    std::vector<Vec2> positions(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
        long id;
        double x, y;
        if (!(in >> id >> x >> y) || id < 1 || id > n) throw std::runtime_error(path + ": bad atom line");
        positions[static_cast<std::size_t>(id - 1)] = {x, y};
    }
    return equalDisks(std::move(positions), d, width);
}

bool isJson(const std::string& path) {
    std::ifstream in(path);
    char c = 0;
    in >> c;
    return c == '{';
}

int toData(const std::string& jsonPath, const std::string& outPath) {
    const Packing p = readJson(jsonPath);
    std::ofstream out(outPath);
    out.precision(17);
    out << "tapsim packing " << jsonPath << " (tests/bench/lammps/packing_tool to-data)\n\n"
        << p.size() << " atoms\n1 atom types\n\n"
        << "0 " << p.geometry.width << " xlo xhi\n"
        << "0 " << 1.5 * p.geometry.width << " ylo yhi\n"
        << "-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
    // atom_style sphere: atom-ID atom-type diameter density x y z
    for (std::size_t i = 0; i < p.position.size(); ++i)
        out << i + 1 << " 1 " << p.d << " 1 " << p.position[i].x << ' ' << p.position[i].y << " 0\n";
    return out ? 0 : 1;
}

int rho(const Packing& p) {
    const tapsim::WindowRule rule;  // the project's default window (as `analyse`)
    const auto w = tapsim::bulkWindow(p, rule);
    if (w.rect.yHi <= w.rect.yLo) throw std::runtime_error("packing too shallow for the bulk window");
    const auto pf = tapsim::packingFraction(p, w.rect);
    std::printf("%.6f %.5f %.5f %.5f %d\n", pf.rho, w.rect.yLo, w.rect.yHi, w.surfaceHeight, pf.disksInWindow);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const std::vector<std::string> a(argv + 1, argv + argc);
        if (a.size() == 3 && a[0] == "to-data") return toData(a[1], a[2]);
        if (a.size() == 2 && a[0] == "rho") return rho(readJson(a[1]));
        if (a.size() == 4 && a[0] == "rho")
            return rho(isJson(a[1]) ? readJson(a[1]) : readDump(a[1], std::stod(a[2]), std::stod(a[3])));
        std::fprintf(stderr, "usage: packing_tool to-data PACKING.json OUT.data | rho FILE [d width]\n");
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "packing_tool: %s\n", e.what());
        return 2;
    }
}
