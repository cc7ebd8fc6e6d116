/* The smallest real use: build a mesh, ask its topology, handle an error. */
#include <umesh.h>

#include <stdio.h>
#include <string.h>

int main(void) {
  const double xy[] = {0, 0, 1, 0, 1, 1, 0, 1};
  const int32_t tri[] = {0, 1, 2, 0, 2, 3};
  umesh_mesh *m = NULL;
  umesh_topology t;
  if (umesh_mesh_new(2, xy, 4, tri, 2, &m) != UMESH_OK) {
    fprintf(stderr, "umesh_mesh_new: %s\n", umesh_last_error_message());
    return 1;
  }
  if (umesh_mesh_topology(m, &t) != UMESH_OK || t.num_edges != 5 || t.euler_characteristic != 1) {
    fprintf(stderr, "unexpected topology\n");
    return 1;
  }
  umesh_mesh_free(m);
  if (umesh_mesh_read("/nonexistent/mesh.obj", &m) != UMESH_ERR_IO || m != NULL ||
      strstr(umesh_last_error_message(), "/nonexistent/mesh.obj") == NULL) {
    fprintf(stderr, "expected an I/O error\n");
    return 1;
  }
  printf("consumer OK: umesh %s, %d edges, euler %d\n", umesh_version_string(), t.num_edges,
         t.euler_characteristic);
  return 0;
}
