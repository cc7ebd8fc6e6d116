/* Mesh a plate with a hole at 30 degrees, renumber it by reverse Cuthill-McKee, and print the
 * bandwidth of its vertex graph before and after, then write it as a VTK file for ParaView
 * (any format by extension: .vtk, .vtu, .msh, ...; the boundary segments go with their
 * markers) and read it back to check (examples/fortran_plate_rcm.f90 does the same in
 * Fortran).
 *   c_plate_rcm [OUT.vtk] */
#include <umesh.h>

#include <stdio.h>

static int32_t bandwidth(const umesh_mesh *m) {
  umesh_graph *g = NULL;
  umesh_csr csr;
  int32_t band = -1;
  if (umesh_mesh_graph(m, UMESH_GRAPH_VERTEX, &g) == UMESH_OK && umesh_graph_view(g, &csr) == UMESH_OK)
    umesh_graph_bandwidth(&csr, NULL, &band);
  umesh_graph_free(g);
  return band;
}

int main(int argc, char **argv) {
  const double points[] = {0, 0, 4, 0, 4, 2, 0, 2, 1.5, 0.5, 2.5, 0.5, 2.5, 1.5, 1.5, 1.5};
  const int32_t segments[] = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4};
  const double hole[] = {2, 1};
  umesh_pslg in = {0};
  in.points = points;
  in.num_points = 8;
  in.segments = segments;
  in.num_segments = 8;
  in.holes = hole;
  in.num_holes = 1;
  umesh_triangulate_options o = umesh_triangulate_options_default();
  o.min_angle_deg = 30;
  o.max_area = 0.002;
  umesh_mesh *m = NULL;
  if (umesh_triangulate(&in, &o, &m) != UMESH_OK) {
    fprintf(stderr, "umesh_triangulate: %s\n", umesh_last_error_message());
    return 1;
  }
  int32_t before = bandwidth(m);
  if (umesh_reorder(m, UMESH_ORDERING_REVERSE_CUTHILL_MCKEE, NULL) != UMESH_OK) return 2;
  int32_t after = bandwidth(m);
  printf("vertices %d triangles %d bandwidth %d -> %d\n", umesh_mesh_num_vertices(m),
         umesh_mesh_num_triangles(m), before, after);
  if (argc > 1) {
    if (umesh_mesh_write(m, argv[1]) != UMESH_OK) {
      fprintf(stderr, "umesh_mesh_write: %s\n", umesh_last_error_message());
      return 3;
    }
    umesh_mesh *back = NULL;
    if (umesh_mesh_read(argv[1], &back) != UMESH_OK) {
      fprintf(stderr, "umesh_mesh_read: %s\n", umesh_last_error_message());
      return 3;
    }
    const int same = umesh_mesh_num_vertices(back) == umesh_mesh_num_vertices(m) &&
                     umesh_mesh_num_triangles(back) == umesh_mesh_num_triangles(m) &&
                     umesh_mesh_num_marked_edges(back) > 0;
    umesh_mesh_free(back);
    if (!same) {
      fprintf(stderr, "%s does not read back as written\n", argv[1]);
      return 3;
    }
  }
  umesh_mesh_free(m);
  return after < before ? 0 : 4;
}
