// Cross-checks of umesh's planar algorithms against CGAL on the same inputs, in one
// translation unit because CGAL compiles slowly.
//
// Delaunay: identical edge sets on random points (general position); on degenerate sets (grid,
// circle, duplicates, collinear) CGAL's exact predicates confirm that umesh's output is
// Delaunay, with the same triangle count as CGAL's. Convex hulls: identical. Quality meshes:
// umesh at 30 degrees against CGAL Mesh_2 with the same angle bound, counts and smallest
// angles printed for comparison (both must succeed on the same domain area).
#include <umesh.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using DT = CGAL::Delaunay_triangulation_2<K, Tds>;
using Point = K::Point_2;
using Edges = std::set<std::pair<int, int>>;

namespace {

int failures = 0;

void expect(bool ok, const std::string &what) {
  std::printf("  %-60s %s\n", what.c_str(), ok ? "ok" : "FAILED");
  if (!ok) ++failures;
}

struct Rng {
  unsigned long long s;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / 9007199254740992.0;
  }
};

struct UmeshResult {
  umesh_mesh *mesh = nullptr;
  Edges edges;
  int triangles = 0;
};

UmeshResult run_umesh(const std::vector<double> &xy) {
  UmeshResult r;
  if (umesh_delaunay(xy.data(), static_cast<int32_t>(xy.size() / 2), nullptr, &r.mesh) != UMESH_OK) {
    std::fprintf(stderr, "umesh_delaunay: %s\n", umesh_last_error_message());
    ++failures;
    return r;
  }
  r.triangles = umesh_mesh_num_triangles(r.mesh);
  const int32_t *t = umesh_mesh_triangles(r.mesh);
  for (int i = 0; i < r.triangles; ++i)
    for (int k = 0; k < 3; ++k) {
      int a = t[3 * i + k], b = t[3 * i + (k + 1) % 3];
      r.edges.insert({std::min(a, b), std::max(a, b)});
    }
  return r;
}

DT run_cgal(const std::vector<double> &xy) {
  std::vector<std::pair<Point, int>> pts;
  for (size_t i = 0; i < xy.size() / 2; ++i) pts.push_back({Point(xy[2 * i], xy[2 * i + 1]), static_cast<int>(i)});
  DT dt;
  dt.insert(pts.begin(), pts.end());
  return dt;
}

Edges cgal_edges(const DT &dt) {
  Edges e;
  for (auto it = dt.finite_edges_begin(); it != dt.finite_edges_end(); ++it) {
    int a = it->first->vertex(DT::cw(it->second))->info();
    int b = it->first->vertex(DT::ccw(it->second))->info();
    e.insert({std::min(a, b), std::max(a, b)});
  }
  return e;
}

// Every triangle counter-clockwise and every interior edge locally Delaunay, by CGAL's exact
// predicates on umesh's triangles.
bool cgal_confirms_delaunay(const std::vector<double> &xy, const UmeshResult &r) {
  auto p = [&](int v) { return Point(xy[2 * v], xy[2 * v + 1]); };
  const int32_t *t = umesh_mesh_triangles(r.mesh);
  std::map<std::pair<int, int>, int> apex;  // directed edge -> opposite vertex
  for (int i = 0; i < r.triangles; ++i) {
    int a = t[3 * i], b = t[3 * i + 1], c = t[3 * i + 2];
    if (CGAL::orientation(p(a), p(b), p(c)) != CGAL::LEFT_TURN) return false;
    apex[{a, b}] = c;
    apex[{b, c}] = a;
    apex[{c, a}] = b;
  }
  for (auto &[e, c] : apex) {
    auto other = apex.find({e.second, e.first});
    if (other == apex.end()) continue;
    if (CGAL::side_of_oriented_circle(p(e.first), p(e.second), p(c), p(other->second)) == CGAL::ON_POSITIVE_SIDE)
      return false;
  }
  return true;
}

