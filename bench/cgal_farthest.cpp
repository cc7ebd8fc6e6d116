// Times the farthest-point Delaunay triangulation by CGAL: convex_hull_3 of the points lifted
// to z = x^2 + y^2, its upper faces as index triples. `cgal_farthest FILE REPS`; prints
// tool, set, median seconds, peak MiB, triangles.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "anchor_common.hpp"
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = K::Point_3;
using SM = CGAL::Surface_mesh<Point3>;

int main(int argc, char **argv) {
  const std::vector<double> xy = read_points(argv[1]);
  const uint64_t n = xy.size() / 2;
  const int reps = std::stoi(argv[2]);
  std::vector<double> times;
  size_t tris = 0;
  for (int r = 0; r < reps; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    std::vector<Point3> lifted;
    lifted.reserve(n);
    std::map<std::pair<double, double>, uint32_t> index;
    for (uint64_t i = 0; i < n; ++i)
      lifted.push_back(Point3(xy[2 * i], xy[2 * i + 1], xy[2 * i] * xy[2 * i] + xy[2 * i + 1] * xy[2 * i + 1]));
    SM hull;
    CGAL::convex_hull_3(lifted.begin(), lifted.end(), hull);
    std::vector<std::array<uint32_t, 3>> out;
    // Index the hull's vertices only (the others are not needed to name triangles).
    for (auto v : hull.vertices()) index[{hull.point(v).x(), hull.point(v).y()}] = 0;
    for (uint64_t i = 0; i < n; ++i) {
      auto it = index.find({xy[2 * i], xy[2 * i + 1]});
      if (it != index.end()) it->second = static_cast<uint32_t>(i);
    }
    for (auto fc : hull.faces()) {
      std::array<Point3, 3> p;
      int k = 0;
      for (auto v : hull.vertices_around_face(hull.halfedge(fc)))
        if (k < 3) p[k++] = hull.point(v);
      if (CGAL::cross_product(p[1] - p[0], p[2] - p[0]).z() <= 0) continue;
      out.push_back({index[{p[0].x(), p[0].y()}], index[{p[1].x(), p[1].y()}], index[{p[2].x(), p[2].y()}]});
    }
    tris = out.size();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("cgal %s %.4f %.1f %zu\n", set_name(argv[1]).c_str(), median(times), peak_mib(), tris);
}
