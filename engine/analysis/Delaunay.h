// The triangulation of a packing's disk centres whose triangles hold the pores
// (FreeVolumes.h). All use of CGAL is in Delaunay.cpp (exact predicates,
// inexact constructions).
//
// Disks all of the nominal diameter d: the Delaunay triangulation of the
// centres, as the study takes it. Disks of unequal radii: the regular
// (weighted Delaunay) triangulation of the centres with weights r_i^2, the
// dual of the radical (power, Laguerre) tessellation, the standard
// tessellation of polydisperse packings (Gellatly & Finney, J. Non-Cryst.
// Solids 50, 313 (1982)). Why this one: the cell boundary of two touching
// disks is their common tangent, and a point of disk i has a power
// |p - c|^2 - r^2 <= 0 with respect to i and >= 0 with respect to every disk
// that does not cover it, so each cell holds its whole disk (the disks do not
// overlap) and every disk is a vertex; the Delaunay triangulation of the
// centres instead lets a small disk's triangles reach across a larger
// neighbour. Its edges are straight, so a pore is a triangle less three
// sectors (unlike the curved additively weighted tessellation), and for
// equal weights it is the Delaunay triangulation.
//
// Periodic sides: the centres are triangulated with one image of every disk,
// one period away on the side of its nearer seam (x + width for x < width/2,
// else x - width), and of the triangles with a corner at an original centre
// each is kept once: the copy whose corner of smallest disk index is that
// disk itself, not its image. Co-circular points are split by CGAL's symbolic
// perturbation, deterministically for a given input; four co-circular centres
// across the seam (measure zero in a real packing) may be split differently in
// the two copies.
#pragma once

#include <array>
#include <vector>

#include "Packing.h"

namespace tapsim {

// Every disk has the radius d/2 (the packing's bodies are equal disks).
bool allOfNominalDiameter(const Packing& packing);

// The finite triangles as triples of disk indices, counter-clockwise (with
// the corners placed by the nearest image from the first), each triple
// rotated so that its smallest index comes first, sorted. Fewer than three
// points, or all collinear: no triangle.
std::vector<std::array<int, 3>> delaunayTriangles(const Packing& packing);

}  // namespace tapsim
