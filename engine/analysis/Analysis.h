// The observables of one static packing (Packing.h: positions, each disk's
// radius, the box's sides and floor, the nominal diameter d), computed only
// where asked (AnalysisSettings::wants): the bulk window and rho, the contact
// statistics, the Delaunay free volumes, the arches, the six-fold order. A
// packing whose settings do not ask for pores never builds a triangulation.
#pragma once

#include <optional>
#include <vector>

#include "AnalysisSettings.h"
#include "Arches.h"
#include "Contacts.h"
#include "FreeVolumes.h"
#include "Order.h"
#include "Window.h"

namespace tapsim {

struct PoreStatistics {
    int triangles = 0;      // finite triangles (Delaunay.h), each once
    int bulkTriangles = 0;  // all three corners in the bulk window
    double bulkArea = 0;    // sum of the bulk triangles' areas, L^2
    double poreArea = 0;    // sum of their pores v v_d (v_d = pi d^2 / 4), L^2
    FreeVolumeHistogram histogram;
    ExponentialTail tail;
};

struct PackingAnalysis {
    BulkWindow window;  // set when rho, contacts or pores are asked for
    std::optional<PackingFraction> rho;
    std::vector<ContactStatistics> contacts;  // one per cutoff
    std::optional<PoreStatistics> pores;
    std::optional<ArchAnalysis> arches;
    std::optional<OrderStatistics> order;
};

// friction: the grains' Coulomb mu (the arches' support rule). InputError if
// a window-based observable is asked for and the bulk window is empty or
// holds no disk centre.
PackingAnalysis analysePacking(const Packing& packing, const AnalysisSettings& settings, double friction);

}  // namespace tapsim
