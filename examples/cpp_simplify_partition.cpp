// Read a surface, simplify it to a tenth, partition it for 8 ranks and print what a solver
// would want to know: sizes, the simplification error, the cut and the exchange rounds.
//   cpp_simplify_partition MESH.obj
#include <umesh.hpp>

#include <cstdio>

int main(int argc, char **argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: cpp_simplify_partition MESH\n");
    return 2;
  }
  try {
    umesh::Mesh input = umesh::read(argv[1]);
    umesh_simplify_options so = umesh_simplify_options_default();
    so.target_ratio = 0.1;
    so.feature_angle_deg = 40;
    umesh::Mesh coarse = umesh::simplify(input, so);
    std::vector<int32_t> part = umesh::partition(coarse, 8);
    umesh::Graph dual(coarse, UMESH_GRAPH_DUAL);
    umesh_partition_metrics m = umesh::partition_metrics(dual.view(), 8, part);
    umesh::Schedule rounds(dual.view(), 8, part);
    std::printf("%d -> %d triangles (error %.2e of the diagonal); 8 parts: cut %lld, imbalance %.1f%%, %d rounds\n",
                input.num_triangles(), coarse.num_triangles(), umesh_mesh_simplification_error(coarse.get()),
                static_cast<long long>(m.edge_cut), 100 * m.imbalance, rounds.num_rounds());
    umesh_topology a = input.topology(), b = coarse.topology();
    return a.genus == b.genus && a.num_boundary_loops == b.num_boundary_loops && m.num_empty_parts == 0 ? 0 : 1;
  } catch (const umesh::Error &e) {
    std::fprintf(stderr, "umesh error %d: %s\n", static_cast<int>(e.status()), e.what());
    return 1;
  }
}
