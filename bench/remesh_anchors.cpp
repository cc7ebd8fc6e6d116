// The remeshing benchmark's C++ anchor: CGAL Polygon_mesh_processing::isotropic_remeshing on an
// OBJ file, towards one edge length in a number of iterations, with the edges sharper than a
// dihedral angle kept as constraints (split and collapsed only along themselves, as umesh's
// feature lines are) where that angle is positive; writes the result (OBJ) and prints the
// median in-process time of REPS runs. remesh_rs measures every result the same way.
//   remesh_anchors cgal MESH LENGTH ITERATIONS FEATURE_DEG REPS OUT
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "anchor_common.hpp"

using K = CGAL::Simple_cartesian<double>;
using SM = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char **argv) {
  if (argc < 8 || std::string(argv[1]) != "cgal") {
    std::fprintf(stderr, "usage: remesh_anchors cgal MESH LENGTH ITERATIONS FEATURE_DEG REPS OUT\n");
    return 2;
  }
  std::string path = argv[2], out = argv[7];
  double length = std::atof(argv[3]), feature = std::atof(argv[5]);
  unsigned iterations = (unsigned)std::atoi(argv[4]);
  int reps = std::atoi(argv[6]);
  std::vector<double> times;
  for (int r = 0; r < reps; ++r) {
    SM m;
    if (!CGAL::IO::read_polygon_mesh(path, m)) {
      std::fprintf(stderr, "CGAL cannot read %s\n", path.c_str());
      return 1;
    }
    auto t0 = std::chrono::steady_clock::now();
    auto ecm = m.add_property_map<SM::Edge_index, bool>("e:constrained", false).first;
    if (feature > 0) PMP::detect_sharp_edges(m, feature, ecm);
    PMP::isotropic_remeshing(faces(m), length, m,
                             CGAL::parameters::number_of_iterations(iterations)
                                 .edge_is_constrained_map(ecm)
                                 .protect_constraints(false));
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    m.collect_garbage();
    if (r == 0) CGAL::IO::write_polygon_mesh(out, m);
  }
  std::printf("%.6f\n", median(times));
  return 0;
}
