# Builds umesh with cargo and installs it as a CMake package (umesh::umesh, umesh::umesh_static),
# with pkg-config files. Usage (or scripts/install.sh PREFIX):
#   cmake -S . -B build -DCMAKE_INSTALL_PREFIX=/opt/umesh -DCMAKE_BUILD_TYPE=Release
#   cmake --build build && cmake --install build
cmake_minimum_required(VERSION 3.16)

# The version has one source, Cargo.toml.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" _version_line REGEX "^version = \"[0-9]+\\.[0-9]+\\.[0-9]+\"" LIMIT_COUNT 1)
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" UMESH_VERSION "${_version_line}")
project(umesh VERSION ${UMESH_VERSION} LANGUAGES C)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_program(CARGO cargo HINTS "$ENV{HOME}/.cargo/bin" REQUIRED)
set(UMESH_CARGO_TARGET_DIR "${CMAKE_CURRENT_BINARY_DIR}/cargo")
set(UMESH_CARGO_OUT "${UMESH_CARGO_TARGET_DIR}/release")
set(UMESH_SHARED_FILE "libumesh.so.${PROJECT_VERSION}")
set(UMESH_SONAME "libumesh.so.${PROJECT_VERSION_MAJOR}")

# Libraries a static libumesh.a needs from the system (rustc --print native-static-libs on
# x86_64-linux-gnu); the CMake package and umesh-static.pc pass them on to consumers.
set(UMESH_STATIC_LIBS pthread dl m rt util gcc_s c)

add_custom_target(umesh_cargo ALL
  COMMAND "${CARGO}" build --release --locked
          --manifest-path "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml"
          --target-dir "${UMESH_CARGO_TARGET_DIR}"
  COMMAND "${CMAKE_COMMAND}" -E copy "${UMESH_CARGO_OUT}/libumesh.so" "${CMAKE_CURRENT_BINARY_DIR}/${UMESH_SHARED_FILE}"
  COMMAND "${CMAKE_COMMAND}" -E create_symlink "${UMESH_SHARED_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/${UMESH_SONAME}"
  COMMAND "${CMAKE_COMMAND}" -E create_symlink "${UMESH_SONAME}" "${CMAKE_CURRENT_BINARY_DIR}/libumesh.so"
  BYPRODUCTS "${CMAKE_CURRENT_BINARY_DIR}/${UMESH_SHARED_FILE}"
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  COMMENT "cargo build --release"
  USES_TERMINAL)

install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/${UMESH_SHARED_FILE}"
  "${CMAKE_CURRENT_BINARY_DIR}/${UMESH_SONAME}"
  "${CMAKE_CURRENT_BINARY_DIR}/libumesh.so"
  "${UMESH_CARGO_OUT}/libumesh.a"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(PROGRAMS "${UMESH_CARGO_OUT}/umesh" DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES include/umesh.h include/umesh.hpp include/umesh_c.f90 include/umesh.f90
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

set(UMESH_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/umesh")
configure_package_config_file(cmake/umeshConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/umeshConfig.cmake"
  INSTALL_DESTINATION "${UMESH_CMAKE_DIR}"
  PATH_VARS CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/umeshConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/umeshConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/umeshConfigVersion.cmake"
  DESTINATION "${UMESH_CMAKE_DIR}")

list(TRANSFORM UMESH_STATIC_LIBS PREPEND "-l" OUTPUT_VARIABLE _static_flags)
list(JOIN _static_flags " " UMESH_STATIC_LIBS_FLAGS)
configure_file(cmake/umesh.pc.in "${CMAKE_CURRENT_BINARY_DIR}/umesh.pc" @ONLY)
configure_file(cmake/umesh-static.pc.in "${CMAKE_CURRENT_BINARY_DIR}/umesh-static.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/umesh.pc" "${CMAKE_CURRENT_BINARY_DIR}/umesh-static.pc"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