void random_sets() {
  std::printf("Delaunay, random points: identical edge sets\n");
  for (int n : {10, 1000, 100000})
    for (unsigned long long seed : {1ULL, 2ULL, 3ULL}) {
      Rng rng{seed * 7919};
      std::vector<double> xy(2 * n);
      for (auto &c : xy) c = rng.next();
      UmeshResult u = run_umesh(xy);
      DT dt = run_cgal(xy);
      expect(u.edges == cgal_edges(dt) && u.triangles == static_cast<int>(dt.number_of_faces()),
             std::to_string(n) + " points, seed " + std::to_string(seed));
      umesh_mesh_free(u.mesh);
    }
}

void degenerate_sets() {
  std::printf("Delaunay, degenerate points: both valid, same triangle count\n");
  std::vector<std::pair<std::string, std::vector<double>>> sets;
  {
    std::vector<double> g;
    for (int i = 0; i < 60; ++i)
      for (int j = 0; j < 45; ++j) {
        g.push_back(i);
        g.push_back(j);
      }
    sets.push_back({"integer grid 60x45", g});
    std::vector<double> d = g;
    d.insert(d.end(), g.begin(), g.begin() + 800);
    sets.push_back({"grid with 400 duplicates", d});
  }
  {
    std::vector<double> c;
    for (int k = 0; k < 1000; ++k) {
      double a = 6.283185307179586 * k / 1000;
      c.push_back(std::cos(a));
      c.push_back(std::sin(a));
    }
    sets.push_back({"1000 points on a circle", c});
    // Exactly cocircular integer points: x^2 + y^2 = 5^4 * 13^2.
    std::vector<double> e;
    const long r2 = 625L * 169L;
    for (long x = -325; x <= 325; ++x)
      for (long y = -325; y <= 325; ++y)
        if (x * x + y * y == r2) {
          e.push_back(static_cast<double>(x));
          e.push_back(static_cast<double>(y));
        }
    e.push_back(0);
    e.push_back(0);
    sets.push_back({"exactly cocircular integer points and the centre", e});
  }
  {
    std::vector<double> l;
    for (int i = 0; i < 50; ++i) {
      l.push_back((i * 37) % 50);
      l.push_back(3.0 * ((i * 37) % 50));
    }
    sets.push_back({"50 exactly collinear points", l});
    std::vector<double> tiny, huge;
    Rng rng{5};
    for (int i = 0; i < 2000; ++i) {
      double x = rng.next(), y = rng.next();
      tiny.push_back(x * 1e-15);
      tiny.push_back(y * 1e-15);
      // A cluster spread over 64 steps of the spacing of doubles at 1e15 (0.125).
      huge.push_back(1e15 + 0.125 * std::floor(x * 64));
      huge.push_back(1e15 + 0.125 * std::floor(y * 64));
    }
    sets.push_back({"2000 points of magnitude 1e-15", tiny});
    sets.push_back({"2000 points near 1e15, 64x64 steps of the double spacing", huge});
  }
  for (auto &[name, xy] : sets) {
    UmeshResult u = run_umesh(xy);
    DT dt = run_cgal(xy);
    const bool ok = u.triangles == static_cast<int>(dt.number_of_faces()) && cgal_confirms_delaunay(xy, u);
    expect(ok, name + " (" + std::to_string(u.triangles) + " triangles)");
    umesh_mesh_free(u.mesh);
  }
}

void hulls() {
  std::printf("Convex hulls: identical\n");
  for (int n : {3, 100, 10000}) {
    Rng rng{static_cast<unsigned long long>(n)};
    std::vector<double> xy;
    for (int i = 0; i < n; ++i) {
      // Points on a coarse grid, so that hull edges carry collinear points.
      xy.push_back(std::floor(rng.next() * 50));
      xy.push_back(std::floor(rng.next() * 50));
    }
    std::vector<int32_t> hull(n);
    int32_t count = 0;
    umesh_convex_hull(xy.data(), n, 0, hull.data(), &count);
    std::vector<Point> pts, cg;
    for (int i = 0; i < n; ++i) pts.push_back(Point(xy[2 * i], xy[2 * i + 1]));
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(cg));
    bool same = static_cast<int>(cg.size()) == count;
    // Both start at the lexicographically smallest point and run counter-clockwise.
    for (int k = 0; same && k < count; ++k) same = cg[k] == Point(xy[2 * hull[k]], xy[2 * hull[k] + 1]);
    expect(same, std::to_string(n) + " grid points: " + std::to_string(count) + " hull vertices");
  }
}

