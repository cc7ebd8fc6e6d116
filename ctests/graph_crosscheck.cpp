// umesh's multilevel partitions against METIS_PartGraphKway, and its reverse Cuthill-McKee
// against Boost.Graph's, on the same graphs: the shared meshes and a 2D quality mesh of about
// a million triangles. One translation unit, so that the suite compiles quickly.
#include <umesh.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/cuthill_mckee_ordering.hpp>
#include <metis.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

static int failures = 0;
#define EXPECT(cond, ...)                                                   \
  do {                                                                      \
    if (!(cond)) {                                                          \
      ++failures;                                                           \
      std::fprintf(stderr, "FAILED %s:%d: %s: ", __FILE__, __LINE__, #cond); \
      std::fprintf(stderr, __VA_ARGS__);                                    \
      std::fprintf(stderr, " (%s)\n", umesh_last_error_message());          \
    }                                                                       \
  } while (0)

static long long metis_cut(const umesh_csr &g, int k) {
  idx_t n = g.num_vertices, ncon = 1, nparts = k, objval = 0;
  std::vector<idx_t> xadj(g.xadj, g.xadj + n + 1), adj(g.adjncy, g.adjncy + g.xadj[n]), part(n);
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  int s = METIS_PartGraphKway(&n, &ncon, xadj.data(), adj.data(), nullptr, nullptr, nullptr, &nparts,
                              nullptr, nullptr, options, &objval, part.data());
  EXPECT(s == METIS_OK, "METIS failed");
  return objval;
}

static void compare_partitions(const char *name, const umesh_csr &g) {
  for (int k : {8, 64}) {
    std::vector<int32_t> part(g.num_vertices);
    EXPECT(umesh_graph_partition(&g, k, nullptr, nullptr, 0, part.data()) == UMESH_OK, "%s", name);
    umesh_partition_metrics m{};
    EXPECT(umesh_graph_partition_metrics(&g, k, part.data(), &m) == UMESH_OK, "%s", name);
    long long mc = metis_cut(g, k);
    std::printf("%-22s k=%-3d umesh cut %7lld  METIS cut %7lld  ratio %.3f  imbalance %.4f\n", name, k,
                (long long)m.edge_cut, mc, (double)m.edge_cut / (double)mc, m.imbalance);
    EXPECT(m.edge_cut <= 1.10 * (double)mc, "%s k=%d: cut %lld vs METIS %lld", name, k,
           (long long)m.edge_cut, mc);
    // Within 3%, or one cell above the average rounded down when 3% is less than one cell.
    double avg = (double)g.num_vertices / k, heaviest = (1 + m.imbalance) * avg;
    EXPECT((m.imbalance <= 0.03 + 1e-12 || heaviest <= std::ceil(avg) + 1e-9) && m.num_empty_parts == 0,
           "%s k=%d", name, k);
  }
}

static int boost_rcm_band(const umesh_csr &g) {
  using G = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                  boost::property<boost::vertex_color_t, boost::default_color_type,
                                                  boost::property<boost::vertex_degree_t, int>>>;
  G b(g.num_vertices);
  for (int v = 0; v < g.num_vertices; ++v)
    for (int i = g.xadj[v]; i < g.xadj[v + 1]; ++i)
      if (g.adjncy[i] > v) boost::add_edge(v, g.adjncy[i], b);
  std::vector<G::vertex_descriptor> order(g.num_vertices);
  boost::cuthill_mckee_ordering(b, order.rbegin(), boost::get(boost::vertex_color, b),
                                boost::make_degree_map(b));
  std::vector<int32_t> perm(order.begin(), order.end());
  int32_t band = 0;
  EXPECT(umesh_graph_bandwidth(&g, perm.data(), &band) == UMESH_OK, "bandwidth");
  return band;
}

static void compare_rcm(const char *name, const umesh_csr &g) {
  std::vector<int32_t> perm(g.num_vertices);
  EXPECT(umesh_graph_order(&g, UMESH_ORDERING_REVERSE_CUTHILL_MCKEE, nullptr, 0, perm.data()) == UMESH_OK,
         "%s", name);
  int32_t ours = 0;
  EXPECT(umesh_graph_bandwidth(&g, perm.data(), &ours) == UMESH_OK, "%s", name);
  int theirs = boost_rcm_band(g);
  std::printf("%-22s RCM bandwidth umesh %6d  Boost %6d\n", name, ours, theirs);
  // Boost's tie-breaking wins by a few rows on the odd graph (cheburashka's dual: 187 vs
  // 184); anything more is a regression.
  EXPECT(ours <= theirs * 1.02, "%s: RCM band %d, Boost's %d", name, ours, theirs);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: graph_crosscheck DATA_DIR\n");
    return 2;
  }
  const char *meshes[] = {"beetle", "cheburashka", "cow", "fandisk", "rocker-arm",
                          "spot", "stanford-bunny", "suzanne", "teapot"};
  for (const char *name : meshes) {
    std::string path = std::string(argv[1]) + "/meshes/" + name + ".obj";
    umesh_mesh *m = nullptr;
    EXPECT(umesh_mesh_read(path.c_str(), &m) == UMESH_OK, "%s", path.c_str());
    if (!m) continue;
    for (int kind : {UMESH_GRAPH_VERTEX, UMESH_GRAPH_DUAL}) {
      umesh_graph *g = nullptr;
      EXPECT(umesh_mesh_graph(m, kind, &g) == UMESH_OK, "%s", name);
      umesh_csr csr{};
      umesh_graph_view(g, &csr);
      std::string label = std::string(name) + (kind == UMESH_GRAPH_DUAL ? "-dual" : "-vertex");
      compare_rcm(label.c_str(), csr);
      if (kind == UMESH_GRAPH_DUAL) compare_partitions(label.c_str(), csr);
      umesh_graph_free(g);
    }
    umesh_mesh_free(m);
  }

  // A 30-degree quality mesh of a square with a hole, about a million triangles.
  double pts[] = {0, 0, 1, 0, 1, 1, 0, 1, 0.4, 0.4, 0.6, 0.4, 0.6, 0.6, 0.4, 0.6};
  int32_t segs[] = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4};
  double hole[] = {0.5, 0.5};
  umesh_pslg in{};
  in.points = pts;
  in.num_points = 8;
  in.segments = segs;
  in.num_segments = 8;
  in.holes = hole;
  in.num_holes = 1;
  umesh_triangulate_options o = umesh_triangulate_options_default();
  o.min_angle_deg = 30;
  o.max_area = 1.55e-6; // about 1e6 triangles (the mean triangle is well under the bound)
  umesh_mesh *big = nullptr;
  EXPECT(umesh_triangulate(&in, &o, &big) == UMESH_OK, "big mesh");
  if (big) {
    std::printf("quality mesh: %d triangles\n", umesh_mesh_num_triangles(big));
    umesh_graph *g = nullptr;
    EXPECT(umesh_mesh_graph(big, UMESH_GRAPH_DUAL, &g) == UMESH_OK, "dual");
    umesh_csr csr{};
    umesh_graph_view(g, &csr);
    compare_partitions("quality-1e6-dual", csr);
    compare_rcm("quality-1e6-dual", csr);
    umesh_graph_free(g);
    umesh_mesh_free(big);
  }
  std::printf("%d failures\n", failures);
  return failures != 0;
}
