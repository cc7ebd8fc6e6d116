/* The Delaunay C API: triangulation, duplicates, collinear input, hull, insertion, location,
 * Lawson flips, the check, and every bad input. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double rnd(unsigned long long *s) {
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*s >> 11) / 9007199254740992.0;
}

static void test_basic(void) {
  /* A unit square with its centre, and a duplicate of corner 1. */
  const double xy[] = {0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5, 1, 0};
  umesh_mesh *m = NULL;
  umesh_delaunay_options o = umesh_delaunay_options_default();
  int32_t kept = 99, violations = -1, i;
  CHECK(o.algorithm == UMESH_DELAUNAY_AUTO);
  CHECK(umesh_delaunay(xy, 6, &o, &m) == UMESH_OK);
  CHECK(umesh_mesh_num_vertices(m) == 6 && umesh_mesh_num_triangles(m) == 4);
  CHECK(umesh_mesh_duplicate_of(m, 5, &kept) == UMESH_OK && kept == 1);
  CHECK(umesh_mesh_duplicate_of(m, 4, &kept) == UMESH_OK && kept == -1);
  CHECK_ERR(umesh_mesh_duplicate_of(m, 6, &kept), UMESH_ERR_INVALID_ARGUMENT, "vertex");
  CHECK_ERR(umesh_mesh_duplicate_of(m, -1, &kept), UMESH_ERR_INVALID_ARGUMENT, "vertex");
  CHECK(kept == -1);
  CHECK(umesh_check_delaunay(m, &violations) == UMESH_OK && violations == 0);
  for (i = 0; i < 3 * umesh_mesh_num_triangles(m); ++i) CHECK(umesh_mesh_triangles(m)[i] != 5);
  {
    int32_t hull[6], count = 0;
    CHECK(umesh_delaunay_hull(m, hull, &count) == UMESH_OK && count == 4);
    CHECK_ERR(umesh_delaunay_hull(m, hull, NULL), UMESH_ERR_INVALID_ARGUMENT, "hull_count");
  }
  umesh_mesh_free(m);

  /* Collinear: no triangles, still OK. */
  {
    const double line[] = {0, 0, 1, 1, 2, 2, 3, 3};
    int32_t hull[4], count = 0;
    CHECK(umesh_delaunay(line, 4, NULL, &m) == UMESH_OK);
    CHECK(umesh_mesh_num_triangles(m) == 0 && umesh_mesh_num_vertices(m) == 4);
    CHECK(umesh_convex_hull(line, 4, 1, hull, &count) == UMESH_OK && count == 4);
    CHECK(hull[0] == 0 && hull[3] == 3);
    CHECK(umesh_convex_hull(line, 4, 0, hull, &count) == UMESH_OK && count == 2);
    count = 0;
    CHECK(umesh_delaunay_hull(m, hull, &count) == UMESH_OK && count == 4 && hull[0] == 0 && hull[3] == 3);
    /* Inserting a point off the line triangulates anew. */
    CHECK(umesh_delaunay_insert(m, 0, 1, &i) == UMESH_OK && i == 4);
    CHECK(umesh_mesh_num_triangles(m) == 3);
    umesh_mesh_free(m);
  }
  /* Empty input is a valid empty mesh. */
  CHECK(umesh_delaunay(NULL, 0, NULL, &m) == UMESH_OK && umesh_mesh_num_vertices(m) == 0);
  umesh_mesh_free(m);
}

