// The simplification benchmark's C++ anchors: CGAL Surface_mesh_simplification (Garland-
// Heckbert plane quadrics, Lindstrom-Turk) and OpenMesh's Decimater with ModQuadric, on OBJ
// files, to a ratio of the input's triangles; writes the result (OBJ) and prints the median
// in-process time of REPS runs. simplify_rs measures every result the same way.
//   simplify_anchors cgal-gh|cgal-lt|openmesh MESH RATIO REPS OUT
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using K = CGAL::Simple_cartesian<double>;
using SM = CGAL::Surface_mesh<K::Point_3>;
namespace SMS = CGAL::Surface_mesh_simplification;
using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;

int main(int argc, char **argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: simplify_anchors TOOL MESH RATIO REPS OUT\n");
    return 2;
  }
  std::string tool = argv[1], path = argv[2], out = argv[5];
  double ratio = std::atof(argv[3]);
  int reps = std::atoi(argv[4]);
  std::vector<double> times;
  for (int r = 0; r < reps; ++r) {
    if (tool == "openmesh") {
      OMesh m;
      OpenMesh::IO::read_mesh(m, path);
      size_t target = (size_t)std::ceil(ratio * m.n_faces());
      auto t0 = std::chrono::steady_clock::now();
      OpenMesh::Decimater::DecimaterT<OMesh> dec(m);
      OpenMesh::Decimater::ModQuadricT<OMesh>::Handle quadric;
      dec.add(quadric);
      dec.initialize();
      dec.decimate_to_faces(0, target);
      m.garbage_collection();
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (r == 0) OpenMesh::IO::write_mesh(m, out);
    } else {
      SM m;
      if (!CGAL::IO::read_polygon_mesh(path, m)) {
        std::fprintf(stderr, "CGAL cannot read %s\n", path.c_str());
        return 1;
      }
      // Edges of a closed triangle mesh are 3/2 of its faces: stop at the ratio's edges.
      size_t target_edges = (size_t)std::ceil(ratio * m.number_of_edges());
      SMS::Count_stop_predicate<SM> stop(target_edges);
      auto t0 = std::chrono::steady_clock::now();
      if (tool == "cgal-gh") {
        SMS::GarlandHeckbert_plane_policies<SM, K> gh(m);
        SMS::edge_collapse(m, stop, CGAL::parameters::get_cost(gh.get_cost()).get_placement(gh.get_placement()));
      } else if (tool == "cgal-lt") {
        SMS::edge_collapse(m, stop,
                           CGAL::parameters::get_cost(SMS::LindstromTurk_cost<SM>())
                               .get_placement(SMS::LindstromTurk_placement<SM>()));
      } else {
        std::fprintf(stderr, "unknown tool %s\n", tool.c_str());
        return 2;
      }
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      m.collect_garbage();
      if (r == 0) CGAL::IO::write_polygon_mesh(out, m);
    }
  }
  std::sort(times.begin(), times.end());
  std::printf("%.6f\n", times[times.size() / 2]);
  return 0;
}
