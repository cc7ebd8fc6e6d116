// CGAL's side of the meshing benchmark: `cgal_mesh MODE FILE.poly REPS` with MODE cdt
// (Constrained_Delaunay_triangulation_2 from the points and segments, then the domain marked
// by the nesting of the constraints from the infinite face, as CGAL's polygon-with-holes
// example does), or q30 / q33 / q34 (Mesh_2's refine_Delaunay_mesh_2 with the shape bound
// B = sin^2 of the angle, no size bound, the hole seeds as seeds of regions not to mesh).
// Prints the line mesh_rs prints: the median time from the graph in memory to the mesh.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "anchor_common.hpp"

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;

struct Poly {
  std::vector<Point> points;
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  std::vector<Point> holes;
};

// The benchmark's own .poly files: 0-based, no attributes, markers or regions.
static Poly read_poly(const char *path) {
  std::ifstream f(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(f, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream s(line);
    std::vector<std::string> row;
    for (std::string w; s >> w;) row.push_back(w);
    if (!row.empty()) rows.push_back(row);
  }
  Poly p;
  std::size_t r = 0, n = std::stoul(rows[r++][0]);
  for (std::size_t i = 0; i < n; ++i, ++r) p.points.emplace_back(std::stod(rows[r][1]), std::stod(rows[r][2]));
  std::size_t m = std::stoul(rows[r++][0]);
  for (std::size_t i = 0; i < m; ++i, ++r) p.segments.emplace_back(std::stoul(rows[r][1]), std::stoul(rows[r][2]));
  std::size_t k = std::stoul(rows[r++][0]);
  for (std::size_t i = 0; i < k; ++i, ++r) p.holes.emplace_back(std::stod(rows[r][1]), std::stod(rows[r][2]));
  return p;
}

static double smallest_angle_deg(const Point &a, const Point &b, const Point &c) {
  auto ang = [](const Point &o, const Point &p, const Point &q) {
    double ux = p.x() - o.x(), uy = p.y() - o.y(), wx = q.x() - o.x(), wy = q.y() - o.y();
    return std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy) * 180.0 / M_PI;
  };
  return std::min({ang(a, b, c), ang(b, c, a), ang(c, a, b)});
}

struct Stats {
  long triangles = 0;
  double min_angle = 180, mean_angle = 0;
  void add(const Point &a, const Point &b, const Point &c) {
    double s = smallest_angle_deg(a, b, c);
    ++triangles;
    min_angle = std::min(min_angle, s);
    mean_angle += s;
  }
};

// CDT with the nesting depth of each face as its info.
using CdtVb = CGAL::Triangulation_vertex_base_2<K>;
using CdtFb = CGAL::Constrained_triangulation_face_base_2<K, CGAL::Triangulation_face_base_with_info_2<int, K>>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<CdtVb, CdtFb>,
                                                       CGAL::Exact_predicates_tag>;

static Stats run_cdt(const Poly &p) {
  Cdt cdt;
  cdt.insert_constraints(p.points.begin(), p.points.end(), p.segments.begin(), p.segments.end());
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  // Nesting depth by breadth-first search from the infinite face, one more across a constraint.
  std::deque<Cdt::Face_handle> border{cdt.infinite_face()};
  cdt.infinite_face()->info() = 0;
  while (!border.empty()) {
    std::deque<Cdt::Face_handle> queue{border.front()};
    border.pop_front();
    int level = queue.front()->info();
    while (!queue.empty()) {
      Cdt::Face_handle f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info() != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          n->info() = level + 1;
          border.push_back(n);
        } else {
          n->info() = level;
          queue.push_back(n);
        }
      }
    }
  }
  Stats s;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() % 2 == 1) s.add(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
  return s;
}

using MVb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using MFb = CGAL::Delaunay_mesh_face_base_2<K>;
using MCdt = CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<MVb, MFb>>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<MCdt>;

static Stats run_mesh(const Poly &p, double angle_deg) {
  MCdt cdt;
  cdt.insert_constraints(p.points.begin(), p.points.end(), p.segments.begin(), p.segments.end());
  const double s = std::sin(angle_deg * M_PI / 180.0);
  CGAL::refine_Delaunay_mesh_2(cdt, p.holes.begin(), p.holes.end(), Criteria(s * s, 0.0), false);
  Stats st;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain()) st.add(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
  return st;
}

int main(int argc, char **argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: cgal_mesh MODE FILE.poly REPS\n");
    return 2;
  }
  const std::string mode = argv[1];
  const Poly p = read_poly(argv[2]);
  const int reps = std::atoi(argv[3]);
  double angle = 0;
  if (mode == "q30") angle = 30;
  else if (mode == "q33") angle = 33;
  else if (mode == "q34") angle = 34;
  else if (mode != "cdt") {
    std::fprintf(stderr, "cgal_mesh: mode %s is not one of cdt, q30, q33, q34\n", mode.c_str());
    return 2;
  }
  std::vector<double> times;
  Stats st;
  for (int r = 0; r < reps; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    st = mode == "cdt" ? run_cdt(p) : run_mesh(p, angle);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("cgal %s %s %.4f %.1f %ld %.3f %.3f\n", mode.c_str(), set_name(argv[2]).c_str(), median(times),
              peak_mib(), st.triangles, st.min_angle, st.mean_angle / std::max(1L, st.triangles));
  return 0;
}
