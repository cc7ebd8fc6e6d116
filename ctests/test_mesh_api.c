/* The mesh handle API from C: every function, every bad input, and the error contract
 * (status, message naming the culprit, outputs untouched or NULL, inputs unchanged). */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static umesh_mesh *const SENTINEL = (umesh_mesh *)16;

static const double square_xy[] = {0, 0, 1, 0, 1, 1, 0, 1};
static const int32_t square_tris[] = {0, 1, 2, 0, 2, 3};

static void test_version(void) {
  char expect[64];
  int32_t major = -1, minor = -1, patch = -1;
  snprintf(expect, sizeof expect, "%d.%d.%d", UMESH_VERSION_MAJOR, UMESH_VERSION_MINOR,
           UMESH_VERSION_PATCH);
  CHECK(strcmp(umesh_version_string(), expect) == 0);
  umesh_version(&major, &minor, &patch);
  CHECK(major == UMESH_VERSION_MAJOR && minor == UMESH_VERSION_MINOR &&
        patch == UMESH_VERSION_PATCH);
  umesh_version(NULL, NULL, NULL);
}

static void test_create_and_views(void) {
  umesh_mesh *m = NULL;
  const double *xy;
  const int32_t *t;
  int i;
  CHECK(umesh_mesh_new(2, square_xy, 4, square_tris, 2, &m) == UMESH_OK);
  CHECK(m != NULL);
  CHECK(strcmp(umesh_last_error_message(), "") == 0);
  CHECK(umesh_mesh_dim(m) == 2);
  CHECK(umesh_mesh_num_vertices(m) == 4);
  CHECK(umesh_mesh_num_triangles(m) == 2);
  xy = umesh_mesh_coords(m);
  t = umesh_mesh_triangles(m);
  CHECK(xy != NULL && t != NULL);
  for (i = 0; i < 8; ++i) CHECK(xy[i] == square_xy[i]);
  for (i = 0; i < 6; ++i) CHECK(t[i] == square_tris[i]);
  umesh_mesh_free(m);

  /* An empty mesh is valid; its views are NULL. */
  m = SENTINEL;
  CHECK(umesh_mesh_new(3, NULL, 0, NULL, 0, &m) == UMESH_OK);
  CHECK(m != NULL && m != SENTINEL);
  CHECK(umesh_mesh_num_vertices(m) == 0 && umesh_mesh_coords(m) == NULL);
  CHECK(umesh_mesh_triangles(m) == NULL);
  umesh_mesh_free(m);

  /* Unreferenced vertices are allowed. */
  {
    const double xyz[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5};
    const int32_t tri[] = {0, 1, 2};
    CHECK(umesh_mesh_new(3, xyz, 4, tri, 1, &m) == UMESH_OK);
    CHECK(umesh_mesh_dim(m) == 3 && umesh_mesh_num_vertices(m) == 4);
    umesh_mesh_free(m);
  }

  /* NULL handles: getters return 0/NULL, free is a no-op. */
  umesh_mesh_free(NULL);
  CHECK(umesh_mesh_dim(NULL) == 0);
  CHECK(umesh_mesh_num_vertices(NULL) == 0);
  CHECK(umesh_mesh_num_triangles(NULL) == 0);
  CHECK(umesh_mesh_coords(NULL) == NULL);
  CHECK(umesh_mesh_triangles(NULL) == NULL);
}

