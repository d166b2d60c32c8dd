// The Delaunay triangulation of the disk centres (CGAL's 2D Delaunay
// triangulation with exact predicates, inexact constructions). All use of
// CGAL is in Delaunay.cpp. Co-circular points (a square lattice) are split by
// CGAL's symbolic perturbation, deterministically for a given input order.
#pragma once

#include <array>
#include <vector>

#include "Vec2.h"

namespace tapsim {

// The finite triangles as triples of disk indices, counter-clockwise, each
// triple rotated so that its smallest index comes first, sorted. Fewer than
// three points, or all collinear: no triangle.
std::vector<std::array<int, 3>> delaunayTriangles(const std::vector<Vec2>& positions);

}  // namespace tapsim
