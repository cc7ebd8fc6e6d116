// Times CGAL's Delaunay_triangulation_2 (Epick, range insertion with input indices as vertex
// info) on one binary point file: `cgal_delaunay FILE REPS`. Prints the same line as
// delaunay_rs: tool, set, median seconds (coordinates to index triples), peak MiB, triangles.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "anchor_common.hpp"
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<uint32_t, K>;
using DT = CGAL::Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb>>;

int main(int argc, char **argv) {
  const std::vector<double> xy = read_points(argv[1]);
  const uint64_t n = xy.size() / 2;
  const int reps = std::stoi(argv[2]);
  std::vector<double> times;
  size_t tris = 0;
  for (int r = 0; r < reps; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    std::vector<std::pair<K::Point_2, uint32_t>> pts;
    pts.reserve(n);
    for (uint64_t i = 0; i < n; ++i) pts.push_back({K::Point_2(xy[2 * i], xy[2 * i + 1]), static_cast<uint32_t>(i)});
    DT dt(pts.begin(), pts.end());
    std::vector<std::array<uint32_t, 3>> out;
    out.reserve(dt.number_of_faces());
    for (auto fit = dt.finite_faces_begin(); fit != dt.finite_faces_end(); ++fit)
      out.push_back({fit->vertex(0)->info(), fit->vertex(1)->info(), fit->vertex(2)->info()});
    tris = out.size();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("cgal %s %.4f %.1f %zu\n", set_name(argv[1]).c_str(), median(times), peak_mib(), tris);
}
