// The header compiles as C++17 with every warning an error, and its functions link with C
// linkage.
#include <umesh.h>

#include <cstdio>
#include <type_traits>

static_assert(std::is_standard_layout_v<umesh_topology>, "plain C struct");
static_assert(sizeof(umesh_topology) == 15 * sizeof(int32_t), "fifteen int32_t fields");

int main() {
  umesh_mesh *m = nullptr;
  const double xy[] = {0, 0, 1, 0, 0, 1};
  const int32_t tri[] = {0, 1, 2};
  if (umesh_mesh_new(2, xy, 3, tri, 1, &m) != UMESH_OK) return 1;
  const int n = umesh_mesh_num_triangles(m);
  umesh_mesh_free(m);
  std::printf("C++17: %d triangle\n", n);
  return n == 1 ? 0 : 1;
}
