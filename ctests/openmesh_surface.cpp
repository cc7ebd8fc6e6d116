// Cross-checks umesh's surface I/O and half-edge connectivity against OpenMesh on every shared
// mesh that OpenMesh takes as it is (manifold ones; at non-manifold vertices OpenMesh's
// reader duplicates vertices, so its numbering is no longer the file's):
//   - OpenMesh reads umesh's OFF, OBJ, STL and PLY output and gets umesh's own counts;
//   - umesh reads OpenMesh's OFF, OBJ, STL and PLY output and gets OpenMesh's counts;
//   - the one-rings of 100 random vertices equal OpenMesh's counter-clockwise vertex-vertex
//     circulation as sets and in cyclic order (up to rotation);
//   - boundary loops equal OpenMesh's boundary half-edge walk (as cyclic sequences; OpenMesh
//     walks the face-less half-edges, so in the opposite direction).
#include <umesh.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;
namespace fs = std::filesystem;

namespace {

int failures = 0;

void check(bool ok, const std::string &what) {
  if (!ok) {
    ++failures;
    std::fprintf(stderr, "FAILED: %s\n", what.c_str());
  }
}

long referenced_vertices(const OMesh &m) {
  long n = 0;
  for (auto v : m.vertices())
    if (!m.is_isolated(v)) ++n;
  return n;
}

// True when b is a rotation of a.
bool same_cycle(const std::vector<int> &a, const std::vector<int> &b) {
  if (a.size() != b.size()) return false;
  if (a.empty()) return true;
  for (size_t s = 0; s < b.size(); ++s) {
    bool ok = true;
    for (size_t i = 0; i < a.size() && ok; ++i) ok = a[i] == b[(s + i) % b.size()];
    if (ok) return true;
  }
  return false;
}

std::vector<int> reversed(std::vector<int> v) {
  std::reverse(v.begin(), v.end());
  return v;
}

// A boundary loop as umesh lists it, for comparison: its vertices in cyclic order.
using Loop = std::vector<int>;

}  // namespace