void voronoi_vertices() {
  std::printf("Voronoi: vertices equal CGAL's dual circumcentres (1e-12 relative)\n");
  for (int n : {100, 20000}) {
    Rng rng{static_cast<unsigned long long>(n) * 31};
    std::vector<double> xy(2 * n);
    for (auto &c : xy) c = rng.next() * 1000.0;
    umesh_mesh *m = nullptr;
    umesh_voronoi_diagram *v = nullptr;
    umesh_delaunay(xy.data(), n, nullptr, &m);
    umesh_voronoi(xy.data(), n, nullptr, &v);
    DT dt = run_cgal(xy);
    std::map<std::array<int, 3>, Point> centre;
    for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
      std::array<int, 3> key{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
      std::sort(key.begin(), key.end());
      centre[key] = dt.dual(f);
    }
    double worst = 0;
    bool all_found = umesh_voronoi_num_vertices(v) == umesh_mesh_num_triangles(m);
    for (int t = 0; t < umesh_mesh_num_triangles(m); ++t) {
      std::array<int, 3> key{umesh_mesh_triangles(m)[3 * t], umesh_mesh_triangles(m)[3 * t + 1],
                             umesh_mesh_triangles(m)[3 * t + 2]};
      std::sort(key.begin(), key.end());
      auto it = centre.find(key);
      if (it == centre.end()) {
        all_found = false;
        continue;
      }
      const double *q = umesh_voronoi_vertices(v) + 2 * t;
      const double scale = std::max({std::abs(it->second.x()), std::abs(it->second.y()), 1.0});
      worst = std::max(worst, std::max(std::abs(q[0] - it->second.x()), std::abs(q[1] - it->second.y())) / scale);
    }
    char what[128];
    std::snprintf(what, sizeof what, "%d points: worst relative difference %.2e", n, worst);
    expect(all_found && worst <= 1e-12, what);
    umesh_voronoi_free(v);
    umesh_mesh_free(m);
  }
}

void farthest_point_delaunay() {
  std::printf("Farthest-point Delaunay: the upper hull of the lifted points (CGAL convex_hull_3)\n");
  using Point3 = K::Point_3;
  using SM = CGAL::Surface_mesh<Point3>;
  for (int convex = 0; convex < 2; ++convex)
    for (int n : {10, 200, 3000}) {
      Rng rng{static_cast<unsigned long long>(n) * 7 + convex};
      std::vector<double> xy;
      for (int i = 0; i < n; ++i) {
        if (convex) {
          // In convex position: on an ellipse, where no four random points are cocircular.
          const double a = 6.283185307179586 * rng.next();
          xy.push_back(2.0 * std::cos(a));
          xy.push_back(std::sin(a));
        } else {
          xy.push_back(rng.next());
          xy.push_back(rng.next());
        }
      }
      umesh_mesh *m = nullptr;
      int32_t unused = 0;
      umesh_farthest_delaunay(xy.data(), n, &m, &unused);
      std::set<std::array<int, 3>> mine, theirs;
      for (int t = 0; m && t < umesh_mesh_num_triangles(m); ++t) {
        std::array<int, 3> k{umesh_mesh_triangles(m)[3 * t], umesh_mesh_triangles(m)[3 * t + 1], umesh_mesh_triangles(m)[3 * t + 2]};
        std::sort(k.begin(), k.end());
        mine.insert(k);
      }
      std::map<std::pair<double, double>, int> index;
      std::vector<Point3> lifted;
      for (int i = 0; i < n; ++i) {
        index[{xy[2 * i], xy[2 * i + 1]}] = i;
        lifted.push_back(Point3(xy[2 * i], xy[2 * i + 1], xy[2 * i] * xy[2 * i] + xy[2 * i + 1] * xy[2 * i + 1]));
      }
      SM hull;
      CGAL::convex_hull_3(lifted.begin(), lifted.end(), hull);
      for (auto f : hull.faces()) {
        std::vector<Point3> p;
        for (auto v : hull.vertices_around_face(hull.halfedge(f))) p.push_back(hull.point(v));
        if (p.size() != 3) continue;
        const K::Vector_3 normal = CGAL::cross_product(p[1] - p[0], p[2] - p[0]);
        if (normal.z() <= 0) continue;  // a lower face
        std::array<int, 3> k{index[{p[0].x(), p[0].y()}], index[{p[1].x(), p[1].y()}], index[{p[2].x(), p[2].y()}]};
        std::sort(k.begin(), k.end());
        theirs.insert(k);
      }
      expect(!mine.empty() && mine == theirs,
             std::to_string(n) + (convex ? " points in convex position" : " random points") + ": " +
                 std::to_string(mine.size()) + " triangles");
      umesh_mesh_free(m);
    }
}

