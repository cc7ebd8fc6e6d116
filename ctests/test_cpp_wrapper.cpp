// The C++17 wrapper: RAII handles, views, free functions, and umesh::Error carrying the
// status for bad inputs. Built with -Wall -Wextra -pedantic -Werror.
#include <umesh.hpp>

#include <cmath>
#include <cstdio>
#include <string>

static int failures = 0, checks = 0;
#define CHECK(cond)                                                            \
  do {                                                                         \
    ++checks;                                                                  \
    if (!(cond)) {                                                             \
      ++failures;                                                              \
      std::fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                          \
  } while (0)

template <class F>
static umesh_status status_of(F f, std::string *message = nullptr) {
  try {
    f();
  } catch (const umesh::Error &e) {
    if (message) *message = e.what();
    return e.status();
  }
  return UMESH_OK;
}

int main(int argc, char **argv) {
  // A mesh from vectors, moved around; views and topology.
  umesh::Mesh square(2, {0, 0, 1, 0, 1, 1, 0, 1}, {0, 1, 2, 0, 2, 3});
  umesh::Mesh moved = std::move(square);
  CHECK(square.get() == nullptr && moved.num_triangles() == 2);
  CHECK(moved.coords().size() == 8 && moved.triangles()[5] == 3);
  CHECK(moved.topology().num_edges == 5);

  // Delaunay and its queries.
  std::vector<double> xy;
  unsigned long long s = 3;
  for (int i = 0; i < 400; ++i) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    xy.push_back(static_cast<double>(s >> 11) / 9007199254740992.0);
  }
  umesh::Mesh d = umesh::delaunay(xy);
  CHECK(d.num_vertices() == 200 && d.delaunay_violations() == 0);
  CHECK(d.hull() == umesh::convex_hull(xy, true));
  CHECK(d.euclidean_mst().size() == 2 * 199);
  CHECK(d.nearest_neighbors().size() == 200);
  const auto loc = d.locate(0.5, 0.5);
  CHECK(loc.triangle >= 0 && std::fabs(loc.barycentric[0] + loc.barycentric[1] + loc.barycentric[2] - 1) < 1e-12);
  CHECK(d.insert(0.123, 0.456) == 200);
  const auto lin = d.interpolate_linear(std::vector<double>(201, 2.5), {0.4, 0.4, 7, 7});
  CHECK(std::fabs(lin[0] - 2.5) < 1e-12 && std::isnan(lin[1]));
  umesh::VoronoiDiagram v = umesh::voronoi(xy);
  CHECK(v.vertices().size() > 0 && !v.cell(0).empty());
  umesh::VoronoiDiagram fv = umesh::farthest_voronoi(xy);
  CHECK(fv.edges().size() % 4 == 0);
  CHECK(umesh::farthest_delaunay(xy).num_triangles() > 0);
  const std::vector<double> hexagon{2, 0, 1, 2, -1, 2, -2, 0, -1, -2, 1, -2};
  const auto sharp = umesh::sharpest_angle(hexagon);
  CHECK(sharp.angle > 0 && sharp.angle < 1.1);
  const auto lex = umesh::optimal_angle_triangulation(hexagon, UMESH_ANGLE_LEX_MIN).angle_sequence();
  const auto max = umesh::optimal_angle_triangulation(hexagon, UMESH_ANGLE_MAX_MIN).angle_sequence();
  CHECK(umesh::compare_angle_sequences(lex, max) <= 0);

  // Constrained triangulation, from vectors and from a file.
  umesh::Pslg g;
  g.points = {0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 3, 1, 3, 3, 1, 3};
  g.segments = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4};
  g.holes = {2, 2};
  umesh::Mesh c = umesh::triangulate(g);
  CHECK(c.constrained_edges().size() == 16 && c.triangle_attributes().size() == static_cast<std::size_t>(c.num_triangles()));
  if (argc > 1) {
    const umesh::Pslg a = umesh::read_poly(std::string(argv[1]) + "/pslg/A.poly");
    CHECK(a.points.size() == 58 && a.segments.size() == 58 && a.holes.size() == 2);
    CHECK(umesh::triangulate(a).num_triangles() > 0);
    CHECK(umesh::read(std::string(argv[1]) + "/meshes/spot.obj").topology().genus == 0);
  }

  // Errors carry the status and the message.
  std::string msg;
  CHECK(status_of([] { umesh::read("/no/such/file.obj"); }, &msg) == UMESH_ERR_IO && msg.find("file.obj") != std::string::npos);
  CHECK(status_of([] { umesh::delaunay({0, 0, 1, NAN, 0, 1}); }, &msg) == UMESH_ERR_INVALID_INPUT && msg.find("point 1") != std::string::npos);
  CHECK(status_of([] { umesh::Mesh(2, {0, 0, 1, 0, 0, 1}, {0, 1, 5}); }) == UMESH_ERR_INVALID_INPUT);
  CHECK(status_of([] { umesh::Mesh(2, {0, 0, 1}, {}); }) == UMESH_ERR_INVALID_ARGUMENT);
  CHECK(status_of([] { umesh::sharpest_angle({0, 0, 2, 0, 1, 0.5, 2, 2, 0, 2}); }, &msg) == UMESH_ERR_INVALID_INPUT &&
        msg.find("vertex 2") != std::string::npos);
  CHECK(status_of([&] { umesh::triangulate(umesh::Pslg{{0, 0, 1, 0, 0, 1}, {0, 7}, {}, {}, {}, {}}); }) == UMESH_ERR_INVALID_INPUT);
  CHECK(umesh::version() == umesh_version_string());
  // Graphs: renumbering, partitions, schedules; errors as umesh::Error with the status.
  {
    umesh::Mesh bunny = umesh::read(std::string(argv[1]) + "/meshes/stanford-bunny.obj");
    umesh::Graph before(bunny, UMESH_GRAPH_VERTEX);
    int32_t band0 = umesh::ordering_metrics(before.view()).bandwidth;
    std::vector<int32_t> perm = umesh::reorder(bunny);
    CHECK(perm.size() == static_cast<std::size_t>(bunny.num_vertices()));
    umesh::Graph after(bunny, UMESH_GRAPH_VERTEX);
    CHECK(umesh::ordering_metrics(after.view()).bandwidth * 10 < band0);
    umesh::Graph dual(bunny, UMESH_GRAPH_DUAL);
    std::vector<int32_t> part = umesh::partition(bunny, 8);
    umesh_partition_metrics pm = umesh::partition_metrics(dual.view(), 8, part);
    CHECK(pm.num_empty_parts == 0 && pm.imbalance <= 0.03 + 1e-12 && pm.edge_cut > 0);
    std::vector<int32_t> gpart = umesh::partition(dual.view(), 8);
    CHECK(gpart == part);
    umesh::Schedule schedule(dual.view(), 8, part);
    CHECK(schedule.num_rounds() == schedule.max_degree() || schedule.num_rounds() == schedule.max_degree() + 1);
    std::vector<int32_t> rcm = umesh::order(dual.view(), UMESH_ORDERING_REVERSE_CUTHILL_MCKEE);
    CHECK(umesh::ordering_metrics(dual.view(), rcm).bandwidth < umesh::ordering_metrics(dual.view()).bandwidth);
    std::string message;
    CHECK(status_of([&] { umesh::partition(bunny, 0); }, &message) == UMESH_ERR_INVALID_ARGUMENT);
    CHECK(message.find("num_parts") != std::string::npos);
    CHECK(status_of([&] { umesh::reorder(bunny, 42); }) == UMESH_ERR_INVALID_ARGUMENT);
    CHECK(status_of([&] { umesh::order(dual.view(), UMESH_ORDERING_HILBERT); }) == UMESH_ERR_INVALID_ARGUMENT);
  }

  // The graded airfoil mesher.
  {
    umesh_airfoil_options ao = umesh_airfoil_options_default();
    ao.size_near = 0.02;
    umesh::Mesh af = umesh::airfoil_mesh(std::string(argv[1]) + "/airfoils/naca2412.dat", ao);
    CHECK(af.num_triangles() > 1000 && af.constrained_edges().size() > 200);
    ao.growth = 0.5;
    CHECK(status_of([&] { umesh::airfoil_mesh(std::string(argv[1]) + "/airfoils/naca2412.dat", ao); }) == UMESH_ERR_INVALID_ARGUMENT);
  }

  // Adaptive refinement of an existing mesh.
  {
    umesh::Mesh coarse = umesh::triangulate(umesh::Pslg{{0, 0, 2, 0, 2, 1, 0, 1}, {0, 1, 1, 2, 2, 3, 3, 0}, {}, {}, {}, {}});
    std::vector<double> bound(static_cast<std::size_t>(coarse.num_triangles()), 0.001);
    umesh::Mesh fine = umesh::refine(coarse, bound);
    CHECK(fine.num_triangles() >= 2000 && fine.num_vertices() > coarse.num_vertices());
    for (int k = 0; k < 2 * coarse.num_vertices(); ++k) CHECK(fine.coords()[static_cast<std::size_t>(k)] == coarse.coords()[static_cast<std::size_t>(k)]);
    CHECK(status_of([&] { umesh::refine(coarse, {1.0}); }) == UMESH_ERR_INVALID_ARGUMENT);
  }

  // Surfaces: formats by value with markers, welding, repair, quality, connectivity.
  {
    umesh::Mesh cow = umesh::read(std::string(argv[1]) + "/meshes/cow.obj");
    umesh_repair_report rr = cow.repair();
    CHECK(rr.split_vertices >= 1 && cow.topology().is_manifold);
    std::vector<int32_t> regions(static_cast<std::size_t>(cow.num_triangles()));
    for (std::size_t t = 0; t < regions.size(); ++t) regions[t] = 1 + static_cast<int32_t>(t % 4);
    cow.set_triangle_markers(regions);
    const std::string msh = std::string(argc > 2 ? argv[2] : ".") + "/cow.msh";
    cow.write(msh, UMESH_FORMAT_MSH22_BINARY);
    umesh::Mesh back = umesh::read(msh, UMESH_FORMAT_MSH41_ASCII);  // any MSH variant reads any
    CHECK(back.triangle_markers().to_vector() == regions);
    CHECK(back.weld().merged_vertices >= 1);  // the copy made at the pinch vertex sits on it
    umesh_quality q = back.quality();
    CHECK(q.num_triangles == back.num_triangles() && q.min_angle > 0 && q.max_angle < 180);
    umesh::Mesh fandisk = umesh::read(std::string(argv[1]) + "/meshes/fandisk.obj");
    umesh::Connectivity c(fandisk);
    umesh::Connectivity::Ring r = c.ring(0);
    CHECK(!r.boundary && r.vertices.size() == r.triangles.size() && r.vertices.size() >= 3);
    CHECK(c.boundary_loops().empty());
    CHECK(status_of([&] { c.ring(-1); }) == UMESH_ERR_INVALID_ARGUMENT);
    CHECK(status_of([&] { umesh::read(msh, 99); }) == UMESH_ERR_INVALID_ARGUMENT);
    umesh::Mesh pinched = umesh::read(std::string(argv[1]) + "/meshes/beetle.obj");
    CHECK(status_of([&] { umesh::Connectivity bad(pinched); }) == UMESH_ERR_TOPOLOGY);
  }

  // Simplification: the options are checked, the result reports its error and origins.
  {
    umesh::Mesh spot = umesh::read(std::string(argv[1]) + "/meshes/spot.obj");
    umesh_simplify_options so = umesh_simplify_options_default();
    std::string message;
    CHECK(status_of([&] { umesh::simplify(spot, so); }, &message) == UMESH_ERR_INVALID_ARGUMENT);
    CHECK(message.find("stop criterion") != std::string::npos);
    so.target_triangles = 1000;
    so.collapse = UMESH_SIMPLIFY_HALF_EDGE_COLLAPSE;
    umesh::Mesh coarse = umesh::simplify(spot, so);
    CHECK(coarse.num_triangles() <= 1050 && coarse.num_triangles() > 900);
    CHECK(umesh_mesh_simplification_error(coarse.get()) > 0 && umesh_mesh_simplification_error(spot.get()) == -1);
    const int32_t *origin = umesh_mesh_vertex_origin(coarse.get());
    CHECK(origin != nullptr);
    bool same = true;
    for (int v = 0; origin && v < coarse.num_vertices(); ++v)
      for (int a = 0; a < 3; ++a) same = same && coarse.coords()[3 * v + a] == spot.coords()[3 * origin[v] + a];
    CHECK(same);
    const int32_t *tri_origin = umesh_mesh_triangle_origin(coarse.get());
    CHECK(tri_origin != nullptr && umesh_mesh_triangle_origin(spot.get()) == nullptr);
    bool in_range = true;
    for (int t = 0; tri_origin && t < coarse.num_triangles(); ++t)
      in_range = in_range && tri_origin[t] >= 0 && tri_origin[t] < spot.num_triangles();
    CHECK(in_range);
    // Cancelling from the progress callback.
    int calls = 0;
    so.progress = [](void *user, double) -> int32_t { return ++*static_cast<int *>(user) >= 5; };
    so.progress_user = &calls;
    CHECK(status_of([&] { umesh::simplify(spot, so); }) == UMESH_ERR_CANCELLED);
    CHECK(calls == 5);
    so.progress = nullptr;
    so.collapse = 7;
    CHECK(status_of([&] { umesh::simplify(spot, so); }) == UMESH_ERR_INVALID_ARGUMENT);
    so.collapse = UMESH_SIMPLIFY_EDGE_COLLAPSE;
    int32_t far = 1 << 30;
    so.locked_vertices = &far;
    so.num_locked_vertices = 1;
    CHECK(status_of([&] { umesh::simplify(spot, so); }, &message) == UMESH_ERR_INVALID_ARGUMENT);
    CHECK(message.find("locked vertex") != std::string::npos);
    so.num_locked_vertices = -1;
    CHECK(status_of([&] { umesh::simplify(spot, so); }) == UMESH_ERR_INVALID_ARGUMENT);
    CHECK(umesh_simplify(spot.get(), nullptr, nullptr) == UMESH_ERR_INVALID_ARGUMENT);
  }

  std::printf("%d checks, %d failed\n", checks, failures);
  return failures == 0 ? 0 : 1;
}