static void test_copies(void) {
  umesh_mesh *m = NULL;
  double buf[16];
  int32_t ibuf[16];
  int64_t needed = -1;
  int i;
  CHECK(umesh_mesh_new(2, square_xy, 4, square_tris, 2, &m) == UMESH_OK);

  /* Size query. */
  CHECK(umesh_mesh_copy_coords(m, NULL, 0, &needed) == UMESH_OK && needed == 8);
  needed = -1;
  CHECK(umesh_mesh_copy_triangles(m, NULL, 0, &needed) == UMESH_OK && needed == 6);

  /* Too small: the size is reported and the buffer is untouched. */
  for (i = 0; i < 16; ++i) buf[i] = -7.0;
  needed = -1;
  CHECK_ERR(umesh_mesh_copy_coords(m, buf, 7, &needed), UMESH_ERR_BUFFER_TOO_SMALL, "8");
  CHECK(needed == 8);
  for (i = 0; i < 16; ++i) CHECK(buf[i] == -7.0);
  for (i = 0; i < 16; ++i) ibuf[i] = -7;
  CHECK_ERR(umesh_mesh_copy_triangles(m, ibuf, 5, NULL), UMESH_ERR_BUFFER_TOO_SMALL, "6");
  for (i = 0; i < 16; ++i) CHECK(ibuf[i] == -7);

  /* Large enough: exact copies, nothing written past the end. */
  CHECK(umesh_mesh_copy_coords(m, buf, 16, &needed) == UMESH_OK && needed == 8);
  for (i = 0; i < 8; ++i) CHECK(buf[i] == square_xy[i]);
  CHECK(buf[8] == -7.0);
  CHECK(umesh_mesh_copy_triangles(m, ibuf, 6, NULL) == UMESH_OK);
  for (i = 0; i < 6; ++i) CHECK(ibuf[i] == square_tris[i]);
  CHECK(ibuf[6] == -7);

  /* Bad arguments. */
  CHECK_ERR(umesh_mesh_copy_coords(m, buf, -1, NULL), UMESH_ERR_INVALID_ARGUMENT, "capacity");
  CHECK_ERR(umesh_mesh_copy_coords(m, NULL, 5, NULL), UMESH_ERR_INVALID_ARGUMENT, "buffer");
  CHECK_ERR(umesh_mesh_copy_coords(NULL, buf, 16, NULL), UMESH_ERR_INVALID_ARGUMENT, "mesh");
  CHECK_ERR(umesh_mesh_copy_triangles(NULL, ibuf, 16, NULL), UMESH_ERR_INVALID_ARGUMENT, "mesh");
  umesh_mesh_free(m);
}

static void test_bad_new(void) {
  umesh_mesh *m;
  double xy[8];
  int32_t tri[6];
  memcpy(xy, square_xy, sizeof xy);
  memcpy(tri, square_tris, sizeof tri);

  CHECK_ERR(umesh_mesh_new(2, xy, 4, tri, 2, NULL), UMESH_ERR_INVALID_ARGUMENT, "out");

#define BAD_NEW(dim, c, nv, t, nt, status, needle)                 \
  do {                                                             \
    m = SENTINEL;                                                  \
    CHECK_ERR(umesh_mesh_new(dim, c, nv, t, nt, &m), status, needle); \
    CHECK(m == NULL);                                              \
  } while (0)

  BAD_NEW(2, NULL, 4, tri, 2, UMESH_ERR_INVALID_ARGUMENT, "coords");
  BAD_NEW(2, xy, 4, NULL, 2, UMESH_ERR_INVALID_ARGUMENT, "triangles");
  BAD_NEW(2, xy, -1, tri, 2, UMESH_ERR_INVALID_ARGUMENT, "num_vertices");
  BAD_NEW(2, xy, 4, tri, -3, UMESH_ERR_INVALID_ARGUMENT, "num_triangles");
  BAD_NEW(4, xy, 2, tri, 0, UMESH_ERR_INVALID_ARGUMENT, "dim");
  BAD_NEW(1, xy, 4, tri, 0, UMESH_ERR_INVALID_ARGUMENT, "dim");
  BAD_NEW(0, xy, 4, tri, 0, UMESH_ERR_INVALID_ARGUMENT, "dim");

  xy[5] = NAN;
  BAD_NEW(2, xy, 4, tri, 2, UMESH_ERR_INVALID_INPUT, "vertex 2");
  xy[5] = INFINITY;
  BAD_NEW(2, xy, 4, tri, 2, UMESH_ERR_INVALID_INPUT, "vertex 2");
  xy[5] = 1.0;
  xy[6] = -INFINITY;
  BAD_NEW(2, xy, 4, tri, 2, UMESH_ERR_INVALID_INPUT, "vertex 3");
  xy[6] = 0.0;

  tri[4] = 4;
  BAD_NEW(2, xy, 4, tri, 2, UMESH_ERR_INVALID_INPUT, "triangle 1");
  CHECK(strstr(umesh_last_error_message(), "4") != NULL);
  tri[4] = -1;
  BAD_NEW(2, xy, 4, tri, 2, UMESH_ERR_INVALID_INPUT, "negative");
  CHECK(strstr(umesh_last_error_message(), "triangle 1") != NULL);
  tri[4] = 0;
  BAD_NEW(2, xy, 4, tri, 2, UMESH_ERR_INVALID_INPUT, "triangle 1 repeats");

  /* The inputs are unchanged by the failures. */
  tri[4] = 2;
  CHECK(memcmp(xy, square_xy, sizeof xy) == 0 && memcmp(tri, square_tris, sizeof tri) == 0);

  /* A success clears the message. */
  CHECK(umesh_mesh_new(2, xy, 4, tri, 2, &m) == UMESH_OK);
  CHECK(strcmp(umesh_last_error_message(), "") == 0);
  umesh_mesh_free(m);
  /* Getters leave the message as it is. */
  CHECK_ERR(umesh_mesh_new(2, NULL, 4, tri, 2, &m), UMESH_ERR_INVALID_ARGUMENT, "coords");
  (void)umesh_mesh_num_vertices(NULL);
  CHECK(strstr(umesh_last_error_message(), "coords") != NULL);
#undef BAD_NEW
}

