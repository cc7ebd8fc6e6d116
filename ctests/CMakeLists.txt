# Tests of the installed umesh, built the way a user's project would build: find_package(umesh).
#   cmake -S ctests -B build/ctests -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build/ctests
#   ctest --test-dir build/ctests --output-on-failure
cmake_minimum_required(VERSION 3.16)
project(umesh_ctests C CXX Fortran)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(umesh 0.1 CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(CGAL CONFIG REQUIRED)
find_package(Boost REQUIRED)
find_package(MPI REQUIRED COMPONENTS C)
find_library(METIS_LIBRARY metis REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
enable_testing()

get_filename_component(UMESH_PREFIX "${umesh_DIR}/../../.." ABSOLUTE)
get_filename_component(UMESH_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../../shared/data" ABSOLUTE)
if(NOT EXISTS "${UMESH_DATA}/meshes")
  message(FATAL_ERROR "test data not found at ${UMESH_DATA} (../shared/data beside the project)")
endif()
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(STRICT_C -Wall -Wextra -pedantic -Werror)
set(STRICT_CXX -Wall -Wextra -pedantic -Werror)

# Each C API test runs again under valgrind, where it is installed: an invalid read or write, or
# memory lost for good (definitely or indirectly), fails it.
find_program(VALGRIND valgrind)
function(add_valgrind_test name target)
  if(VALGRIND)
    add_test(NAME ${name}_valgrind
      COMMAND "${VALGRIND}" --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect
              --show-leak-kinds=definite,indirect $<TARGET_FILE:${target}> ${ARGN})
  endif()
endfunction()

# The header, alone, as C99 and as C++17.
add_executable(header_c99 header_c99.c)
target_compile_options(header_c99 PRIVATE ${STRICT_C})
target_link_libraries(header_c99 PRIVATE umesh::umesh)
add_test(NAME header_c99 COMMAND header_c99)
add_executable(header_cxx17 header_cxx17.cpp)
target_compile_options(header_cxx17 PRIVATE ${STRICT_CXX})
target_link_libraries(header_cxx17 PRIVATE umesh::umesh)
add_test(NAME header_cxx17 COMMAND header_cxx17)

# The whole handle API from C, with every bad input; and again under valgrind (in a scratch
# directory of its own, as the two may run at once).
add_executable(test_mesh_api test_mesh_api.c)
target_compile_options(test_mesh_api PRIVATE ${STRICT_C})
target_link_libraries(test_mesh_api PRIVATE umesh::umesh m)
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_test(NAME mesh_api COMMAND test_mesh_api "${CMAKE_CURRENT_BINARY_DIR}/scratch")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/scratch-valgrind")
add_valgrind_test(mesh_api test_mesh_api "${CMAKE_CURRENT_BINARY_DIR}/scratch-valgrind")

# The C++17 wrapper, warnings as errors.
add_executable(test_cpp_wrapper test_cpp_wrapper.cpp)
target_compile_options(test_cpp_wrapper PRIVATE ${STRICT_CXX})
target_link_libraries(test_cpp_wrapper PRIVATE umesh::umesh)
add_test(NAME cpp_wrapper COMMAND test_cpp_wrapper "${UMESH_DATA}" "${CMAKE_CURRENT_BINARY_DIR}/scratch")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/scratch-valgrind-cpp")
add_valgrind_test(cpp_wrapper test_cpp_wrapper "${UMESH_DATA}" "${CMAKE_CURRENT_BINARY_DIR}/scratch-valgrind-cpp")

# The Delaunay API from C.
add_executable(test_delaunay_api test_delaunay_api.c)
target_compile_options(test_delaunay_api PRIVATE ${STRICT_C})
target_link_libraries(test_delaunay_api PRIVATE umesh::umesh m)
add_test(NAME delaunay_api COMMAND test_delaunay_api)
add_valgrind_test(delaunay_api test_delaunay_api)

# CGAL cross-checks, in one translation unit (CGAL compiles slowly).
add_executable(cgal_crosscheck cgal_crosscheck.cpp)
target_link_libraries(cgal_crosscheck PRIVATE umesh::umesh CGAL::CGAL)
add_test(NAME cgal_crosscheck COMMAND cgal_crosscheck "${UMESH_DATA}")

# The constrained triangulation API from C.
add_executable(test_triangulate_api test_triangulate_api.c)
target_compile_options(test_triangulate_api PRIVATE ${STRICT_C})
target_link_libraries(test_triangulate_api PRIVATE umesh::umesh m)
add_test(NAME triangulate_api COMMAND test_triangulate_api "${UMESH_DATA}")
add_valgrind_test(triangulate_api test_triangulate_api "${UMESH_DATA}")

# The graph API from C: orderings, partitions, schedules, halos, orientations, bad inputs.
add_executable(test_graph_api test_graph_api.c)
target_compile_options(test_graph_api PRIVATE ${STRICT_C})
target_link_libraries(test_graph_api PRIVATE umesh::umesh m)
add_test(NAME graph_api COMMAND test_graph_api)
add_valgrind_test(graph_api test_graph_api)

# Partitions against METIS, reverse Cuthill-McKee against Boost.Graph, one translation unit.
add_executable(graph_crosscheck graph_crosscheck.cpp)
target_include_directories(graph_crosscheck PRIVATE ${METIS_INCLUDE_DIR})
target_link_libraries(graph_crosscheck PRIVATE umesh::umesh Boost::boost ${METIS_LIBRARY})
add_test(NAME graph_crosscheck COMMAND graph_crosscheck "${UMESH_DATA}")

# A distributed run on this machine: 4 ranks, halos exchanged in the computed rounds, the
# result equal to the serial one bit for bit. Open MPI wants leave to run as root and to put
# 4 ranks on fewer cores; MPICH ignores these variables.
add_executable(mpi_halo_jacobi ../examples/mpi_halo_jacobi.c)
target_link_libraries(mpi_halo_jacobi PRIVATE umesh::umesh MPI::MPI_C m)
add_test(NAME mpi_halo_jacobi
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 4 ${MPIEXEC_PREFLAGS} $<TARGET_FILE:mpi_halo_jacobi> 25 ${MPIEXEC_POSTFLAGS})
set_tests_properties(mpi_halo_jacobi PROPERTIES ENVIRONMENT
  "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
  PROCESSORS 2)

# The examples, built as a user would: the C one, and the Fortran one through
# umesh::umesh_fortran compiled as Fortran 2008 with warnings as errors; both mesh the same
# plate and must print the same counts and bandwidths.
add_executable(c_plate_rcm ../examples/c_plate_rcm.c)
target_compile_options(c_plate_rcm PRIVATE ${STRICT_C})
target_link_libraries(c_plate_rcm PRIVATE umesh::umesh)
add_executable(fortran_plate_rcm ../examples/fortran_plate_rcm.f90)
target_link_libraries(fortran_plate_rcm PRIVATE umesh::umesh_fortran)
target_compile_options(umesh_fortran_modules PRIVATE -std=f2008 -Wall -Werror)
target_compile_options(fortran_plate_rcm PRIVATE -std=f2008 -Wall -Werror)
add_test(NAME example_c_plate_rcm COMMAND c_plate_rcm "${CMAKE_CURRENT_BINARY_DIR}/scratch/plate.vtk")
add_executable(cpp_simplify_partition ../examples/cpp_simplify_partition.cpp)
target_compile_options(cpp_simplify_partition PRIVATE ${STRICT_CXX})
target_link_libraries(cpp_simplify_partition PRIVATE umesh::umesh)
add_test(NAME example_cpp_simplify_partition COMMAND cpp_simplify_partition "${UMESH_DATA}/meshes/fandisk.obj")
add_valgrind_test(example_c_plate_rcm c_plate_rcm "${CMAKE_CURRENT_BINARY_DIR}/scratch-valgrind-cpp/plate.vtk")
add_valgrind_test(example_fortran_plate_rcm fortran_plate_rcm)
add_valgrind_test(example_cpp_simplify_partition cpp_simplify_partition "${UMESH_DATA}/meshes/fandisk.obj")
add_test(NAME example_fortran_matches_c
  COMMAND "${CMAKE_COMMAND}" "-DA=$<TARGET_FILE:c_plate_rcm>" "-DB=$<TARGET_FILE:fortran_plate_rcm>"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/same_output.cmake")

# Exported symbols equal the header's functions.
add_test(NAME exported_symbols
  COMMAND "${CMAKE_COMMAND}" "-DLIB=${UMESH_PREFIX}/lib/libumesh.so" "-DHEADER=${UMESH_PREFIX}/include/umesh.h"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake")

# OpenMesh cross-check of counts and topology on the shared meshes.
add_executable(test_openmesh_topology test_openmesh_topology.cpp)
target_link_libraries(test_openmesh_topology PRIVATE umesh::umesh OpenMeshCore)
add_test(NAME openmesh_topology COMMAND test_openmesh_topology "${UMESH_DATA}/meshes")

# Simplification and optimisation from C, with every bad input.
add_executable(test_process_api test_process_api.c)
target_compile_options(test_process_api PRIVATE ${STRICT_C})
target_link_libraries(test_process_api PRIVATE umesh::umesh)
add_test(NAME process_api COMMAND test_process_api "${UMESH_DATA}")
add_valgrind_test(process_api test_process_api "${UMESH_DATA}")

# OpenMesh reads umesh's OFF/OBJ/STL/PLY and umesh reads OpenMesh's; one-rings and boundary loops
# equal OpenMesh's circulators and boundary walks.
add_executable(openmesh_surface openmesh_surface.cpp)
target_link_libraries(openmesh_surface PRIVATE umesh::umesh OpenMeshCore)
add_test(NAME openmesh_surface COMMAND openmesh_surface "${UMESH_DATA}/meshes" "${CMAKE_CURRENT_BINARY_DIR}/scratch-surface")

# OpenMesh's quadric decimater against umesh_simplify, by a sampled Hausdorff and RMS metric;
# OpenMesh reads umesh's results back.
add_executable(openmesh_decimate openmesh_decimate.cpp)
target_link_libraries(openmesh_decimate PRIVATE umesh::umesh OpenMeshTools OpenMeshCore)
add_test(NAME openmesh_decimate COMMAND openmesh_decimate "${UMESH_DATA}" "${CMAKE_CURRENT_BINARY_DIR}/scratch")

# Consumers: a separate project configured against the prefix, shared and static, by CMake
# and by pkg-config.
foreach(mode cmake-shared cmake-static cmake-cxx cmake-fortran pkgconfig-shared pkgconfig-static)
  add_test(NAME consumer_${mode}
    COMMAND "${CMAKE_COMMAND}" "-DMODE=${mode}" "-DPREFIX=${UMESH_PREFIX}"
            "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer" "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-${mode}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake")
endforeach()
