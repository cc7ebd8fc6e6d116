/* The constrained triangulation C API: a square with a square hole read from and built in
 * memory, markers and attributes, and every bad input. */
#include "check.h"

#include <math.h>
#include <stdlib.h>

static double area(const umesh_mesh *m) {
  double a = 0;
  int32_t t;
  for (t = 0; t < umesh_mesh_num_triangles(m); ++t) {
    const int32_t *v = umesh_mesh_triangles(m) + 3 * t;
    const double *p = umesh_mesh_coords(m);
    a += ((p[2 * v[1]] - p[2 * v[0]]) * (p[2 * v[2] + 1] - p[2 * v[0] + 1]) -
          (p[2 * v[1] + 1] - p[2 * v[0] + 1]) * (p[2 * v[2]] - p[2 * v[0]])) / 2;
  }
  return a;
}

/* Progress: records calls and the last fraction; cancels at the call the user asks for. */
struct progress_log {
  int calls, cancel_at;
  double last;
  int monotone;
};
static int32_t progress(void *user, double fraction) {
  struct progress_log *l = (struct progress_log *)user;
  ++l->calls;
  if (fraction < l->last || fraction < 0 || fraction > 1) l->monotone = 0;
  l->last = fraction;
  return l->calls == l->cancel_at;
}

/* A graded size: fine on the left, coarse on the right; counts its calls. */
static double grade(void *user, double x, double y) {
  (void)y;
  ++*(int *)user;
  return 0.05 + 0.2 * x;
}