int main(int argc, char **argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s MESH_DIR SCRATCH_DIR\n", argv[0]);
    return 2;
  }
  const fs::path dir = argv[1], scratch = argv[2];
  fs::create_directories(scratch);
  const char *names[] = {"cheburashka.obj", "fandisk.obj", "rocker-arm.obj",
                         "spot.obj",        "stanford-bunny.obj", "suzanne.obj"};
  const char *exts[] = {"off", "obj", "stl", "ply"};
  for (const char *name : names) {
    const fs::path path = dir / name;
    umesh_mesh *m = nullptr;
    if (umesh_mesh_read(path.c_str(), &m) != UMESH_OK) {
      check(false, std::string(name) + ": umesh read: " + umesh_last_error_message());
      continue;
    }
    const int nv = umesh_mesh_num_vertices(m), nt = umesh_mesh_num_triangles(m);
    std::printf("%s: %d vertices, %d triangles\n", name, nv, nt);
    // STL keeps positions only: where the file has distinct vertices at one position, welding
    // joins sheets there and OpenMesh then duplicates vertices its own way. Such meshes skip the
    // STL count comparison.
    bool stl_comparable = true;
    {
      umesh_mesh *w = nullptr;
      umesh_mesh_read(path.c_str(), &w);
      umesh_weld_report r{};
      check(umesh_mesh_weld(w, 0.0, 1, &r) == UMESH_OK, "weld");
      stl_comparable = r.merged_vertices == 0;
      umesh_mesh_free(w);
      if (!stl_comparable)
        std::printf("  (%lld vertices share a position with another: STL counts not compared)\n",
                    static_cast<long long>(r.merged_vertices));
    }

    // umesh writes, OpenMesh reads; and the other way round.
    for (const char *ext : exts) {
      if (std::string(ext) == "stl" && !stl_comparable) continue;
      const fs::path out = scratch / (std::string("u-") + name + "." + ext);
      check(umesh_mesh_write(m, out.c_str()) == UMESH_OK, out.string() + ": umesh write");
      umesh_mesh *back = nullptr;
      check(umesh_mesh_read(out.c_str(), &back) == UMESH_OK, out.string() + ": umesh read back");
      OMesh om;
      const bool read = OpenMesh::IO::read_mesh(om, out.string());
      check(read, out.string() + ": OpenMesh cannot read it");
      if (read && back) {
        const long uv = std::string(ext) == "stl" ? umesh_mesh_num_vertices(back)
                                                  : static_cast<long>(umesh_mesh_num_vertices(back));
        const long ov = std::string(ext) == "stl" ? referenced_vertices(om) : static_cast<long>(om.n_vertices());
        std::printf("  %-4s umesh -> OpenMesh: vertices %ld / %ld, faces %d / %zu\n", ext, uv, ov,
                    umesh_mesh_num_triangles(back), om.n_faces());
        check(uv == ov, out.string() + ": vertex counts differ");
        check(static_cast<long>(om.n_faces()) == umesh_mesh_num_triangles(back), out.string() + ": face counts differ");
      }
      umesh_mesh_free(back);

      OMesh src;
      check(OpenMesh::IO::read_mesh(src, path.string()), path.string() + ": OpenMesh read");
      const fs::path oout = scratch / (std::string("o-") + name + "." + ext);
      OpenMesh::IO::Options wopt;
      if (std::string(ext) == "stl" || std::string(ext) == "ply") wopt += OpenMesh::IO::Options::Binary;
      check(OpenMesh::IO::write_mesh(src, oout.string(), wopt), oout.string() + ": OpenMesh write");
      umesh_mesh *u = nullptr;
      if (umesh_mesh_read(oout.c_str(), &u) != UMESH_OK) {
        check(false, oout.string() + ": umesh cannot read OpenMesh's file: " + umesh_last_error_message());
        continue;
      }
      const long want_v = std::string(ext) == "stl" ? referenced_vertices(src) : static_cast<long>(src.n_vertices());
      std::printf("  %-4s OpenMesh -> umesh: vertices %d / %ld, faces %d / %zu\n", ext, umesh_mesh_num_vertices(u),
                  want_v, umesh_mesh_num_triangles(u), src.n_faces());
      check(umesh_mesh_num_vertices(u) == want_v, oout.string() + ": vertex counts differ");
      check(umesh_mesh_num_triangles(u) == static_cast<long>(src.n_faces()), oout.string() + ": face counts differ");
      umesh_mesh_free(u);
    }

    // One-rings against OpenMesh's circulator, on umesh's own triangles (OpenMesh splits the
    // file's quads its own way) read from umesh's OFF, so both number vertices alike.
    OMesh om;
    check(OpenMesh::IO::read_mesh(om, (scratch / (std::string("u-") + name + ".off")).string()), "OpenMesh read");
    check(static_cast<int>(om.n_vertices()) == nv, std::string(name) + ": OpenMesh renumbered the vertices");
    umesh_connectivity *c = nullptr;
    if (umesh_mesh_connectivity(m, &c) != UMESH_OK) {
      check(false, std::string(name) + ": connectivity: " + umesh_last_error_message());
      umesh_mesh_free(m);
      continue;
    }
    unsigned long long seed = 12345;
    int compared = 0;
    std::vector<int> ring(512), tris(512);
    for (int k = 0; k < 100; ++k) {
      seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
      const int v = static_cast<int>((seed >> 33) % static_cast<unsigned long long>(nv));
      int n = 0, boundary = 0;
      if (umesh_connectivity_vertex_ring(c, v, ring.data(), tris.data(), 512, &n, &boundary) != UMESH_OK) {
        check(false, std::string(name) + ": ring of " + std::to_string(v) + ": " + umesh_last_error_message());
        continue;
      }
      std::vector<int> mine(ring.begin(), ring.begin() + n + boundary);
      std::vector<int> theirs;
      for (auto w : om.vv_ccw_range(OMesh::VertexHandle(v))) theirs.push_back(w.idx());
      if (n == 0) {
        check(om.is_isolated(OMesh::VertexHandle(v)), std::string(name) + ": isolated vertex " + std::to_string(v));
        continue;
      }
      std::set<int> a(mine.begin(), mine.end()), b(theirs.begin(), theirs.end());
      check(a == b, std::string(name) + ": ring of vertex " + std::to_string(v) + " differs as a set");
      check(same_cycle(mine, theirs), std::string(name) + ": ring of vertex " + std::to_string(v) +
                                          " is not OpenMesh's cyclic order");
      ++compared;
    }
    std::printf("  one-rings: %d vertices compared\n", compared);

    // Boundary loops.
    umesh_lists *loops = nullptr;
    check(umesh_connectivity_boundary_loops(c, &loops) == UMESH_OK, "boundary loops");
    std::vector<Loop> mine;
    const int nl = umesh_lists_count(loops);
    const int32_t *off = umesh_lists_offsets(loops), *items = umesh_lists_items(loops);
    for (int l = 0; l < nl; ++l) mine.emplace_back(items + off[l], items + off[l + 1]);
    umesh_lists_free(loops);
    std::vector<Loop> theirs;
    std::vector<char> seen(om.n_halfedges(), 0);
    for (auto h : om.halfedges()) {
      if (!om.is_boundary(h) || seen[h.idx()]) continue;
      Loop lp;
      auto g = h;
      do {
        seen[g.idx()] = 1;
        lp.push_back(om.from_vertex_handle(g).idx());
        g = om.next_halfedge_handle(g);
      } while (g != h);
      theirs.push_back(lp);
    }
    check(mine.size() == theirs.size(), std::string(name) + ": boundary loop counts differ");
    int matched = 0;
    for (auto &lp : mine) {
      // OpenMesh walks the other side: its loop from_vertex sequence is ours reversed and
      // shifted by one, which is a rotation of the reversal.
      bool found = false;
      for (auto &o : theirs) found = found || same_cycle(reversed(lp), o);
      check(found, std::string(name) + ": a boundary loop of " + std::to_string(lp.size()) +
                       " vertices has no OpenMesh equal");
      matched += found;
    }
    std::printf("  boundary loops: %zu umesh, %zu OpenMesh, %d matched\n", mine.size(), theirs.size(), matched);
    umesh_connectivity_free(c);
    umesh_mesh_free(m);
  }
  if (failures) std::fprintf(stderr, "%d failures\n", failures);
  return failures ? 1 : 0;
}
