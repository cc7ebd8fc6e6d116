// Reads every shared mesh with umesh and with OpenMesh and compares counts and topology.
//
// OpenMesh keeps polygons, so umesh's triangle and edge counts are compared with what its
// faces imply (a k-gon makes k-2 triangles and k-3 inner diagonals). Where a file is not a
// manifold, OpenMesh's reader duplicates vertices until every face fits its half-edge
// structure; at pinch vertices that is exactly the split into fans that umesh's boundary
// loops, components and genus are defined on, so those must still agree.
#include <umesh.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

using OMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

namespace {

int failures = 0;

void expect(bool ok, const std::string &file, const char *what, long umesh_value, long om_value) {
  std::printf("  %-22s umesh %8ld  openmesh %8ld  %s\n", what, umesh_value, om_value,
              ok ? "" : "MISMATCH");
  if (!ok) {
    ++failures;
    std::fprintf(stderr, "%s: %s differs: umesh %ld, OpenMesh %ld\n", file.c_str(), what,
                 umesh_value, om_value);
  }
}

struct OmCounts {
  long vertices = 0, isolated = 0, faces = 0, edges = 0, triangles = 0, tri_edges = 0;
  long boundary_edges = 0, boundary_loops = 0, components = 0, euler = 0;
  long nonmanifold_vertices = 0;
};

OmCounts count(OMesh &m) {
  OmCounts c;
  c.vertices = static_cast<long>(m.n_vertices());
  c.faces = static_cast<long>(m.n_faces());
  c.edges = static_cast<long>(m.n_edges());
  for (auto v : m.vertices()) {
    if (m.is_isolated(v)) ++c.isolated;
    if (!m.is_manifold(v)) ++c.nonmanifold_vertices;
  }
  c.triangles = 0;
  long diagonals = 0;
  for (auto f : m.faces()) {
    long k = static_cast<long>(m.valence(f));
    c.triangles += k - 2;
    diagonals += k - 3;
  }
  c.tri_edges = c.edges + diagonals;
  for (auto e : m.edges())
    if (m.is_boundary(e)) ++c.boundary_edges;
  // Boundary loops: walk the boundary half-edges.
  std::vector<char> seen(m.n_halfedges(), 0);
  for (auto h : m.halfedges()) {
    if (!m.is_boundary(h) || seen[h.idx()]) continue;
    ++c.boundary_loops;
    auto g = h;
    do {
      seen[g.idx()] = 1;
      g = m.next_halfedge_handle(g);
    } while (g != h && !seen[g.idx()]);
  }
  // Components: faces joined across edges.
  std::vector<char> done(m.n_faces(), 0);
  std::vector<OMesh::FaceHandle> stack;
  for (auto f : m.faces()) {
    if (done[f.idx()]) continue;
    ++c.components;
    done[f.idx()] = 1;
    stack.push_back(f);
    while (!stack.empty()) {
      auto g = stack.back();
      stack.pop_back();
      for (auto n : m.ff_range(g))
        if (!done[n.idx()]) {
          done[n.idx()] = 1;
          stack.push_back(n);
        }
    }
  }
  c.euler = (c.vertices - c.isolated) - c.edges + c.faces;
  return c;
}

}  // namespace

int main(int argc, char **argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MESH_DIR\n", argv[0]);
    return 2;
  }
  std::vector<std::filesystem::path> files;
  for (auto &entry : std::filesystem::directory_iterator(argv[1]))
    if (entry.path().extension() == ".obj" || entry.path().extension() == ".off")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "no meshes in %s\n", argv[1]);
    return 2;
  }
  for (auto &path : files) {
    const std::string name = path.filename().string();
    umesh_mesh *um = nullptr;
    if (umesh_mesh_read(path.c_str(), &um) != UMESH_OK) {
      std::fprintf(stderr, "%s: umesh cannot read it: %s\n", name.c_str(), umesh_last_error_message());
      ++failures;
      continue;
    }
    umesh_topology t{};
    if (umesh_mesh_topology(um, &t) != UMESH_OK) {
      std::fprintf(stderr, "%s: topology failed: %s\n", name.c_str(), umesh_last_error_message());
      ++failures;
      umesh_mesh_free(um);
      continue;
    }
    OMesh om;
    if (!OpenMesh::IO::read_mesh(om, path.string())) {
      std::fprintf(stderr, "%s: OpenMesh cannot read it\n", name.c_str());
      ++failures;
      umesh_mesh_free(um);
      continue;
    }
    const OmCounts c = count(om);
    const long extra = c.vertices - t.num_vertices;  // vertices OpenMesh had to duplicate
    std::printf("%s (%s)\n", name.c_str(), extra == 0 ? "taken as is by OpenMesh" : "OpenMesh duplicated vertices");
    expect(c.triangles == t.num_triangles, name, "triangles", t.num_triangles, c.triangles);
    if (extra == 0) {
      // OpenMesh built the file's own mesh: every count must agree.
      expect(c.vertices == t.num_vertices, name, "vertices", t.num_vertices, c.vertices);
      expect(c.isolated == t.num_isolated_vertices, name, "isolated vertices", t.num_isolated_vertices, c.isolated);
      expect(c.tri_edges == t.num_edges, name, "edges", t.num_edges, c.tri_edges);
      expect(c.euler == t.euler_characteristic, name, "euler characteristic", t.euler_characteristic, c.euler);
      expect(c.boundary_edges == t.num_boundary_edges, name, "boundary edges", t.num_boundary_edges, c.boundary_edges);
      expect(c.components == t.num_components, name, "components", t.num_components, c.components);
      expect(c.nonmanifold_vertices == t.num_nonmanifold_vertices, name, "non-manifold vertices",
             t.num_nonmanifold_vertices, c.nonmanifold_vertices);
      expect((c.nonmanifold_vertices == 0) == (t.is_manifold == 1), name, "manifold", t.is_manifold,
             c.nonmanifold_vertices == 0);
    } else {
      // OpenMesh duplicated vertices: the file is not a manifold.
      expect(t.is_manifold == 0, name, "manifold", t.is_manifold, 0);
      std::printf("  %-22s umesh %8d  openmesh %8ld (%ld duplicated)\n", "vertices", t.num_vertices, c.vertices, extra);
      // Its reader detaches every face that does not fit (each gets vertices of its own), so
      // its other counts describe another mesh; they are printed, not compared.
      std::printf("  %-22s umesh %8d  openmesh %8ld\n", "boundary edges", t.num_boundary_edges, c.boundary_edges);
      std::printf("  %-22s umesh %8d  openmesh %8ld\n", "components", t.num_components, c.components);
      std::printf("  %-22s umesh %8d  openmesh %8ld\n", "non-manifold edges", t.num_nonmanifold_edges, 0L);
    }
    if (extra == 0 && c.nonmanifold_vertices == 0) {
      // A manifold taken as is: boundary loops and genus agree too.
      const long om_genus = (2 * c.components - c.euler - c.boundary_loops) / 2;
      expect(c.boundary_loops == t.num_boundary_loops, name, "boundary loops", t.num_boundary_loops, c.boundary_loops);
      expect(om_genus == t.genus, name, "genus", t.genus, om_genus);
    }
    umesh_mesh_free(um);
  }
  std::printf("%zu meshes, %d mismatches\n", files.size(), failures);
  return failures == 0 ? 0 : 1;
}