static void test_bad_inputs(void) {
  double xy[] = {0, 0, 1, 0, 0, 1};
  umesh_mesh *m = (umesh_mesh *)16;
  umesh_delaunay_options o = umesh_delaunay_options_default();
  int32_t hull[3], count = -5;
  CHECK_ERR(umesh_delaunay(xy, 3, NULL, NULL), UMESH_ERR_INVALID_ARGUMENT, "out");
  CHECK_ERR(umesh_delaunay(NULL, 3, NULL, &m), UMESH_ERR_INVALID_ARGUMENT, "xy");
  CHECK(m == NULL);
  CHECK_ERR(umesh_delaunay(xy, -1, NULL, &m), UMESH_ERR_INVALID_ARGUMENT, "num_points");
  o.algorithm = 77;
  CHECK_ERR(umesh_delaunay(xy, 3, &o, &m), UMESH_ERR_INVALID_ARGUMENT, "algorithm");
  xy[3] = NAN;
  CHECK_ERR(umesh_delaunay(xy, 3, NULL, &m), UMESH_ERR_INVALID_INPUT, "point 1");
  xy[3] = 0;
  xy[4] = INFINITY;
  CHECK_ERR(umesh_delaunay(xy, 3, NULL, &m), UMESH_ERR_INVALID_INPUT, "point 2");
  CHECK_ERR(umesh_convex_hull(xy, 3, 0, hull, &count), UMESH_ERR_INVALID_INPUT, "point 2");
  CHECK(count == -5);
  xy[4] = 0;
  CHECK_ERR(umesh_convex_hull(xy, 3, 0, NULL, &count), UMESH_ERR_INVALID_ARGUMENT, "hull");
  CHECK_ERR(umesh_convex_hull(xy, 3, 0, hull, NULL), UMESH_ERR_INVALID_ARGUMENT, "hull_count");

  CHECK(umesh_delaunay(xy, 3, NULL, &m) == UMESH_OK);
  {
    int32_t t = -1, idx = -7;
    int64_t flips = -1;
    double bc[3];
    CHECK_ERR(umesh_delaunay_insert(m, NAN, 0, &idx), UMESH_ERR_INVALID_INPUT, "not finite");
    CHECK(idx == -7 && umesh_mesh_num_vertices(m) == 3);
    CHECK_ERR(umesh_delaunay_insert(NULL, 0, 0, &idx), UMESH_ERR_INVALID_ARGUMENT, "mesh");
    CHECK_ERR(umesh_delaunay_insert(m, 0, 0, NULL), UMESH_ERR_INVALID_ARGUMENT, "index");
    CHECK_ERR(umesh_locate(m, 0, INFINITY, &t, bc), UMESH_ERR_INVALID_INPUT, "not finite");
    CHECK_ERR(umesh_locate(m, 0, 0, NULL, bc), UMESH_ERR_INVALID_ARGUMENT, "triangle");
    CHECK_ERR(umesh_make_delaunay(NULL, &flips), UMESH_ERR_INVALID_ARGUMENT, "mesh");
    CHECK_ERR(umesh_check_delaunay(m, NULL), UMESH_ERR_INVALID_ARGUMENT, "violations");
  }
  umesh_mesh_free(m);

  /* A clockwise triangle and a 3D mesh are refused by the planar operations. */
  {
    const int32_t cw[] = {0, 2, 1};
    const double xyz[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const int32_t tri[] = {0, 1, 2};
    int32_t t = -1;
    int64_t flips = -1;
    CHECK(umesh_mesh_new(2, xy, 3, cw, 1, &m) == UMESH_OK);
    CHECK_ERR(umesh_make_delaunay(m, &flips), UMESH_ERR_INVALID_INPUT, "triangle 0");
    CHECK(flips == -1);
    CHECK_ERR(umesh_locate(m, 0.1, 0.1, &t, NULL), UMESH_ERR_INVALID_INPUT, "clockwise");
    umesh_mesh_free(m);
    CHECK(umesh_mesh_new(3, xyz, 3, tri, 1, &m) == UMESH_OK);
    CHECK_ERR(umesh_make_delaunay(m, &flips), UMESH_ERR_INVALID_ARGUMENT, "2D");
    umesh_mesh_free(m);
  }
  /* A non-manifold edge. */
  {
    const double p[] = {0, 0, 1, 0, 0.5, 1, 0.5, -1, 0.5, 2};
    const int32_t tri[] = {0, 1, 2, 1, 0, 3, 0, 1, 4};
    int64_t flips = -1;
    CHECK(umesh_mesh_new(2, p, 5, tri, 3, &m) == UMESH_OK);
    CHECK_ERR(umesh_make_delaunay(m, &flips), UMESH_ERR_TOPOLOGY, "edge (0, 1)");
    umesh_mesh_free(m);
  }
}

static void test_insert_locate_flip(void) {
  enum { N = 2000 };
  static double xy[2 * N];
  unsigned long long s = 99;
  umesh_mesh *all = NULL, *inc = NULL;
  int32_t i, violations = -1;
  for (i = 0; i < 2 * N; ++i) xy[i] = rnd(&s);
  CHECK(umesh_delaunay(xy, N, NULL, &all) == UMESH_OK);
  CHECK(umesh_delaunay(xy, 3, NULL, &inc) == UMESH_OK);
  for (i = 3; i < N; ++i) {
    int32_t idx = -1;
    CHECK(umesh_delaunay_insert(inc, xy[2 * i], xy[2 * i + 1], &idx) == UMESH_OK && idx == i);
  }
  CHECK(umesh_mesh_num_triangles(inc) == umesh_mesh_num_triangles(all));
  {
    /* Divide and conquer gives the same triangles. */
    umesh_mesh *dc = NULL;
    umesh_delaunay_options o = umesh_delaunay_options_default();
    o.algorithm = UMESH_DELAUNAY_DIVIDE_AND_CONQUER;
    CHECK(umesh_delaunay(xy, N, &o, &dc) == UMESH_OK);
    CHECK(umesh_mesh_num_triangles(dc) == umesh_mesh_num_triangles(all));
    CHECK(umesh_check_delaunay(dc, &violations) == UMESH_OK && violations == 0);
    umesh_mesh_free(dc);
  }
  CHECK(umesh_check_delaunay(inc, &violations) == UMESH_OK && violations == 0);
  {
    int32_t idx = -1;
    CHECK(umesh_delaunay_insert(inc, xy[10], xy[11], &idx) == UMESH_OK && idx == 5);
    CHECK(umesh_mesh_num_vertices(inc) == N);
  }
  /* Location: inside gives a triangle whose barycentric coordinates rebuild the point. */
  for (i = 0; i < 200; ++i) {
    double q[2], bc[3], x = 0, y = 0;
    int32_t t = i % 5 - 1, k;
    q[0] = rnd(&s) * 0.8 + 0.1;
    q[1] = rnd(&s) * 0.8 + 0.1;
    CHECK(umesh_locate(all, q[0], q[1], &t, bc) == UMESH_OK && t >= 0);
    for (k = 0; k < 3; ++k) {
      int32_t v = umesh_mesh_triangles(all)[3 * t + k];
      x += bc[k] * xy[2 * v];
      y += bc[k] * xy[2 * v + 1];
      CHECK(bc[k] >= -1e-12);
    }
    CHECK(fabs(x - q[0]) < 1e-12 && fabs(y - q[1]) < 1e-12);
  }
  {
    int32_t t = 0;
    CHECK(umesh_locate(all, 5.0, 5.0, &t, NULL) == UMESH_OK && t == -1);
  }
  umesh_mesh_free(inc);

  /* Lawson: a fan of a convex polygon becomes the Delaunay triangulation. */
  {
    enum { K = 40 };
    double poly[2 * K];
    int32_t fan[3 * (K - 2)];
    int64_t flips = 0;
    umesh_mesh *m = NULL;
    for (i = 0; i < K; ++i) {
      poly[2 * i] = 2.0 * cos(6.283185307179586 * i / K);
      poly[2 * i + 1] = sin(6.283185307179586 * i / K);
    }
    for (i = 0; i < K - 2; ++i) {
      fan[3 * i] = 0;
      fan[3 * i + 1] = i + 1;
      fan[3 * i + 2] = i + 2;
    }
    CHECK(umesh_mesh_new(2, poly, K, fan, K - 2, &m) == UMESH_OK);
    CHECK(umesh_check_delaunay(m, &violations) == UMESH_OK && violations > 0);
    CHECK(umesh_make_delaunay(m, &flips) == UMESH_OK && flips > 0);
    CHECK(umesh_check_delaunay(m, &violations) == UMESH_OK && violations == 0);
    umesh_mesh_free(m);
  }
  umesh_mesh_free(all);
}

static double polygon_area(const double *v, const int32_t *idx, int32_t k) {
  double a = 0;
  int32_t i;
  for (i = 0; i < k; ++i) {
    const double *p = v + 2 * idx[i], *q = v + 2 * idx[(i + 1) % k];
    a += p[0] * q[1] - p[1] * q[0];
  }
  return a / 2;
}

static void test_voronoi(void) {
  enum { N = 500 };
  static double xy[2 * N];
  unsigned long long s = 4;
  umesh_voronoi_diagram *v = NULL;
  umesh_voronoi_options o = umesh_voronoi_options_default();
  int32_t i;
  double total = 0;
  for (i = 0; i < 2 * N; ++i) xy[i] = rnd(&s);
  CHECK(o.clip == UMESH_VORONOI_CLIP_NONE);
  CHECK(umesh_voronoi(xy, N, NULL, &v) == UMESH_OK);
  CHECK(umesh_voronoi_num_edges(v) > 0 && umesh_voronoi_num_vertices(v) > 0);
  {
    int32_t rays = 0, bounded = 0;
    for (i = 0; i < umesh_voronoi_num_edges(v); ++i) rays += umesh_voronoi_edges(v)[4 * i + 3] == -1;
    for (i = 0; i < N; ++i) bounded += umesh_voronoi_cell_bounded(v)[i];
    CHECK(rays == N - bounded); /* one ray per hull edge, as many as hull sites */
  }
  umesh_voronoi_free(v);
  o.clip = UMESH_VORONOI_CLIP_BOX;
  o.clip_box[0] = -1;
  o.clip_box[1] = -1;
  o.clip_box[2] = 2;
  o.clip_box[3] = 2;
  CHECK(umesh_voronoi(xy, N, &o, &v) == UMESH_OK);
  for (i = 0; i < N; ++i) {
    const int32_t *off = umesh_voronoi_cell_offsets(v);
    total += polygon_area(umesh_voronoi_vertices(v), umesh_voronoi_cell_vertices(v) + off[i], off[i + 1] - off[i]);
  }
  CHECK(fabs(total - 9.0) < 1e-9);
  umesh_voronoi_free(v);
  umesh_voronoi_free(NULL);

  v = (umesh_voronoi_diagram *)16;
  o.clip_box[2] = -2;
  CHECK_ERR(umesh_voronoi(xy, N, &o, &v), UMESH_ERR_INVALID_INPUT, "box");
  CHECK(v == NULL);
  o.clip = 9;
  CHECK_ERR(umesh_voronoi(xy, N, &o, &v), UMESH_ERR_INVALID_ARGUMENT, "clip");
  o.clip = UMESH_VORONOI_CLIP_POLYGON;
  o.polygon = NULL;
  o.polygon_count = 4;
  CHECK_ERR(umesh_voronoi(xy, N, &o, &v), UMESH_ERR_INVALID_ARGUMENT, "polygon");
  {
    const double line[] = {0, 0, 1, 1, 2, 2};
    CHECK_ERR(umesh_voronoi(line, 3, NULL, &v), UMESH_ERR_INVALID_INPUT, "collinear");
  }
  CHECK_ERR(umesh_voronoi(xy, N, NULL, NULL), UMESH_ERR_INVALID_ARGUMENT, "out");
  CHECK(umesh_voronoi_num_vertices(NULL) == 0 && umesh_voronoi_vertices(NULL) == NULL);
}

static void test_queries(void) {
  enum { N = 300 };
  static double xy[2 * N], values[N];
  unsigned long long s = 8;
  umesh_mesh *m = NULL;
  int32_t nearest[N], edges[2 * (N - 1)], ne = 0, i, j;
  double q[8] = {0.3, 0.3, 0.5, 0.6, 0.7, 0.2, 9, 9}, out[4] = {0, 0, 0, 0};
  for (i = 0; i < 2 * N; ++i) xy[i] = rnd(&s);
  for (i = 0; i < N; ++i) values[i] = 2 * xy[2 * i] + 5 * xy[2 * i + 1] - 1;
  CHECK(umesh_delaunay(xy, N, NULL, &m) == UMESH_OK);
  CHECK(umesh_nearest_neighbors(m, nearest) == UMESH_OK);
  for (i = 0; i < N; i += 37) {
    double best = 1e300, got;
    for (j = 0; j < N; ++j) {
      double d = (xy[2 * i] - xy[2 * j]) * (xy[2 * i] - xy[2 * j]) + (xy[2 * i + 1] - xy[2 * j + 1]) * (xy[2 * i + 1] - xy[2 * j + 1]);
      if (j != i && d < best) best = d;
    }
    j = nearest[i];
    got = (xy[2 * i] - xy[2 * j]) * (xy[2 * i] - xy[2 * j]) + (xy[2 * i + 1] - xy[2 * j + 1]) * (xy[2 * i + 1] - xy[2 * j + 1]);
    CHECK(got == best);
  }
  CHECK(umesh_euclidean_mst(m, edges, &ne) == UMESH_OK && ne == N - 1);
  CHECK(umesh_interpolate_linear(m, values, q, 4, out) == UMESH_OK);
  for (i = 0; i < 3; ++i) CHECK(fabs(out[i] - (2 * q[2 * i] + 5 * q[2 * i + 1] - 1)) < 1e-12);
  CHECK(isnan(out[3]));
  CHECK(umesh_interpolate_natural(m, values, q, 4, out) == UMESH_OK);
  for (i = 0; i < 3; ++i) CHECK(fabs(out[i] - (2 * q[2 * i] + 5 * q[2 * i + 1] - 1)) < 1e-12);
  CHECK(isnan(out[3]));
  q[0] = NAN;
  out[0] = 42;
  CHECK_ERR(umesh_interpolate_natural(m, values, q, 4, out), UMESH_ERR_INVALID_INPUT, "query point 0");
  CHECK(out[0] == 42);
  CHECK_ERR(umesh_interpolate_linear(m, NULL, q, 4, out), UMESH_ERR_INVALID_ARGUMENT, "values");
  CHECK_ERR(umesh_interpolate_linear(m, values, q, -1, out), UMESH_ERR_INVALID_ARGUMENT, "num_queries");
  CHECK_ERR(umesh_nearest_neighbors(m, NULL), UMESH_ERR_INVALID_ARGUMENT, "nearest");
  CHECK_ERR(umesh_euclidean_mst(NULL, edges, &ne), UMESH_ERR_INVALID_ARGUMENT, "mesh");
  umesh_mesh_free(m);
}

static void test_farthest(void) {
  enum { N = 400 };
  static double xy[2 * N];
  unsigned long long s = 12;
  umesh_mesh *m = NULL;
  umesh_voronoi_diagram *v = NULL;
  int32_t unused = -1, i, a = -1, b = -1, c = -1, cmp = 9;
  double angle = -1;
  for (i = 0; i < 2 * N; ++i) xy[i] = rnd(&s);
  CHECK(umesh_farthest_delaunay(xy, N, &m, &unused) == UMESH_OK);
  CHECK(unused > 0 && umesh_mesh_num_triangles(m) == N - unused - 2);
  umesh_mesh_free(m);
  CHECK(umesh_farthest_voronoi(xy, N, &v) == UMESH_OK);
  CHECK(umesh_voronoi_num_edges(v) == 2 * (N - unused) - 3);
  umesh_voronoi_free(v);
  {
    /* The 12 integer points of x^2 + y^2 = 25, exactly cocircular, counter-clockwise. */
    const double poly[24] = {5, 0, 4, 3, 3, 4, 0, 5, -3, 4, -4, 3, -5, 0, -4, -3, -3, -4, 0, -5, 3, -4, 4, -3};
    double seq_a[30], seq_b[30], brute = 10;
    umesh_mesh *lex = NULL, *maxmin = NULL;
    int32_t x, y, z;
    for (x = 0; x < 12; ++x)
      for (y = 0; y < 12; ++y)
        for (z = 0; z < 12; ++z)
          if (x != y && y != z && x != z) {
            double ux = poly[2 * x] - poly[2 * y], uy = poly[2 * x + 1] - poly[2 * y + 1];
            double vx = poly[2 * z] - poly[2 * y], vy = poly[2 * z + 1] - poly[2 * y + 1];
            double t = atan2(fabs(ux * vy - uy * vx), ux * vx + uy * vy);
            if (t < brute) brute = t;
          }
    CHECK(umesh_sharpest_angle(poly, 12, &a, &b, &c, &angle) == UMESH_OK);
    CHECK(fabs(angle - brute) < 1e-12);
    CHECK(umesh_optimal_angle_triangulation(poly, 12, UMESH_ANGLE_LEX_MIN, &lex) == UMESH_OK);
    CHECK(umesh_optimal_angle_triangulation(poly, 12, UMESH_ANGLE_MAX_MIN, &maxmin) == UMESH_OK);
    CHECK(umesh_mesh_num_triangles(lex) == 10 && umesh_mesh_num_triangles(maxmin) == 10);
    CHECK(umesh_angle_sequence(lex, seq_a) == UMESH_OK && umesh_angle_sequence(maxmin, seq_b) == UMESH_OK);
    CHECK(umesh_compare_angle_sequences(seq_a, 30, seq_b, 30, &cmp) == UMESH_OK && cmp <= 0);
    CHECK(umesh_compare_angle_sequences(seq_a, 30, seq_a, 30, &cmp) == UMESH_OK && cmp == 0);
    CHECK(umesh_compare_angle_sequences(seq_a, 29, seq_a, 30, &cmp) == UMESH_OK && cmp == -1);
    umesh_mesh_free(lex);
    umesh_mesh_free(maxmin);
  }
  {
    const double reflex[] = {0, 0, 2, 0, 1, 0.5, 2, 2, 0, 2};
    const double line[] = {0, 0, 1, 1, 2, 2};
    a = -7;
    CHECK_ERR(umesh_sharpest_angle(reflex, 5, &a, &b, &c, &angle), UMESH_ERR_INVALID_INPUT, "vertex 2");
    CHECK(a == -7);
    m = (umesh_mesh *)16;
    CHECK_ERR(umesh_optimal_angle_triangulation(reflex, 5, UMESH_ANGLE_LEX_MIN, &m), UMESH_ERR_INVALID_INPUT, "reflex");
    CHECK(m == NULL);
    CHECK_ERR(umesh_optimal_angle_triangulation(reflex, 5, 7, &m), UMESH_ERR_INVALID_ARGUMENT, "objective");
    CHECK_ERR(umesh_farthest_delaunay(line, 3, &m, NULL), UMESH_ERR_INVALID_INPUT, "hull vertices");
    CHECK_ERR(umesh_farthest_delaunay(NULL, 3, &m, NULL), UMESH_ERR_INVALID_ARGUMENT, "xy");
    CHECK_ERR(umesh_compare_angle_sequences(NULL, 3, line, 3, &cmp), UMESH_ERR_INVALID_ARGUMENT, "a");
  }
}

int main(void) {
  test_farthest();
  test_queries();
  test_voronoi();
  test_basic();
  test_bad_inputs();
  test_insert_locate_flip();
  printf("%d checks, %d failed\n", checks, failures);
  return failures == 0 ? 0 : 1;
}
