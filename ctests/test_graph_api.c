/* The graph API from C: orderings, renumbering, partitions, schedules, halos, orientations,
 * and every bad input they can be given. */
#include "check.h"

#include <stdint.h>
#include <stdlib.h>

/* A w x h grid of squares, each split in two: vertices row by row. */
static umesh_mesh *grid(int w, int h) {
  int nv = (w + 1) * (h + 1), nt = 2 * w * h;
  double *xy = malloc(sizeof(double) * 2 * (size_t)nv);
  int32_t *tri = malloc(sizeof(int32_t) * 3 * (size_t)nt);
  for (int j = 0; j <= h; ++j)
    for (int i = 0; i <= w; ++i) {
      xy[2 * (j * (w + 1) + i)] = i;
      xy[2 * (j * (w + 1) + i) + 1] = j;
    }
  int t = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      int a = j * (w + 1) + i, b = a + 1, c = a + w + 2, d = a + w + 1;
      int32_t q[6] = {a, b, c, a, c, d};
      for (int k = 0; k < 6; ++k) tri[3 * t + k] = q[k];
      t += 2;
    }
  umesh_mesh *m = NULL;
  CHECK(umesh_mesh_new(2, xy, nv, tri, nt, &m) == UMESH_OK);
  free(xy);
  free(tri);
  return m;
}

