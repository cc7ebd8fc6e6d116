# A user's C++17 project: find the installed umesh and use the header-only wrapper.
cmake_minimum_required(VERSION 3.16)
project(umesh_consumer_cxx CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(umesh 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_compile_options(consumer PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(consumer PRIVATE umesh::umesh)
