// Surface I/O and connectivity anchors for bench/run_surface.sh: OpenMesh and CGAL
// Surface_mesh doing what surface_rs does.
//   surface_anchors TOOL TASK FILE REPS   prints `seconds peak_mib faces`
// TOOL: openmesh | cgal. TASK: read-build (read an OBJ into the half-edge mesh), arrays (build
// the half-edge mesh from coordinate and index arrays read beforehand), weld (read a binary
// STL soup into a half-edge mesh with equal positions merged: OpenMesh's STL reader merges
// them itself; CGAL reads the soup, merges duplicate points and polygons with
// repair_polygon_soup, orients it and builds the mesh).
#include "anchor_common.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <array>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SM = CGAL::Surface_mesh<K::Point_3>;
using OM = OpenMesh::TriMesh_ArrayKernelT<>;
namespace PMP = CGAL::Polygon_mesh_processing;

static double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int main(int argc, char **argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s openmesh|cgal read-build|arrays|weld FILE REPS\n", argv[0]);
    return 2;
  }
  const std::string tool = argv[1], task = argv[2], file = argv[3];
  const int reps = std::stoi(argv[4]);
  std::vector<double> times;
  size_t faces = 0;
  // The arrays, for the arrays task.
  std::vector<K::Point_3> pts;
  std::vector<std::array<size_t, 3>> tris;
  if (task == "arrays") {
    std::vector<std::vector<size_t>> polys;
    CGAL::IO::read_polygon_soup(file, pts, polys);
    for (auto &p : polys) tris.push_back({p[0], p[1], p[2]});
  }
  for (int r = 0; r < reps; ++r) {
    double t0 = now();
    if (tool == "openmesh") {
      OM m;
      if (task == "read-build") {
        OpenMesh::IO::read_mesh(m, file);
      } else if (task == "arrays") {
        m.reserve(pts.size(), 3 * tris.size() / 2, tris.size());
        std::vector<OM::VertexHandle> vh;
        vh.reserve(pts.size());
        for (auto &p : pts) vh.push_back(m.add_vertex(OM::Point(p.x(), p.y(), p.z())));
        for (auto &t : tris) m.add_face(vh[t[0]], vh[t[1]], vh[t[2]]);
      } else {
        OpenMesh::IO::Options o = OpenMesh::IO::Options::Binary;
        OpenMesh::IO::read_mesh(m, file, o);
      }
      faces = m.n_faces();
    } else {
      SM m;
      if (task == "read-build") {
        CGAL::IO::read_polygon_mesh(file, m);
      } else if (task == "arrays") {
        PMP::polygon_soup_to_polygon_mesh(pts, tris, m);
      } else {
        std::vector<K::Point_3> sp;
        std::vector<std::vector<size_t>> polys;
        CGAL::IO::read_polygon_soup(file, sp, polys);
        PMP::repair_polygon_soup(sp, polys);
        PMP::orient_polygon_soup(sp, polys);
        PMP::polygon_soup_to_polygon_mesh(sp, polys, m);
      }
      faces = m.number_of_faces();
    }
    times.push_back(now() - t0);
  }
  std::printf("%.6f %.1f %zu\n", median(times), peak_mib(), faces);
  return 0;
}