static void test_graphs_and_orderings(void) {
  umesh_mesh *m = grid(40, 6);
  umesh_graph *g = NULL;
  CHECK(umesh_mesh_graph(m, UMESH_GRAPH_VERTEX, &g) == UMESH_OK);
  umesh_csr csr;
  CHECK(umesh_graph_view(g, &csr) == UMESH_OK);
  CHECK(csr.num_vertices == 41 * 7);
  int32_t band = -1;
  CHECK(umesh_graph_bandwidth(&csr, NULL, &band) == UMESH_OK);
  CHECK(band == 42); /* the diagonal of a square reaches one row and one column on */
  int32_t perm[41 * 7];
  for (int method = UMESH_ORDERING_CUTHILL_MCKEE; method <= UMESH_ORDERING_HILBERT; ++method) {
    const double *coords = method == UMESH_ORDERING_HILBERT ? umesh_mesh_coords(m) : NULL;
    CHECK(umesh_graph_order(&csr, method, coords, 2, perm) == UMESH_OK);
    int seen[41 * 7] = {0};
    for (int i = 0; i < csr.num_vertices; ++i) seen[perm[i]]++;
    for (int i = 0; i < csr.num_vertices; ++i) CHECK(seen[i] == 1);
    umesh_ordering_metrics om;
    CHECK(umesh_graph_ordering_metrics(&csr, perm, 4, &om) == UMESH_OK);
    if (method != UMESH_ORDERING_HILBERT && method != UMESH_ORDERING_SLOAN) CHECK(om.bandwidth <= 8);
  }
  CHECK(umesh_graph_order(&csr, UMESH_ORDERING_REVERSE_CUTHILL_MCKEE, NULL, 0, perm) == UMESH_OK);
  CHECK(umesh_graph_rosen(&csr, perm) == UMESH_OK);
  CHECK(umesh_graph_bandwidth(&csr, perm, &band) == UMESH_OK);
  CHECK(band <= 8);

  /* Bad inputs: every one named, nothing written. */
  CHECK_ERR(umesh_graph_order(NULL, 0, NULL, 0, perm), UMESH_ERR_INVALID_ARGUMENT, "graph");
  CHECK_ERR(umesh_graph_order(&csr, 99, NULL, 0, perm), UMESH_ERR_INVALID_ARGUMENT, "method");
  CHECK_ERR(umesh_graph_order(&csr, UMESH_ORDERING_HILBERT, NULL, 0, perm),
            UMESH_ERR_INVALID_ARGUMENT, "coordinates");
  CHECK_ERR(umesh_graph_order(&csr, 0, NULL, 0, NULL), UMESH_ERR_INVALID_ARGUMENT, "perm");
  int32_t bad_perm[41 * 7];
  for (int i = 0; i < csr.num_vertices; ++i) bad_perm[i] = 0;
  CHECK_ERR(umesh_graph_bandwidth(&csr, bad_perm, &band), UMESH_ERR_INVALID_INPUT, "repeats");
  CHECK_ERR(umesh_graph_rosen(&csr, bad_perm), UMESH_ERR_INVALID_INPUT, "repeats");
  CHECK(bad_perm[1] == 0);
  CHECK_ERR(umesh_graph_ordering_metrics(&csr, NULL, -1, &(umesh_ordering_metrics){0}),
            UMESH_ERR_INVALID_ARGUMENT, "band");
  {
    int32_t xadj[3] = {0, 1, 1}, adj[1] = {1};
    umesh_csr one_way = {2, xadj, adj, NULL, NULL};
    CHECK_ERR(umesh_graph_bandwidth(&one_way, NULL, &band), UMESH_ERR_INVALID_INPUT, "not symmetric");
    int32_t adj_far[1] = {7};
    umesh_csr far = {2, xadj, adj_far, NULL, NULL};
    CHECK_ERR(umesh_graph_bandwidth(&far, NULL, &band), UMESH_ERR_INVALID_INPUT, "adjncy[0]");
    int32_t xadj2[3] = {0, 1, 2}, adj2[2] = {1, 0}, w[2] = {1, -3}, vw[2] = {-1, 1};
    umesh_csr neg = {2, xadj2, adj2, NULL, w};
    CHECK_ERR(umesh_graph_bandwidth(&neg, NULL, &band), UMESH_ERR_INVALID_INPUT, "edge_weights[1]");
    umesh_csr negv = {2, xadj2, adj2, vw, NULL};
    CHECK_ERR(umesh_graph_bandwidth(&negv, NULL, &band), UMESH_ERR_INVALID_INPUT, "vertex_weights[0]");
    umesh_csr negn = {-1, xadj2, adj2, NULL, NULL};
    CHECK_ERR(umesh_graph_bandwidth(&negn, NULL, &band), UMESH_ERR_INVALID_ARGUMENT, "num_vertices");
    int32_t xadj_neg[3] = {0, -1, 2};
    umesh_csr negx = {2, xadj_neg, adj2, NULL, NULL};
    CHECK_ERR(umesh_graph_bandwidth(&negx, NULL, &band), UMESH_ERR_INVALID_INPUT, "xadj[1]");
    umesh_csr nulladj = {2, xadj2, NULL, NULL, NULL};
    CHECK_ERR(umesh_graph_bandwidth(&nulladj, NULL, &band), UMESH_ERR_INVALID_ARGUMENT, "adjncy");
  }
  umesh_graph_free(g);
  /* A failing call writes NULL over whatever the output held (here an address of no graph). */
  g = (umesh_graph *)&band;
  CHECK_ERR(umesh_mesh_graph(m, 5, &g), UMESH_ERR_INVALID_ARGUMENT, "kind");
  CHECK(g == NULL);
  umesh_graph_free(NULL);

  /* Renumbering the mesh keeps its topology and narrows its band. */
  umesh_topology before, after;
  CHECK(umesh_mesh_topology(m, &before) == UMESH_OK);
  int32_t vperm[41 * 7], tperm[480];
  CHECK(umesh_reorder_with_triangles(m, UMESH_ORDERING_REVERSE_CUTHILL_MCKEE, vperm, tperm) == UMESH_OK);
  CHECK(umesh_mesh_topology(m, &after) == UMESH_OK);
  CHECK(before.num_edges == after.num_edges && before.num_boundary_loops == after.num_boundary_loops);
  CHECK(umesh_mesh_graph(m, UMESH_GRAPH_VERTEX, &g) == UMESH_OK);
  CHECK(umesh_graph_view(g, &csr) == UMESH_OK);
  CHECK(umesh_graph_bandwidth(&csr, NULL, &band) == UMESH_OK);
  CHECK(band <= 8);
  umesh_graph_free(g);
  CHECK_ERR(umesh_reorder(m, -1, NULL), UMESH_ERR_INVALID_ARGUMENT, "method");
  CHECK_ERR(umesh_reorder(NULL, 0, NULL), UMESH_ERR_INVALID_ARGUMENT, "mesh");
  umesh_mesh_free(m);
}