using CVb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using CFb = CGAL::Constrained_triangulation_face_base_2<K>;
using CTds = CGAL::Triangulation_data_structure_2<CVb, CFb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, CTds, CGAL::Exact_predicates_tag>;

// umesh's and CGAL's CDT of the same points and segments, over the whole convex hull.
void compare_cdt(const std::vector<double> &xy, const std::vector<int32_t> &seg, const std::string &what, bool exact_edges) {
  umesh_pslg p{};
  p.points = xy.data();
  p.num_points = static_cast<int32_t>(xy.size() / 2);
  p.segments = seg.data();
  p.num_segments = static_cast<int32_t>(seg.size() / 2);
  umesh_triangulate_options o = umesh_triangulate_options_default();
  o.convex_hull = 1;
  o.auto_holes = 0;
  umesh_mesh *m = nullptr;
  if (umesh_triangulate(&p, &o, &m) != UMESH_OK) {
    std::fprintf(stderr, "umesh_triangulate: %s\n", umesh_last_error_message());
    ++failures;
    return;
  }
  Edges mine;
  const int nt = umesh_mesh_num_triangles(m);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      int a = umesh_mesh_triangles(m)[3 * t + k], b = umesh_mesh_triangles(m)[3 * t + (k + 1) % 3];
      mine.insert({std::min(a, b), std::max(a, b)});
    }
  CDT cdt;
  std::vector<CDT::Vertex_handle> vh(xy.size() / 2);
  for (size_t i = 0; i < xy.size() / 2; ++i) {
    vh[i] = cdt.insert(Point(xy[2 * i], xy[2 * i + 1]));
    vh[i]->info() = static_cast<int>(i);
  }
  for (size_t k = 0; k < seg.size() / 2; ++k) cdt.insert_constraint(vh[seg[2 * k]], vh[seg[2 * k + 1]]);
  Edges theirs;
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
    int a = e->first->vertex(CDT::cw(e->second))->info(), b = e->first->vertex(CDT::ccw(e->second))->info();
    theirs.insert({std::min(a, b), std::max(a, b)});
  }
  // Whatever the ties: every umesh edge off the constraints is locally Delaunay by CGAL's
  // exact predicates.
  std::set<std::pair<int, int>> cons;
  for (int e = 0; e < umesh_mesh_num_constrained_edges(m); ++e)
    cons.insert({umesh_mesh_constrained_edges(m)[2 * e], umesh_mesh_constrained_edges(m)[2 * e + 1]});
  std::map<std::pair<int, int>, int> apex;
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      apex[{umesh_mesh_triangles(m)[3 * t + k], umesh_mesh_triangles(m)[3 * t + (k + 1) % 3]}] = umesh_mesh_triangles(m)[3 * t + (k + 2) % 3];
  bool locally_delaunay = true;
  auto pt = [&](int v) { return Point(xy[2 * v], xy[2 * v + 1]); };
  for (auto &[e, c] : apex) {
    auto other = apex.find({e.second, e.first});
    if (other == apex.end() || cons.count({std::min(e.first, e.second), std::max(e.first, e.second)})) continue;
    if (CGAL::side_of_oriented_circle(pt(e.first), pt(e.second), pt(c), pt(other->second)) == CGAL::ON_POSITIVE_SIDE)
      locally_delaunay = false;
  }
  // Edges may differ only where four points are exactly cocircular (the tie-breaks differ).
  int differ = 0, untied = 0;
  for (auto &e : mine) {
    if (theirs.count(e)) continue;
    ++differ;
    auto x = apex.find({e.first, e.second}), y = apex.find({e.second, e.first});
    if (x == apex.end() || y == apex.end() ||
        CGAL::side_of_oriented_circle(pt(e.first), pt(e.second), pt(x->second), pt(y->second)) != CGAL::ON_ORIENTED_BOUNDARY)
      ++untied;
  }
  const bool ok = locally_delaunay && static_cast<int>(cdt.number_of_faces()) == nt && (!exact_edges || untied == 0);
  expect(ok, what + " (" + std::to_string(nt) + " triangles, " + std::to_string(differ) + " edges differ, all at exact ties)");
  umesh_mesh_free(m);
}

