#include "Delaunay.h"

#include <algorithm>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace tapsim {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase>;
using Triangulation = CGAL::Delaunay_triangulation_2<Kernel, DataStructure>;
}  // namespace

std::vector<std::array<int, 3>> delaunayTriangles(const std::vector<Vec2>& positions) {
    std::vector<std::pair<Kernel::Point_2, int>> points;
    points.reserve(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i)
        points.emplace_back(Kernel::Point_2(positions[i].x, positions[i].y), static_cast<int>(i));
    const Triangulation t(points.begin(), points.end());  // spatially sorted insertion
    std::vector<std::array<int, 3>> triangles;
    triangles.reserve(2 * positions.size());
    for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
        std::array<int, 3> v = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
        std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
        triangles.push_back(v);
    }
    std::sort(triangles.begin(), triangles.end());
    return triangles;
}

}  // namespace tapsim