static void test_partitions_schedules_halos(void) {
  umesh_mesh *m = grid(30, 30);
  int nt = umesh_mesh_num_triangles(m);
  int32_t *part = malloc(sizeof(int32_t) * (size_t)nt);
  umesh_graph *g = NULL;
  CHECK(umesh_mesh_graph(m, UMESH_GRAPH_DUAL, &g) == UMESH_OK);
  umesh_csr dual;
  CHECK(umesh_graph_view(g, &dual) == UMESH_OK);
  for (int method = UMESH_PARTITION_MULTILEVEL; method <= UMESH_PARTITION_SPECTRAL; ++method) {
    umesh_partition_options o = umesh_partition_options_default();
    o.method = method;
    CHECK(umesh_partition(m, 9, &o, part) == UMESH_OK);
    umesh_partition_metrics pm;
    CHECK(umesh_graph_partition_metrics(&dual, 9, part, &pm) == UMESH_OK);
    CHECK(pm.num_empty_parts == 0);
    CHECK(pm.imbalance <= 0.03 + 1e-12);
    CHECK(pm.edge_cut < 600); /* a 3 x 3 cut of the square crosses about 4 * 60 triangle pairs */
  }
  umesh_partition_options ov = umesh_partition_options_default();
  ov.vertices = 1;
  int32_t vpart[31 * 31];
  CHECK(umesh_partition(m, 4, &ov, vpart) == UMESH_OK);
  CHECK_ERR(umesh_graph_partition(&dual, 4, &ov, NULL, 0, part), UMESH_ERR_INVALID_ARGUMENT, "vertices");
  CHECK_ERR(umesh_partition(m, 0, NULL, part), UMESH_ERR_INVALID_ARGUMENT, "num_parts");
  CHECK_ERR(umesh_partition(m, -3, NULL, part), UMESH_ERR_INVALID_ARGUMENT, "num_parts");
  CHECK_ERR(umesh_partition(m, nt + 1, NULL, part), UMESH_ERR_INVALID_ARGUMENT, "num_parts");
  umesh_partition_options bad = umesh_partition_options_default();
  bad.method = 17;
  CHECK_ERR(umesh_partition(m, 4, &bad, part), UMESH_ERR_INVALID_ARGUMENT, "method");
  bad = umesh_partition_options_default();
  bad.imbalance = -0.5;
  CHECK_ERR(umesh_partition(m, 4, &bad, part), UMESH_ERR_INVALID_ARGUMENT, "imbalance");
  umesh_partition_options geo = umesh_partition_options_default();
  geo.method = UMESH_PARTITION_COORDINATE_BISECTION;
  CHECK_ERR(umesh_graph_partition(&dual, 4, &geo, NULL, 0, part), UMESH_ERR_INVALID_ARGUMENT, "coordinates");

  /* Schedule and halos of an 8-way partition. */
  CHECK(umesh_partition(m, 8, NULL, part) == UMESH_OK);
  umesh_schedule *s = NULL;
  CHECK(umesh_schedule_new(&dual, 8, part, &s) == UMESH_OK);
  int rounds = umesh_schedule_num_rounds(s), delta = umesh_schedule_max_degree(s);
  CHECK(rounds >= delta && rounds <= delta + 1);
  for (int r = 0; r < rounds; ++r)
    for (int p = 0; p < 8; ++p) {
      int q = umesh_schedule_partner(s, r, p);
      if (q >= 0) CHECK(umesh_schedule_partner(s, r, q) == p);
    }
  CHECK(umesh_schedule_partner(s, rounds, 0) == -1);
  CHECK(umesh_schedule_exchange_time(s, 1.0, 0.0) == (double)rounds);
  int32_t a, b, ab, ba;
  CHECK(umesh_schedule_exchange(s, 0, &a, &b, &ab, &ba) == UMESH_OK);
  CHECK(a < b && ab > 0 && ba > 0);
  CHECK_ERR(umesh_schedule_exchange(s, 1000, &a, &b, &ab, &ba), UMESH_ERR_INVALID_ARGUMENT, "'i'");
  umesh_schedule_free(s);
  part[5] = 8;
  CHECK_ERR(umesh_schedule_new(&dual, 8, part, &s), UMESH_ERR_INVALID_INPUT, "part[5]");
  CHECK(s == NULL);
  CHECK(umesh_partition(m, 8, NULL, part) == UMESH_OK);

  umesh_halo *h = NULL;
  CHECK(umesh_halo_new(m, 8, part, 1, &h) == UMESH_OK);
  int owned_total = 0;
  for (int p = 0; p < 8; ++p) {
    umesh_halo_lists t;
    CHECK(umesh_halo_triangles(h, p, &t) == UMESH_OK);
    owned_total += t.num_owned;
    for (int i = 0; i < t.num_owned; ++i) CHECK(part[t.items[i]] == p);
    for (int j = 0; j < t.num_neighbours; ++j) {
      int q = t.neighbour_parts[j];
      umesh_halo_lists u;
      CHECK(umesh_halo_triangles(h, q, &u) == UMESH_OK);
      int k = 0;
      while (k < u.num_neighbours && u.neighbour_parts[k] != p) ++k;
      CHECK(k < u.num_neighbours);
      int ns = t.send_offsets[j + 1] - t.send_offsets[j];
      int nr = u.recv_offsets[k + 1] - u.recv_offsets[k];
      CHECK(ns == nr);
      for (int i = 0; i < ns && i < nr; ++i)
        CHECK(t.items[t.send[t.send_offsets[j] + i]] == u.items[u.recv[u.recv_offsets[k] + i]]);
    }
    umesh_mesh *pm = NULL;
    CHECK(umesh_halo_part_mesh(h, m, p, &pm) == UMESH_OK);
    CHECK(umesh_mesh_num_triangles(pm) == t.num_items);
    umesh_halo_lists v;
    CHECK(umesh_halo_vertices(h, p, &v) == UMESH_OK);
    CHECK(umesh_mesh_num_vertices(pm) == v.num_items);
    umesh_mesh_free(pm);
  }
  CHECK(owned_total == nt);
  umesh_halo_lists t;
  CHECK_ERR(umesh_halo_triangles(h, 8, &t), UMESH_ERR_INVALID_ARGUMENT, "part");
  umesh_mesh *other = grid(3, 3), *pm = NULL;
  CHECK_ERR(umesh_halo_part_mesh(h, other, 0, &pm), UMESH_ERR_INVALID_ARGUMENT, "halo was built");
  umesh_mesh_free(other);
  umesh_halo_free(h);
  CHECK_ERR(umesh_halo_new(m, 8, part, 0, &h), UMESH_ERR_INVALID_ARGUMENT, "layers");
  CHECK(h == NULL);
  umesh_graph_free(g);
  free(part);
  umesh_mesh_free(m);
}