int main(int argc, char **argv) {
  const double pts[] = {0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 3, 1, 3, 3, 1, 3};
  int32_t seg[] = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4};
  const int32_t markers[] = {1, 2, 3, 4, 9, 9, 9, 9};
  double hole[] = {2, 2};
  const double region[] = {0.5, 0.5, 7.0, 0.0};
  umesh_pslg p = {pts, 8, seg, 8, markers, NULL, hole, 1, region, 1};
  umesh_triangulate_options o = umesh_triangulate_options_default();
  umesh_mesh *m = NULL;
  int32_t e;
  CHECK(o.split_crossing == 1 && o.convex_hull == 0 && o.auto_holes == -1);
  CHECK(umesh_triangulate(&p, NULL, &m) == UMESH_OK);
  CHECK(fabs(area(m) - 12.0) < 1e-12);
  CHECK(umesh_mesh_num_constrained_edges(m) == 8);
  for (e = 0; e < 8; ++e) {
    int32_t s = umesh_mesh_constrained_edge_segments(m)[e];
    CHECK(umesh_mesh_constrained_edge_markers(m)[e] == markers[s]);
  }
  for (e = 0; e < umesh_mesh_num_triangles(m); ++e) CHECK(umesh_mesh_triangle_attributes(m)[e] == 7.0);
  umesh_mesh_free(m);
  /* Without the hole seed, the hole is found from the nesting of the loops. */
  p.num_holes = 0;
  CHECK(umesh_triangulate(&p, NULL, &m) == UMESH_OK && fabs(area(m) - 12.0) < 1e-12);
  umesh_mesh_free(m);
  o.convex_hull = 1;
  o.auto_holes = 0;
  CHECK(umesh_triangulate(&p, &o, &m) == UMESH_OK && fabs(area(m) - 16.0) < 1e-12);
  umesh_mesh_free(m);
  p.num_holes = 1;

  /* A .poly file. */
  if (argc > 1) {
    umesh_pslg_file *f = NULL;
    char path[1024];
    snprintf(path, sizeof path, "%s/pslg/A.poly", argv[1]);
    CHECK(umesh_pslg_read(path, &f) == UMESH_OK);
    CHECK(umesh_pslg_file_view(f)->num_points == 29 && umesh_pslg_file_view(f)->num_segments == 29);
    CHECK(umesh_triangulate(umesh_pslg_file_view(f), NULL, &m) == UMESH_OK && umesh_mesh_num_triangles(m) > 0);
    umesh_mesh_free(m);
    umesh_pslg_file_free(f);
    f = (umesh_pslg_file *)16;
    CHECK_ERR(umesh_pslg_read("/no/such.poly", &f), UMESH_ERR_IO, "/no/such.poly");
    CHECK(f == NULL);
  }
  umesh_pslg_file_free(NULL);

  /* Bad inputs: the message names the culprit, out is NULL. */
  m = (umesh_mesh *)16;
  CHECK_ERR(umesh_triangulate(NULL, NULL, &m), UMESH_ERR_INVALID_ARGUMENT, "input");
  CHECK(m == NULL);
  CHECK_ERR(umesh_triangulate(&p, NULL, NULL), UMESH_ERR_INVALID_ARGUMENT, "out");
  seg[3] = 99;
  CHECK_ERR(umesh_triangulate(&p, NULL, &m), UMESH_ERR_INVALID_INPUT, "99");
  seg[3] = -1;
  CHECK_ERR(umesh_triangulate(&p, NULL, &m), UMESH_ERR_INVALID_INPUT, "negative");
  seg[3] = 1;
  CHECK_ERR(umesh_triangulate(&p, NULL, &m), UMESH_ERR_INVALID_INPUT, "zero length");
  seg[3] = 2;
  hole[0] = 50;
  CHECK_ERR(umesh_triangulate(&p, NULL, &m), UMESH_ERR_INVALID_INPUT, "hole 0");
  hole[0] = 2;
  {
    double nan_pts[16];
    int32_t i;
    umesh_pslg q = p;
    for (i = 0; i < 16; ++i) nan_pts[i] = pts[i];
    nan_pts[5] = NAN;
    q.points = nan_pts;
    CHECK_ERR(umesh_triangulate(&q, NULL, &m), UMESH_ERR_INVALID_INPUT, "point 2");
  }
  {
    /* Crossing diagonals: split by default, an error naming both with splitting off. */
    const int32_t cross[] = {0, 1, 1, 2, 2, 3, 3, 0, 0, 2, 1, 3};
    umesh_pslg q = {pts, 4, cross, 6, NULL, NULL, NULL, 0, NULL, 0};
    CHECK(umesh_triangulate(&q, NULL, &m) == UMESH_OK && umesh_mesh_num_vertices(m) == 5);
    umesh_mesh_free(m);
    o = umesh_triangulate_options_default();
    o.split_crossing = 0;
    CHECK_ERR(umesh_triangulate(&q, &o, &m), UMESH_ERR_INVALID_INPUT, "cross");
    o.split_crossing = 1;
    o.auto_holes = 5;
    CHECK_ERR(umesh_triangulate(&q, &o, &m), UMESH_ERR_INVALID_ARGUMENT, "auto_holes");
  }
  CHECK(umesh_mesh_num_constrained_edges(NULL) == 0 && umesh_mesh_triangle_attributes(NULL) == NULL);

  /* Quality refinement: every triangle at 30 degrees or more, area kept, report complete. */
  {
    umesh_refinement rep;
    int32_t t, k;
    double worst = 180;
    o = umesh_triangulate_options_default();
    o.min_angle_deg = 30;
    o.max_area = 0.05;
    CHECK(umesh_triangulate(&p, &o, &m) == UMESH_OK);
    CHECK(umesh_mesh_refinement(m, &rep) == UMESH_OK && rep.completed == 1 && rep.num_added > 0 && rep.num_bad == 0);
    CHECK(fabs(area(m) - 12.0) < 1e-9);
    for (t = 0; t < umesh_mesh_num_triangles(m); ++t) {
      const int32_t *v = umesh_mesh_triangles(m) + 3 * t;
      const double *c = umesh_mesh_coords(m);
      for (k = 0; k < 3; ++k) {
        const double *a = c + 2 * v[k], *b = c + 2 * v[(k + 1) % 3], *d = c + 2 * v[(k + 2) % 3];
        double ux = b[0] - a[0], uy = b[1] - a[1], wx = d[0] - a[0], wy = d[1] - a[1];
        double ang = atan2(fabs(ux * wy - uy * wx), ux * wx + uy * wy) * 180 / 3.141592653589793;
        if (ang < worst) worst = ang;
      }
    }
    CHECK(worst >= 30.0);
    umesh_mesh_free(m);
    /* Frontal placement and smoothing meet the same bounds. */
    o.frontal = 1;
    o.smoothing_passes = 2;
    CHECK(umesh_triangulate(&p, &o, &m) == UMESH_OK);
    CHECK(umesh_mesh_refinement(m, &rep) == UMESH_OK && rep.completed == 1 && rep.num_bad == 0);
    CHECK(fabs(area(m) - 12.0) < 1e-9);
    umesh_mesh_free(m);
    o.smoothing_passes = -1;
    CHECK_ERR(umesh_triangulate(&p, &o, &m), UMESH_ERR_INVALID_ARGUMENT, "smoothing_passes");
    o.smoothing_passes = 101;
    CHECK_ERR(umesh_triangulate(&p, &o, &m), UMESH_ERR_INVALID_ARGUMENT, "smoothing_passes");
    o.frontal = 0;
    o.smoothing_passes = 0;
    /* A budget: UMESH_ERR_LIMIT, and the mesh so far is handed over. */
    o.max_steiner_points = 5;
    m = NULL;
    CHECK_ERR(umesh_triangulate(&p, &o, &m), UMESH_ERR_LIMIT, "max_steiner_points");
    CHECK(m != NULL && umesh_mesh_refinement(m, &rep) == UMESH_OK && rep.completed == 0 && rep.num_added == 5);
    umesh_mesh_free(m);
    o.max_steiner_points = -2;
    CHECK_ERR(umesh_triangulate(&p, &o, &m), UMESH_ERR_INVALID_ARGUMENT, "max_steiner_points");
    o.max_steiner_points = -1;
    o.min_angle_deg = 75;
    CHECK_ERR(umesh_triangulate(&p, &o, &m), UMESH_ERR_INVALID_ARGUMENT, "min_angle_deg");
    CHECK_ERR(umesh_mesh_refinement(NULL, &rep), UMESH_ERR_INVALID_ARGUMENT, "mesh");
  }
  /* A sizing function: every triangle within the equilateral area of the size at its centroid. */
  {
    int calls = 0;
    int32_t t;
    int ok = 1;
    o = umesh_triangulate_options_default();
    o.min_angle_deg = 25;
    o.size = grade;
    o.size_user = &calls;
    CHECK(umesh_triangulate(&p, &o, &m) == UMESH_OK && calls > 0);
    for (t = 0; t < umesh_mesh_num_triangles(m); ++t) {
      const int32_t *v = umesh_mesh_triangles(m) + 3 * t;
      const double *c = umesh_mesh_coords(m);
      double cx = (c[2 * v[0]] + c[2 * v[1]] + c[2 * v[2]]) / 3, h = 0.05 + 0.2 * cx;
      double a = ((c[2 * v[1]] - c[2 * v[0]]) * (c[2 * v[2] + 1] - c[2 * v[0] + 1]) -
                  (c[2 * v[1] + 1] - c[2 * v[0] + 1]) * (c[2 * v[2]] - c[2 * v[0]])) / 2;
      if (a > h * h * sqrt(3.0) / 4 * (1 + 1e-12)) ok = 0;
    }
    CHECK(ok && fabs(area(m) - 12.0) < 1e-9);
    umesh_mesh_free(m);
  }
  /* Conforming Delaunay: no edge fails the in-circle test, and boundary Steiner points can be
     forbidden; progress is reported and can cancel. */
  {
    int32_t flips = -1;
    int64_t nflips = -1;
    struct progress_log log = {0, 0, 0.0, 1};
    o = umesh_triangulate_options_default();
    CHECK(o.conforming == 0 && o.no_boundary_steiner == 0 && o.progress == NULL);
    o.conforming = 1;
    CHECK(umesh_triangulate(&p, &o, &m) == UMESH_OK && fabs(area(m) - 12.0) < 1e-12);
    CHECK(umesh_check_delaunay(m, &flips) == UMESH_OK && flips == 0);
    CHECK(umesh_make_delaunay(m, &nflips) == UMESH_OK && nflips == 0);
    umesh_mesh_free(m);
    o = umesh_triangulate_options_default();
    o.min_angle_deg = 30;
    o.max_area = 0.0005;
    o.progress = progress;
    o.progress_user = &log;
    CHECK(umesh_triangulate(&p, &o, &m) == UMESH_OK && log.calls > 2 && log.monotone);
    umesh_mesh_free(m);
    log.calls = 0;
    log.last = 0;
    log.cancel_at = 2;
    m = (umesh_mesh *)&log; /* overwritten with NULL on failure */
    CHECK_ERR(umesh_triangulate(&p, &o, &m), UMESH_ERR_CANCELLED, "cancelled");
    CHECK(m == NULL && log.calls == 2);
    o.progress = NULL;
    o.max_area = 0;
    o.no_boundary_steiner = 1;
    CHECK(umesh_triangulate(&p, &o, &m) == UMESH_OK);
    {
      /* Every boundary vertex is an input point: the boundary edges are the 8 segments. */
      int32_t nb = 0;
      umesh_topology top;
      CHECK(umesh_mesh_topology(m, &top) == UMESH_OK);
      nb = top.num_boundary_edges;
      CHECK(nb == 8);
    }
    umesh_mesh_free(m);
  }
  /* An airfoil in a far-field box, graded; markers 1 on the airfoil and 2 on the box. */
  if (argc > 1) {
    char path[1024];
    umesh_airfoil_options ao = umesh_airfoil_options_default();
    umesh_mesh *af = NULL;
    umesh_refinement rep;
    int32_t e, ones = 0, twos = 0, others = 0;
    CHECK(ao.farfield == 20 && ao.growth == 1.2 && ao.min_angle_deg == 30 && ao.max_steiner_points == -1);
    snprintf(path, sizeof path, "%s/airfoils/naca2412.dat", argv[1]);
    ao.size_near = 0.01;
    ao.growth = 1.25;
    CHECK(umesh_airfoil_mesh(path, &ao, &af) == UMESH_OK);
    CHECK(umesh_mesh_refinement(af, &rep) == UMESH_OK && rep.completed == 1);
    for (e = 0; af && e < umesh_mesh_num_constrained_edges(af); ++e) {
      int32_t mk = umesh_mesh_constrained_edge_markers(af)[e];
      ones += mk == 1;
      twos += mk == 2;
      others += mk != 1 && mk != 2;
    }
    CHECK(ones > 100 && twos >= 4 && others == 0);
    umesh_mesh_free(af);
    ao.growth = 0.5;
    CHECK_ERR(umesh_airfoil_mesh(path, &ao, &af), UMESH_ERR_INVALID_ARGUMENT, "growth");
    CHECK(af == NULL);
    ao = umesh_airfoil_options_default();
    ao.farfield = 0.01;
    CHECK_ERR(umesh_airfoil_mesh(path, &ao, &af), UMESH_ERR_INVALID_ARGUMENT, "far");
    CHECK_ERR(umesh_airfoil_mesh("/nonexistent.dat", NULL, &af), UMESH_ERR_IO, "nonexistent");
    CHECK_ERR(umesh_airfoil_mesh(NULL, NULL, &af), UMESH_ERR_INVALID_ARGUMENT, "path");
  }

  /* Vertex kinds: input points, a merged duplicate, Steiner points; they follow a reordering. */
  {
    const double dp[] = {0, 0, 1, 0, 1, 1, 0, 1, 1, 0};
    int32_t ds[] = {0, 1, 1, 2, 2, 3, 3, 0};
    umesh_pslg dq = {dp, 5, ds, 4, NULL, NULL, NULL, 0, NULL, 0};
    umesh_mesh *km = NULL;
    int32_t v, counts[3] = {0, 0, 0}, after[3] = {0, 0, 0};
    const int32_t *k;
    o = umesh_triangulate_options_default();
    o.min_angle_deg = 30;
    o.max_area = 0.01;
    CHECK(umesh_triangulate(&dq, &o, &km) == UMESH_OK);
    k = umesh_mesh_vertex_kinds(km);
    CHECK(k != NULL && k[0] == UMESH_VERTEX_INPUT && k[3] == UMESH_VERTEX_INPUT &&
          k[4] == UMESH_VERTEX_DUPLICATE && k[5] == UMESH_VERTEX_STEINER);
    for (v = 0; k && v < umesh_mesh_num_vertices(km); ++v) ++counts[k[v]];
    CHECK(counts[0] == 4 && counts[2] == 1 && counts[1] == umesh_mesh_num_vertices(km) - 5);
    CHECK(umesh_reorder(km, UMESH_ORDERING_REVERSE_CUTHILL_MCKEE, NULL) == UMESH_OK);
    k = umesh_mesh_vertex_kinds(km);
    for (v = 0; k && v < umesh_mesh_num_vertices(km); ++v) ++after[k[v]];
    CHECK(after[0] == counts[0] && after[1] == counts[1] && after[2] == counts[2]);
    CHECK(umesh_mesh_vertex_kinds(NULL) == NULL);
    umesh_mesh_free(km);
  }

  /* Adaptive refinement of an existing mesh: bounds per input triangle, vertices and segment
     markers kept. */
  {
    umesh_mesh *coarse = NULL, *fine = NULL, *flat3d = NULL;
    double *bound;
    int32_t t, nt, nv, ok = 1, e, marked = 1;
    umesh_refinement rep;
    CHECK(umesh_triangulate(&p, NULL, &coarse) == UMESH_OK);
    nt = umesh_mesh_num_triangles(coarse);
    nv = umesh_mesh_num_vertices(coarse);
    bound = (double *)calloc((size_t)nt, sizeof(double));
    for (t = 0; t < nt; ++t) {
      const int32_t *v = umesh_mesh_triangles(coarse) + 3 * t;
      const double *c = umesh_mesh_coords(coarse);
      bound[t] = (c[2 * v[0]] + c[2 * v[1]] + c[2 * v[2]]) / 3 < 2 ? 0.01 : 0;
    }
    CHECK(umesh_refine(coarse, bound, NULL, &fine) == UMESH_OK);
    CHECK(umesh_mesh_refinement(fine, &rep) == UMESH_OK && rep.completed == 1 && rep.num_added > 50);
    CHECK(fabs(area(fine) - 12.0) < 1e-12);
    for (t = 0; t < nv * 2; ++t)
      if (umesh_mesh_coords(fine)[t] != umesh_mesh_coords(coarse)[t]) ok = 0;
    CHECK(ok);
    for (t = 0; t < umesh_mesh_num_triangles(fine); ++t) {
      const int32_t *v = umesh_mesh_triangles(fine) + 3 * t;
      const double *c = umesh_mesh_coords(fine);
      double cx = (c[2 * v[0]] + c[2 * v[1]] + c[2 * v[2]]) / 3;
      double a = ((c[2 * v[1]] - c[2 * v[0]]) * (c[2 * v[2] + 1] - c[2 * v[0] + 1]) -
                  (c[2 * v[1] + 1] - c[2 * v[0] + 1]) * (c[2 * v[2]] - c[2 * v[0]])) / 2;
      double cy = (c[2 * v[0] + 1] + c[2 * v[1] + 1] + c[2 * v[2] + 1]) / 3;
      int32_t s2;
      /* The input triangle holding the centroid gives the bound. */
      for (s2 = 0; s2 < nt; ++s2) {
        const int32_t *w = umesh_mesh_triangles(coarse) + 3 * s2;
        const double *d = umesh_mesh_coords(coarse);
        int k, in = 1;
        for (k = 0; k < 3; ++k) {
          const double *p0 = d + 2 * w[k], *p1 = d + 2 * w[(k + 1) % 3];
          if ((p1[0] - p0[0]) * (cy - p0[1]) - (p1[1] - p0[1]) * (cx - p0[0]) < 0) in = 0;
        }
        if (in) break;
      }
      if (s2 == nt || (bound[s2] > 0 && a > bound[s2] * (1 + 1e-12))) ok = 0;
    }
    CHECK(ok);
    for (e = 0; e < umesh_mesh_num_constrained_edges(fine); ++e) {
      const int32_t *ce = umesh_mesh_constrained_edges(fine) + 2 * e;
      const double *c = umesh_mesh_coords(fine);
      double mx = (c[2 * ce[0]] + c[2 * ce[1]]) / 2, my = (c[2 * ce[0] + 1] + c[2 * ce[1] + 1]) / 2;
      int32_t want = my == 0 ? 1 : mx == 4 ? 2 : my == 4 ? 3 : mx == 0 ? 4 : 9;
      if (umesh_mesh_constrained_edge_markers(fine)[e] != want) marked = 0;
    }
    CHECK(marked);
    umesh_mesh_free(fine);
    bound[0] = NAN;
    CHECK_ERR(umesh_refine(coarse, bound, NULL, &fine), UMESH_ERR_INVALID_INPUT, "max_area[0]");
    CHECK(fine == NULL);
    CHECK_ERR(umesh_refine(NULL, bound, NULL, &fine), UMESH_ERR_INVALID_ARGUMENT, "mesh");
    CHECK_ERR(umesh_refine(coarse, bound, NULL, NULL), UMESH_ERR_INVALID_ARGUMENT, "out");
    {
      const double xyz[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
      const int32_t tri[] = {0, 1, 2};
      CHECK(umesh_mesh_new(3, xyz, 3, tri, 1, &flat3d) == UMESH_OK);
      CHECK_ERR(umesh_refine(flat3d, NULL, NULL, &fine), UMESH_ERR_INVALID_ARGUMENT, "planar");
      umesh_mesh_free(flat3d);
    }
    free(bound);
    umesh_mesh_free(coarse);
  }
  printf("%d checks, %d failed\n", checks, failures);
  return failures == 0 ? 0 : 1;
}
