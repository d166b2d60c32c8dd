#include "Delaunay.h"

#include <algorithm>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace tapsim {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase>;
using Triangulation = CGAL::Delaunay_triangulation_2<Kernel, DataStructure>;

using RegularVertexBase =
    CGAL::Triangulation_vertex_base_with_info_2<int, Kernel, CGAL::Regular_triangulation_vertex_base_2<Kernel>>;
using RegularDataStructure =
    CGAL::Triangulation_data_structure_2<RegularVertexBase, CGAL::Regular_triangulation_face_base_2<Kernel>>;
using RegularTriangulation = CGAL::Regular_triangulation_2<Kernel, RegularDataStructure>;

// The centres to triangulate, each with its info: the disk index i, or n + i
// for its image across the seam (periodic sides only).
template <typename Point, typename MakePoint>
std::vector<std::pair<Point, int>> centres(const Packing& packing, MakePoint point) {
    const int n = packing.size();
    const Geometry& g = packing.geometry;
    std::vector<std::pair<Point, int>> points;
    points.reserve(g.periodic() ? 2 * n : n);
    for (int i = 0; i < n; ++i) points.emplace_back(point(packing.position[i], i), i);
    if (g.periodic())
        for (int i = 0; i < n; ++i) {
            const Vec2 p = packing.position[i];
            points.emplace_back(point({p.x < 0.5 * g.width ? p.x + g.width : p.x - g.width, p.y}, i), n + i);
        }
    return points;
}

template <typename T, typename Point>
std::vector<std::array<int, 3>> triangles(const std::vector<std::pair<Point, int>>& points, int n) {
    T t;
    t.insert(points.begin(), points.end());  // spatially sorted insertion
    std::vector<std::array<int, 3>> out;
    out.reserve(2 * static_cast<std::size_t>(n));
    for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
        std::array<int, 3> v = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
        const auto disk = [n](int info) { return info < n ? info : info - n; };
        const auto first = std::min_element(v.begin(), v.end(), [&](int a, int b) { return disk(a) < disk(b); });
        if (*first >= n) continue;  // the copy of this triangle whose first corner is the disk itself is kept
        std::rotate(v.begin(), first, v.end());
        for (int& k : v) k = disk(k);
        out.push_back(v);
    }
    std::sort(out.begin(), out.end());
    return out;
}
}  // namespace

bool allOfNominalDiameter(const Packing& packing) {
    return std::all_of(packing.body.begin(), packing.body.end(),
                       [&](const Body& b) { return b.radius == 0.5 * packing.d; });
}

std::vector<std::array<int, 3>> delaunayTriangles(const Packing& packing) {
    const int n = packing.size();
    if (allOfNominalDiameter(packing))
        return triangles<Triangulation>(
            centres<Kernel::Point_2>(packing, [](Vec2 p, int) { return Kernel::Point_2(p.x, p.y); }), n);
    return triangles<RegularTriangulation>(centres<Kernel::Weighted_point_2>(packing,
                                                                             [&](Vec2 p, int i) {
                                                                                 const double r = packing.radius(i);
                                                                                 return Kernel::Weighted_point_2(
                                                                                     Kernel::Point_2(p.x, p.y), r * r);
                                                                             }),
                                           n);
}

}  // namespace tapsim