static void test_orientation(void) {
  umesh_mesh *m = grid(12, 9);
  umesh_orientation *o = NULL;
  CHECK(umesh_mesh_orient(m, &o) == UMESH_OK);
  CHECK(umesh_orientation_max_out_degree(o) <= 3);
  CHECK(umesh_orientation_reduction_completed(o) == 1);
  umesh_graph *g = NULL;
  CHECK(umesh_mesh_graph(m, UMESH_GRAPH_VERTEX, &g) == UMESH_OK);
  umesh_csr csr;
  CHECK(umesh_graph_view(g, &csr) == UMESH_OK);
  int stored = 0;
  for (int v = 0; v < csr.num_vertices; ++v) {
    const int32_t *heads;
    int32_t count;
    CHECK(umesh_orientation_out(o, v, &heads, &count) == UMESH_OK);
    stored += count;
    for (int i = csr.xadj[v]; i < csr.xadj[v + 1]; ++i) CHECK(umesh_orientation_adjacent(o, v, csr.adjncy[i]) == 1);
  }
  CHECK(stored == csr.xadj[csr.num_vertices] / 2);
  CHECK(umesh_orientation_adjacent(o, 0, csr.num_vertices - 1) == 0);
  CHECK(umesh_orientation_adjacent(o, -1, 0) == -1);
  const int32_t *heads;
  int32_t count;
  CHECK_ERR(umesh_orientation_out(o, csr.num_vertices, &heads, &count), UMESH_ERR_INVALID_ARGUMENT, "vertex");
  umesh_orientation_free(o);
  CHECK(umesh_graph_orient(&csr, &o) == UMESH_OK);
  CHECK(umesh_orientation_max_out_degree(o) <= 3);
  umesh_orientation_free(o);
  CHECK_ERR(umesh_graph_orient(NULL, &o), UMESH_ERR_INVALID_ARGUMENT, "graph");
  umesh_graph_free(g);
  umesh_mesh_free(m);
}

int main(void) {
  test_graphs_and_orderings();
  test_partitions_schedules_halos();
  test_orientation();
  printf("%d checks, %d failures\n", checks, failures);
  return failures != 0;
}
