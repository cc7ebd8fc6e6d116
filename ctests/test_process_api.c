/* Simplification and optimisation from C: results, and every bad input. */
#include "check.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

/* Whether (a, b) is an edge of some triangle. */
static int has_edge(const umesh_mesh *m, int32_t a, int32_t b) {
  const int32_t *t = umesh_mesh_triangles(m);
  for (int i = 0; i < umesh_mesh_num_triangles(m); ++i)
    for (int k = 0; k < 3; ++k) {
      int32_t u = t[3 * i + k], v = t[3 * i + (k + 1) % 3];
      if ((u == a && v == b) || (u == b && v == a)) return 1;
    }
  return 0;
}

int main(int argc, char **argv) {
  if (argc < 2) return 2;
  char path[4096];
  snprintf(path, sizeof path, "%s/meshes/fandisk.obj", argv[1]);
  umesh_mesh *fandisk = NULL;
  CHECK(umesh_mesh_read(path, &fandisk) == UMESH_OK);

  umesh_simplify_options so = umesh_simplify_options_default();
  umesh_mesh *out = NULL;
  CHECK_ERR(umesh_simplify(fandisk, &so, &out), UMESH_ERR_INVALID_ARGUMENT, "stop criterion");
  CHECK(out == NULL);
  CHECK_ERR(umesh_simplify(fandisk, NULL, &out), UMESH_ERR_INVALID_ARGUMENT, "options");
  CHECK_ERR(umesh_simplify(NULL, &so, &out), UMESH_ERR_INVALID_ARGUMENT, "input");
  so.target_ratio = 2;
  CHECK_ERR(umesh_simplify(fandisk, &so, &out), UMESH_ERR_INVALID_ARGUMENT, "target_ratio");
  so.target_ratio = 0.2;
  so.max_error = -1;
  CHECK_ERR(umesh_simplify(fandisk, &so, &out), UMESH_ERR_INVALID_ARGUMENT, "max_error");
  so.max_error = 0;
  /* Two normals are at most 180 degrees apart: a larger feature angle is a mistake. */
  so.feature_angle_deg = 200;
  CHECK_ERR(umesh_simplify(fandisk, &so, &out), UMESH_ERR_INVALID_ARGUMENT, "feature_angle_deg");
  so.feature_angle_deg = NAN;
  CHECK_ERR(umesh_simplify(fandisk, &so, &out), UMESH_ERR_INVALID_ARGUMENT, "feature_angle_deg");
  CHECK(out == NULL);
  so.feature_angle_deg = 40;
  CHECK(umesh_simplify(fandisk, &so, &out) == UMESH_OK);
  CHECK(umesh_mesh_num_triangles(out) <= 2600);
  double err = umesh_mesh_simplification_error(out);
  CHECK(err > 0 && err < 0.01);
  umesh_topology a, b;
  CHECK(umesh_mesh_topology(fandisk, &a) == UMESH_OK && umesh_mesh_topology(out, &b) == UMESH_OK);
  CHECK(a.genus == b.genus && b.is_manifold == 1);

  /* The distance criterion, and a bad criterion. */
  umesh_simplify_options dco = umesh_simplify_options_default();
  dco.target_ratio = 0.3;
  dco.criterion = UMESH_SIMPLIFY_DISTANCE;
  umesh_mesh *dm = NULL;
  CHECK(umesh_simplify(fandisk, &dco, &dm) == UMESH_OK);
  CHECK(umesh_mesh_num_triangles(dm) <= 3900);
  umesh_mesh_free(dm);
  dco.criterion = 9;
  CHECK_ERR(umesh_simplify(fandisk, &dco, &dm), UMESH_ERR_INVALID_ARGUMENT, "criterion");
  dco.criterion = UMESH_SIMPLIFY_DISTANCE;
  dco.collapse = UMESH_SIMPLIFY_VERTEX_REMOVAL;
  CHECK_ERR(umesh_simplify(fandisk, &dco, &dm), UMESH_ERR_INVALID_ARGUMENT, "distance");

  /* Vertex removal keeps the input's positions. */
  umesh_simplify_options vo = umesh_simplify_options_default();
  vo.target_ratio = 0.2;
  vo.collapse = UMESH_SIMPLIFY_VERTEX_REMOVAL;
  vo.feature_angle_deg = 40;
  umesh_mesh *vr = NULL;
  CHECK(umesh_simplify(fandisk, &vo, &vr) == UMESH_OK);
  const int32_t *org = umesh_mesh_vertex_origin(vr);
  int same_pos = org != NULL;
  for (int v = 0; org && v < umesh_mesh_num_vertices(vr); ++v)
    for (int k = 0; k < 3; ++k) same_pos = same_pos && umesh_mesh_coords(vr)[3 * v + k] == umesh_mesh_coords(fandisk)[3 * org[v] + k];
  CHECK(same_pos);
  umesh_mesh_free(vr);
  /* The other hole fill, a bad one, and a hole fill asked of the collapses. */
  vo.hole_fill = UMESH_HOLE_FILL_MAX_MIN_ANGLE;
  CHECK(umesh_simplify(fandisk, &vo, &vr) == UMESH_OK);
  CHECK(umesh_mesh_num_triangles(vr) <= 2590);
  umesh_mesh_free(vr);
  vr = NULL;
  vo.hole_fill = 5;
  CHECK_ERR(umesh_simplify(fandisk, &vo, &vr), UMESH_ERR_INVALID_ARGUMENT, "hole_fill");
  vo.hole_fill = UMESH_HOLE_FILL_MAX_MIN_ANGLE;
  vo.collapse = UMESH_SIMPLIFY_EDGE_COLLAPSE;
  CHECK_ERR(umesh_simplify(fandisk, &vo, &vr), UMESH_ERR_INVALID_ARGUMENT, "hole_fill");
  CHECK(vr == NULL);
  vo.collapse = UMESH_SIMPLIFY_VERTEX_REMOVAL;
  vo.hole_fill = UMESH_HOLE_FILL_LEAST_ERROR;
  umesh_progressive *none = NULL;
  CHECK_ERR(umesh_simplify_progressive(fandisk, &vo, &none), UMESH_ERR_INVALID_ARGUMENT, "edge collapses");

  /* Holes close only by edge collapse, and only where the boundary may move. */
  umesh_simplify_options ho = umesh_simplify_options_default();
  ho.target_ratio = 0.2;
  ho.close_holes = 1;
  ho.collapse = UMESH_SIMPLIFY_VERTEX_REMOVAL;
  umesh_mesh *hm = NULL;
  CHECK_ERR(umesh_simplify(fandisk, &ho, &hm), UMESH_ERR_INVALID_ARGUMENT, "close_holes");
  ho.collapse = UMESH_SIMPLIFY_EDGE_COLLAPSE;
  ho.lock_boundary = 1;
  CHECK_ERR(umesh_simplify(fandisk, &ho, &hm), UMESH_ERR_INVALID_ARGUMENT, "close_holes");
  CHECK(hm == NULL);
  ho.lock_boundary = 0;
  CHECK(umesh_simplify(fandisk, &ho, &hm) == UMESH_OK);
  umesh_mesh_free(hm);

  /* A progressive record: a level equals the direct simplification to its count in one
     queue, and the default (two halves side by side, then one queue) keeps as many
     triangles. */
  umesh_simplify_options po = umesh_simplify_options_default();
  po.feature_angle_deg = 40;
  po.single_queue = 1;
  umesh_progressive *prog = NULL;
  CHECK(umesh_simplify_progressive(fandisk, &po, &prog) == UMESH_OK);
  CHECK(umesh_progressive_min_triangles(prog) < 500);
  umesh_mesh *level = NULL, *direct = NULL;
  CHECK(umesh_progressive_extract(prog, 3000, &level) == UMESH_OK);
  po.target_triangles = 3000;
  CHECK(umesh_simplify(fandisk, &po, &direct) == UMESH_OK);
  CHECK(umesh_mesh_num_triangles(level) == umesh_mesh_num_triangles(direct));
  CHECK(umesh_mesh_num_vertices(level) == umesh_mesh_num_vertices(direct));
  int same = 1;
  for (int i = 0; i < 3 * umesh_mesh_num_triangles(level) && same; ++i)
    same = umesh_mesh_triangles(level)[i] == umesh_mesh_triangles(direct)[i];
  for (int i = 0; i < 3 * umesh_mesh_num_vertices(level) && same; ++i)
    same = umesh_mesh_coords(level)[i] == umesh_mesh_coords(direct)[i];
  CHECK(same);
  umesh_mesh *halves = NULL;
  po.single_queue = 0;
  CHECK(umesh_simplify(fandisk, &po, &halves) == UMESH_OK);
  CHECK(umesh_mesh_num_triangles(halves) == umesh_mesh_num_triangles(direct));
  umesh_mesh_free(halves);
  umesh_mesh_free(level);
  CHECK_ERR(umesh_progressive_extract(prog, -1, &level), UMESH_ERR_INVALID_ARGUMENT, "num_triangles");
  CHECK(level == NULL);
  umesh_mesh_free(direct);
  umesh_progressive_free(prog);
  umesh_progressive_free(NULL);

  /* Optimisation of the result: swaps and tangential smoothing keep the counts. */
  umesh_optimize_options oo = umesh_optimize_options_default();
  oo.smoothing = UMESH_SMOOTH_TANGENTIAL;
  oo.smoothing_iterations = 3;
  oo.feature_angle_deg = 40;
  int64_t swaps = -1;
  CHECK(umesh_optimize(out, &oo, &swaps) == UMESH_OK);
  CHECK(swaps >= 0 && umesh_mesh_num_triangles(out) == b.num_triangles);
  CHECK(umesh_mesh_triangle_origin(out) == NULL || swaps == 0);
  oo.swap = UMESH_SWAP_DELAUNAY;
  CHECK_ERR(umesh_optimize(out, &oo, NULL), UMESH_ERR_INVALID_ARGUMENT, "planar");
  oo.swap = 42;
  CHECK_ERR(umesh_optimize(out, &oo, NULL), UMESH_ERR_INVALID_ARGUMENT, "swap");
  oo = umesh_optimize_options_default();
  oo.feature_angle_deg = NAN; /* swaps alone read it too */
  CHECK_ERR(umesh_optimize(out, &oo, NULL), UMESH_ERR_INVALID_ARGUMENT, "feature_angle_deg");
  oo.feature_angle_deg = 181;
  CHECK_ERR(umesh_optimize(out, &oo, NULL), UMESH_ERR_INVALID_ARGUMENT, "feature_angle_deg");
  oo = umesh_optimize_options_default();
  oo.smoothing = UMESH_SMOOTH_TAUBIN; /* and no rounds: nothing would run */
  CHECK_ERR(umesh_optimize(out, &oo, NULL), UMESH_ERR_INVALID_ARGUMENT, "smoothing_iterations is 0");
  oo = umesh_optimize_options_default();
  oo.smoothing_iterations = -2;
  CHECK_ERR(umesh_optimize(out, &oo, NULL), UMESH_ERR_INVALID_ARGUMENT, "smoothing_iterations");
  CHECK_ERR(umesh_optimize(NULL, NULL, NULL), UMESH_ERR_INVALID_ARGUMENT, "mesh");
  umesh_mesh_free(out);

  /* Remeshing towards one edge length keeps the topology. */
  umesh_mesh *even = NULL;
  CHECK(umesh_remesh(fandisk, 0.2, 3, &even) == UMESH_OK);
  umesh_topology e;
  CHECK(umesh_mesh_topology(even, &e) == UMESH_OK);
  CHECK(e.genus == a.genus && e.is_manifold == 1 && e.num_triangles > 1000);
  umesh_mesh_free(even);
  CHECK_ERR(umesh_remesh(fandisk, 0, 3, &even), UMESH_ERR_INVALID_ARGUMENT, "target_edge_length");
  CHECK_ERR(umesh_remesh(fandisk, 0.2, -1, &even), UMESH_ERR_INVALID_ARGUMENT, "iterations");
  CHECK_ERR(umesh_remesh(fandisk, 0.2, 0, &even), UMESH_ERR_INVALID_ARGUMENT, "iterations is 0");
  CHECK(even == NULL);

  /* A non-manifold mesh where a manifold is required. */
  snprintf(path, sizeof path, "%s/meshes/beetle.obj", argv[1]);
  umesh_mesh *beetle = NULL;
  CHECK(umesh_mesh_read(path, &beetle) == UMESH_OK);
  CHECK_ERR(umesh_optimize(beetle, NULL, NULL), UMESH_ERR_TOPOLOGY, "edge");
  umesh_mesh *r = NULL;
  CHECK_ERR(umesh_remesh(beetle, 0.1, 1, &r), UMESH_ERR_TOPOLOGY, "edge");
  umesh_mesh_free(beetle);

  /* A constrained triangulation keeps its segments through Delaunay swaps and smoothing. */
  const double pts[] = {0, 0, 3, 0, 3, 1, 0, 1, 0.5, 0.2, 2.5, 0.8};
  const int32_t segs[] = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5};
  umesh_pslg in = {0};
  in.points = pts;
  in.num_points = 6;
  in.segments = segs;
  in.num_segments = 5;
  umesh_triangulate_options to = umesh_triangulate_options_default();
  to.min_angle_deg = 20;
  to.max_area = 0.01;
  umesh_mesh *cdt = NULL;
  CHECK(umesh_triangulate(&in, &to, &cdt) == UMESH_OK);
  oo = umesh_optimize_options_default();
  oo.swap = UMESH_SWAP_VALENCE;
  oo.smoothing = UMESH_SMOOTH_LAPLACIAN;
  oo.smoothing_iterations = 4;
  CHECK(umesh_optimize(cdt, &oo, NULL) == UMESH_OK);
  oo.swap = UMESH_SWAP_DELAUNAY;
  oo.smoothing = UMESH_SMOOTH_NONE;
  CHECK(umesh_optimize(cdt, &oo, NULL) == UMESH_OK);
  const int32_t *ce = umesh_mesh_constrained_edges(cdt);
  int kept = 1;
  for (int i = 0; i < umesh_mesh_num_constrained_edges(cdt); ++i) kept = kept && has_edge(cdt, ce[2 * i], ce[2 * i + 1]);
  CHECK(kept);
  int32_t violations = -1;
  CHECK(umesh_check_delaunay(cdt, &violations) == UMESH_OK);
  umesh_mesh_free(cdt);
  umesh_mesh_free(fandisk);
  printf("%d checks, %d failures\n", checks, failures);
  return failures != 0;
}