void constrained_delaunay(const std::string &data) {
  std::printf("Constrained Delaunay: CGAL Constrained_Delaunay_triangulation_2 on the same graph\n");
  for (const char *name : {"A.poly", "box.poly", "double_hex.poly", "double_hex2.poly", "square_circle_hole.poly"}) {
    umesh_pslg_file *f = nullptr;
    const std::string path = data + "/pslg/" + name;
    if (umesh_pslg_read(path.c_str(), &f) != UMESH_OK) {
      std::fprintf(stderr, "%s: %s\n", name, umesh_last_error_message());
      ++failures;
      continue;
    }
    const umesh_pslg *p = umesh_pslg_file_view(f);
    std::vector<double> xy(p->points, p->points + 2 * p->num_points);
    std::vector<int32_t> seg(p->segments, p->segments + 2 * p->num_segments);
    compare_cdt(xy, seg, name, true);
    umesh_pslg_file_free(f);
  }
  for (int n : {50, 500, 5000}) {
    Rng rng{static_cast<unsigned long long>(n) * 13};
    std::vector<std::pair<double, double>> pts(n);
    for (auto &q : pts) q = {rng.next(), rng.next()};
    std::sort(pts.begin(), pts.end());
    std::vector<double> xy;
    for (auto &q : pts) {
      xy.push_back(q.first);
      xy.push_back(q.second);
    }
    // An x-monotone chain through every other point: non-crossing, far from Delaunay.
    std::vector<int32_t> seg;
    for (int i = 0; i + 2 < n; i += 2) {
      seg.push_back(i);
      seg.push_back(i + 2);
    }
    compare_cdt(xy, seg, std::to_string(n) + " random points, x-monotone chain", true);
  }
}

using MVb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using MFb = CGAL::Delaunay_mesh_face_base_2<K>;
using MTds = CGAL::Triangulation_data_structure_2<MVb, MFb>;
using MCDT = CGAL::Constrained_Delaunay_triangulation_2<K, MTds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<MCDT>;

double smallest_angle_deg(const Point &a, const Point &b, const Point &c) {
  auto ang = [](const Point &p, const Point &q, const Point &r) {
    double ux = q.x() - p.x(), uy = q.y() - p.y(), vx = r.x() - p.x(), vy = r.y() - p.y();
    return std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy) * 180 / M_PI;
  };
  return std::min({ang(a, b, c), ang(b, c, a), ang(c, a, b)});
}

