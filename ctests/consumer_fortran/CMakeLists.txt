# A user's Fortran project: enable Fortran, find the installed umesh, link umesh::umesh_fortran.
cmake_minimum_required(VERSION 3.16)
project(umesh_consumer_fortran Fortran)
find_package(umesh 0.1 CONFIG REQUIRED)
add_executable(consumer main.f90)
target_link_libraries(consumer PRIVATE umesh::umesh_fortran)