static void write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "wb");
  if (!f) {
    fprintf(stderr, "cannot create %s\n", path);
    exit(2);
  }
  fputs(text, f);
  fclose(f);
}

static void test_files(const char *dir) {
  char path[1024], path2[1024];
  umesh_mesh *m = NULL, *back = NULL;
  const char *fmt[] = {"off", "obj"};
  int k, i;

  CHECK(umesh_mesh_new(2, square_xy, 4, square_tris, 2, &m) == UMESH_OK);
  for (k = 0; k < 2; ++k) {
    snprintf(path, sizeof path, "%s/square.%s", dir, fmt[k]);
    CHECK(umesh_mesh_write(m, path) == UMESH_OK);
    back = SENTINEL;
    CHECK(umesh_mesh_read(path, &back) == UMESH_OK);
    CHECK(back != NULL && back != SENTINEL);
    CHECK(umesh_mesh_num_vertices(back) == 4 && umesh_mesh_num_triangles(back) == 2);
    CHECK(umesh_mesh_dim(back) == 3); /* 2D meshes are written with z = 0 */
    for (i = 0; i < 4; ++i) {
      CHECK(umesh_mesh_coords(back)[3 * i] == square_xy[2 * i]);
      CHECK(umesh_mesh_coords(back)[3 * i + 1] == square_xy[2 * i + 1]);
      CHECK(umesh_mesh_coords(back)[3 * i + 2] == 0.0);
    }
    for (i = 0; i < 6; ++i) CHECK(umesh_mesh_triangles(back)[i] == square_tris[i]);
    umesh_mesh_free(back);
  }

  /* A quad in OFF and in OBJ: split into two counter-clockwise triangles. */
  snprintf(path, sizeof path, "%s/quad.off", dir);
  write_file(path, "OFF\r\n# comment\r\n4 1 0\r\n0 0 0\r\n2 0 0\r\n2 1 0\r\n0 1 0\r\n4 0 1 2 3\r\n");
  CHECK(umesh_mesh_read(path, &back) == UMESH_OK);
  CHECK(umesh_mesh_num_triangles(back) == 2);
  umesh_mesh_free(back);

  /* Bad arguments and files. */
  back = SENTINEL;
  CHECK_ERR(umesh_mesh_read(NULL, &back), UMESH_ERR_INVALID_ARGUMENT, "path");
  CHECK(back == NULL);
  CHECK_ERR(umesh_mesh_read(path, NULL), UMESH_ERR_INVALID_ARGUMENT, "out");
  snprintf(path, sizeof path, "%s/does-not-exist.obj", dir);
  back = SENTINEL;
  CHECK_ERR(umesh_mesh_read(path, &back), UMESH_ERR_IO, "does-not-exist.obj");
  CHECK(back == NULL);
  snprintf(path, sizeof path, "%s/mesh.xyz", dir);
  write_file(path, "v 0 0 0\n");
  CHECK_ERR(umesh_mesh_read(path, &back), UMESH_ERR_INVALID_ARGUMENT, "xyz");

  snprintf(path, sizeof path, "%s/bad.obj", dir);
  write_file(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  back = SENTINEL;
  CHECK_ERR(umesh_mesh_read(path, &back), UMESH_ERR_PARSE, "line 4");
  CHECK(back == NULL);
  write_file(path, "v 0 0 0\nv 1 0 zero\n");
  CHECK_ERR(umesh_mesh_read(path, &back), UMESH_ERR_PARSE, "line 2");
  snprintf(path, sizeof path, "%s/truncated.off", dir);
  write_file(path, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1");
  CHECK_ERR(umesh_mesh_read(path, &back), UMESH_ERR_PARSE, "line 6");
  write_file(path, "OFF\n3 1 0\n0 0 0\n1 0 0\n");
  CHECK_ERR(umesh_mesh_read(path, &back), UMESH_ERR_PARSE, "2 of 3 vertices");

  CHECK_ERR(umesh_mesh_write(NULL, path), UMESH_ERR_INVALID_ARGUMENT, "mesh");
  CHECK_ERR(umesh_mesh_write(m, NULL), UMESH_ERR_INVALID_ARGUMENT, "path");
  snprintf(path2, sizeof path2, "%s/no/such/dir/x.off", dir);
  CHECK_ERR(umesh_mesh_write(m, path2), UMESH_ERR_IO, "x.off");
  snprintf(path2, sizeof path2, "%s/x.unknown", dir);
  CHECK_ERR(umesh_mesh_write(m, path2), UMESH_ERR_INVALID_ARGUMENT, "unknown");
  umesh_mesh_free(m);
}

static void test_topology(void) {
  umesh_mesh *m = NULL;
  umesh_topology t, untouched;
  /* A closed octahedron. */
  const double xyz[] = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  const int32_t tri[] = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  CHECK(umesh_mesh_new(3, xyz, 6, tri, 8, &m) == UMESH_OK);
  CHECK(umesh_mesh_topology(m, &t) == UMESH_OK);
  CHECK(t.num_vertices == 6 && t.num_isolated_vertices == 0);
  CHECK(t.num_edges == 12 && t.num_triangles == 8);
  CHECK(t.num_boundary_edges == 0 && t.num_boundary_loops == 0);
  CHECK(t.num_nonmanifold_edges == 0 && t.num_nonmanifold_vertices == 0);
  CHECK(t.num_components == 1 && t.euler_characteristic == 2 && t.genus == 0);
  CHECK(t.is_manifold == 1 && t.is_orientable == 1 && t.is_consistently_oriented == 1);
  CHECK(t.is_closed == 1);
  umesh_mesh_free(m);

  /* The square: a disc. */
  CHECK(umesh_mesh_new(2, square_xy, 4, square_tris, 2, &m) == UMESH_OK);
  CHECK(umesh_mesh_topology(m, &t) == UMESH_OK);
  CHECK(t.num_edges == 5 && t.num_boundary_edges == 4 && t.num_boundary_loops == 1);
  CHECK(t.euler_characteristic == 1 && t.genus == 0 && t.is_closed == 0);

  memset(&untouched, 0x5a, sizeof untouched);
  t = untouched;
  CHECK_ERR(umesh_mesh_topology(NULL, &t), UMESH_ERR_INVALID_ARGUMENT, "mesh");
  CHECK(memcmp(&t, &untouched, sizeof t) == 0);
  CHECK_ERR(umesh_mesh_topology(m, NULL), UMESH_ERR_INVALID_ARGUMENT, "out");
  umesh_mesh_free(m);
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : ".";
  /* Before any call the message is "" (never NULL). */
  CHECK(umesh_last_error_message() != NULL && strcmp(umesh_last_error_message(), "") == 0);
  test_version();
  test_create_and_views();
  test_copies();
  test_bad_new();
  test_files(dir);
  test_topology();
  printf("%d checks, %d failed\n", checks, failures);
  return failures == 0 ? 0 : 1;
}
