// Triangulates a square, partitions it in two and checks the version matches the package's.
#include <umesh.hpp>

#include <cstdio>

int main() {
  umesh::Mesh m = umesh::delaunay({0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5, 0.2, 0.8});
  std::vector<int32_t> part = umesh::partition(m, 2);
  bool both = false;
  for (int32_t p : part) both = both || p == 1;
  std::printf("umesh %s: %d triangles in 2 parts\n", umesh::version().c_str(), m.num_triangles());
  return both && umesh::version() == UMESH_CONSUMER_VERSION ? 0 : 1;
}
