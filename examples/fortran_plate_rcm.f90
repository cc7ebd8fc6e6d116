! Mesh a plate with a hole at 30 degrees, renumber it by reverse Cuthill-McKee, and print the
! bandwidth of its vertex graph before and after (examples/c_plate_rcm.c does the same in C).
program fortran_plate_rcm
  use umesh
  implicit none
  real(c_double) :: points(2, 8), holes(2, 1)
  integer(c_int32_t) :: segments(2, 8), before, after
  integer(c_int32_t), allocatable :: perm(:), part(:), ring(:), ring_tris(:)
  type(umesh_quality) :: q
  logical :: on_boundary
  type(c_ptr) :: mesh
  integer(c_int) :: status
  integer :: nv, nt

  points = reshape([0d0, 0d0, 4d0, 0d0, 4d0, 2d0, 0d0, 2d0, &
                    1.5d0, 0.5d0, 2.5d0, 0.5d0, 2.5d0, 1.5d0, 1.5d0, 1.5d0], [2, 8])
  segments = reshape([1, 2, 2, 3, 3, 4, 4, 1, 5, 6, 6, 7, 7, 8, 8, 5], [2, 8])
  holes = reshape([2d0, 1d0], [2, 1])
  status = umesh_f_triangulate(points, segments, holes, 30d0, 0.002d0, mesh)
  if (status /= UMESH_OK) then
    print '(a)', "umesh_f_triangulate: " // umesh_f_last_error_message()
    stop 1
  end if
  call umesh_f_mesh_counts(mesh, nv, nt)
  status = umesh_f_mesh_bandwidth(mesh, before)
  if (status /= UMESH_OK) stop 2
  allocate (perm(nv))
  status = umesh_f_reorder(mesh, UMESH_ORDERING_REVERSE_CUTHILL_MCKEE, perm)
  if (status /= UMESH_OK) stop 3
  status = umesh_f_mesh_bandwidth(mesh, after)
  if (status /= UMESH_OK) stop 4
  ! The permutation counts from 1 and holds every vertex once.
  if (minval(perm) /= 1 .or. maxval(perm) /= nv) stop 5
  allocate (part(nt))
  status = umesh_f_partition(mesh, 4, part)
  if (status /= UMESH_OK .or. minval(part) /= 1 .or. maxval(part) /= 4) stop 6
  ! A bad argument comes back as a status with a message.
  status = umesh_f_partition(mesh, 0, part)
  if (status /= UMESH_ERR_INVALID_ARGUMENT .or. index(umesh_f_last_error_message(), "num_parts") == 0) stop 7
  ! Quality and connectivity: every angle at least 30 degrees; vertex 1 (a corner of the
  ! plate) is on the boundary, and its ring has one more vertex than triangles.
  status = umesh_f_mesh_quality(mesh, q)
  if (status /= UMESH_OK .or. q%min_angle < 30d0 - 1d-9 .or. q%num_triangles /= nt) stop 8
  status = umesh_f_vertex_ring(mesh, 1, ring, ring_tris, on_boundary)
  if (status /= UMESH_OK .or. .not. on_boundary .or. size(ring) /= size(ring_tris) + 1) stop 9
  if (minval(ring) < 1 .or. maxval(ring) > nv) stop 10
  print '(a, i0, a, i0, a, i0, a, i0)', "vertices ", nv, " triangles ", nt, " bandwidth ", before, &
    " -> ", after
  ! The arrays the module filled are the caller's: a main program's are not freed at its end.
  deallocate (perm, part, ring, ring_tris)
  call umesh_mesh_free(mesh)
end program fortran_plate_rcm