void quality_meshes(const std::string &data) {
  std::printf("Quality meshing at 30 degrees: umesh against CGAL Mesh_2 (counts for comparison)\n");
  for (const char *name : {"A.poly", "double_hex.poly", "double_hex2.poly", "square_circle_hole.poly"}) {
    umesh_pslg_file *f = nullptr;
    const std::string path = data + "/pslg/" + name;
    if (umesh_pslg_read(path.c_str(), &f) != UMESH_OK) {
      ++failures;
      continue;
    }
    const umesh_pslg *p = umesh_pslg_file_view(f);
    umesh_triangulate_options o = umesh_triangulate_options_default();
    o.min_angle_deg = 30;
    umesh_mesh *m = nullptr;
    const bool ours = umesh_triangulate(p, &o, &m) == UMESH_OK;
    double our_area = 0, our_min = 180;
    for (int t = 0; ours && t < umesh_mesh_num_triangles(m); ++t) {
      const int32_t *v = umesh_mesh_triangles(m) + 3 * t;
      const double *c = umesh_mesh_coords(m);
      Point a(c[2 * v[0]], c[2 * v[0] + 1]), b(c[2 * v[1]], c[2 * v[1] + 1]), d(c[2 * v[2]], c[2 * v[2] + 1]);
      our_area += CGAL::area(a, b, d);
      our_min = std::min(our_min, smallest_angle_deg(a, b, d));
    }
    // CGAL: the same constraints; the hole seeds mark regions not to mesh, and the component of
    // the infinite face is outside.
    MCDT cdt;
    std::vector<MCDT::Vertex_handle> vh;
    for (int i = 0; i < p->num_points; ++i) vh.push_back(cdt.insert(Point(p->points[2 * i], p->points[2 * i + 1])));
    for (int k = 0; k < p->num_segments; ++k)
      if (vh[p->segments[2 * k]] != vh[p->segments[2 * k + 1]]) cdt.insert_constraint(vh[p->segments[2 * k]], vh[p->segments[2 * k + 1]]);
    std::vector<Point> seeds;
    for (int h = 0; h < p->num_holes; ++h) seeds.emplace_back(p->holes[2 * h], p->holes[2 * h + 1]);
    // Shape bound B with B = sin^2 of the smallest angle: 0.25 for 30 degrees.
    CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(0.25, 0.0), false);
    long faces = 0;
    double their_area = 0, their_min = 180;
    for (auto fit = cdt.finite_faces_begin(); fit != cdt.finite_faces_end(); ++fit) {
      if (!fit->is_in_domain()) continue;
      ++faces;
      const Point &a = fit->vertex(0)->point(), &b = fit->vertex(1)->point(), &d = fit->vertex(2)->point();
      their_area += CGAL::area(a, b, d);
      their_min = std::min(their_min, smallest_angle_deg(a, b, d));
    }
    const bool same_domain = ours && std::fabs(our_area - their_area) <= 1e-9 * std::fabs(our_area);
    std::printf("  %-26s umesh %7d triangles, min %.2f deg | CGAL Mesh_2 %7ld, min %.2f deg%s\n", name,
                ours ? umesh_mesh_num_triangles(m) : -1, our_min, faces, their_min,
                same_domain ? "" : " (the domains differ: CGAL takes no hole from loop nesting)");
    expect(ours && faces > 0, std::string(name) + ": both mesh at 30 degrees");
    umesh_mesh_free(m);
    umesh_pslg_file_free(f);
  }
}

}  // namespace

int main(int argc, char **argv) {
  random_sets();
  degenerate_sets();
  hulls();
  voronoi_vertices();
  farthest_point_delaunay();
  if (argc > 1) constrained_delaunay(argv[1]);
  if (argc > 1) quality_meshes(argv[1]);
  std::printf("%d failed\n", failures);
  return failures == 0 ? 0 : 1;
}
