// Times CGAL's Voronoi diagram as the dual of Delaunay_triangulation_2 (Epick, range insertion
// with indices): the circumcentre of every finite face, every edge's dual (segment or ray),
// and every vertex's cell as the circumcentres of its faces in order. `cgal_voronoi FILE REPS`.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "anchor_common.hpp"
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<uint32_t, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<uint32_t, K>;
using DT = CGAL::Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb, Fb>>;

int main(int argc, char **argv) {
  const std::vector<double> xy = read_points(argv[1]);
  const uint64_t n = xy.size() / 2;
  const int reps = std::stoi(argv[2]);
  std::vector<double> times;
  size_t nv = 0;
  for (int r = 0; r < reps; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    std::vector<std::pair<K::Point_2, uint32_t>> pts;
    pts.reserve(n);
    for (uint64_t i = 0; i < n; ++i) pts.push_back({K::Point_2(xy[2 * i], xy[2 * i + 1]), static_cast<uint32_t>(i)});
    DT dt(pts.begin(), pts.end());
    std::vector<K::Point_2> vertices;
    vertices.reserve(dt.number_of_faces());
    for (auto fit = dt.finite_faces_begin(); fit != dt.finite_faces_end(); ++fit) {
      fit->info() = static_cast<uint32_t>(vertices.size());
      vertices.push_back(dt.dual(fit));
    }
    size_t segments = 0, rays = 0;
    for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
      CGAL::Object o = dt.dual(e);
      if (CGAL::object_cast<K::Segment_2>(&o)) ++segments;
      else if (CGAL::object_cast<K::Ray_2>(&o)) ++rays;
    }
    std::vector<uint32_t> offsets(n + 1, 0), cells;
    cells.reserve(3 * vertices.size());
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
      auto fc = dt.incident_faces(v), done = fc;
      do {
        if (!dt.is_infinite(fc)) cells.push_back(fc->info());
      } while (++fc != done);
      offsets[v->info() + 1] = static_cast<uint32_t>(cells.size());
    }
    nv = vertices.size() + (segments + rays) * 0;
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("cgal %s %.4f %.1f %zu\n", set_name(argv[1]).c_str(), median(times), peak_mib(), nv);
}
