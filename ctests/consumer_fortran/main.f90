! Builds a two-triangle mesh with 1-based indices and reads it back.
program consumer
  use umesh
  implicit none
  real(c_double) :: coords(8) = [0d0, 0d0, 1d0, 0d0, 1d0, 1d0, 0d0, 1d0]
  integer(c_int32_t) :: triangles(3, 2) = reshape([1, 2, 3, 1, 3, 4], [3, 2])
  integer(c_int32_t), allocatable :: back(:, :)
  type(c_ptr) :: mesh
  integer :: nv, nt
  if (umesh_f_mesh_new(2, coords, triangles, mesh) /= UMESH_OK) stop 1
  call umesh_f_mesh_counts(mesh, nv, nt)
  if (umesh_f_mesh_triangles(mesh, back) /= UMESH_OK) stop 2
  if (any(back /= triangles) .or. nv /= 4 .or. nt /= 2) stop 3
  print '(a, a, a, i0, a)', "umesh ", umesh_f_version(), ": ", nt, " triangles"
  call umesh_mesh_free(mesh)
end program consumer
