# The C++ anchors of the benchmarks (run by bench/run_*.sh).
cmake_minimum_required(VERSION 3.16)
project(umesh_bench_anchors CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
find_package(CGAL CONFIG REQUIRED)
add_executable(cgal_delaunay cgal_delaunay.cpp)
target_link_libraries(cgal_delaunay PRIVATE CGAL::CGAL)
add_executable(cgal_voronoi cgal_voronoi.cpp)
target_link_libraries(cgal_voronoi PRIVATE CGAL::CGAL)
add_executable(cgal_farthest cgal_farthest.cpp)
target_link_libraries(cgal_farthest PRIVATE CGAL::CGAL)
# Ordering and partitioning anchors (bench/run_graph.sh): Boost.Graph, METIS, Scotch.
add_executable(graph_anchors graph_anchors.cpp)
target_link_libraries(graph_anchors PRIVATE metis scotch scotcherr)
# Simplification anchors (bench/run_simplify.sh): CGAL Surface_mesh_simplification, OpenMesh.
find_package(OpenMesh CONFIG REQUIRED)
add_executable(simplify_anchors simplify_anchors.cpp)
find_package(Eigen3 3.1 REQUIRED NO_MODULE)
target_link_libraries(simplify_anchors PRIVATE CGAL::CGAL Eigen3::Eigen OpenMeshTools OpenMeshCore)
# Surface I/O and connectivity anchors (bench/run_surface.sh): OpenMesh, CGAL Surface_mesh.
add_executable(surface_anchors surface_anchors.cpp)
target_link_libraries(surface_anchors PRIVATE CGAL::CGAL OpenMeshCore)
# Meshing anchors (bench/run_mesh.sh): CGAL Constrained_Delaunay_triangulation_2 and Mesh_2.
add_executable(cgal_mesh cgal_mesh.cpp)
target_link_libraries(cgal_mesh PRIVATE CGAL::CGAL)
# Remeshing anchor (bench/run_remesh.sh): CGAL Polygon_mesh_processing::isotropic_remeshing.
add_executable(remesh_anchors remesh_anchors.cpp)
target_link_libraries(remesh_anchors PRIVATE CGAL::CGAL)
