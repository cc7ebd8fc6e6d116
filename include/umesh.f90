! umesh for Fortran: `use umesh` gives the whole C ABI (module umesh_c, generated from umesh.h)
! and the procedures below, which take Fortran arrays, count from 1 and return the status.
! SPDX-License-Identifier: MIT OR Apache-2.0
!
! Every function returns an integer(c_int) status: UMESH_OK (0) or one of the UMESH_ERR_*
! values; after a failure umesh_f_last_error_message() says what was wrong and the output
! arguments are unchanged. Mesh handles are type(c_ptr), released with umesh_mesh_free.
module umesh
  use, intrinsic :: iso_c_binding
  use umesh_c
  implicit none
  private :: to_c_string, from_c_string

  ! C's strlen, for the strings the library returns.
  interface
    function c_strlen(s) bind(C, name="strlen")
      import :: c_ptr, c_size_t
      implicit none
      type(c_ptr), value :: s
      integer(c_size_t) :: c_strlen
    end function c_strlen
  end interface

contains

  ! A NUL-terminated copy of a Fortran string (trailing blanks dropped).
  function to_c_string(s) result(c)
    character(len=*), intent(in) :: s
    character(kind=c_char), allocatable, target :: c(:)
    integer :: i, n
    n = len_trim(s)
    allocate (c(n + 1))
    do i = 1, n
      c(i) = s(i:i)
    end do
    c(n + 1) = c_null_char
  end function to_c_string

  ! A Fortran copy of a C string (empty for NULL).
  function from_c_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer :: i, n
    if (.not. c_associated(p)) then
      s = ""
      return
    end if
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate (character(len=n) :: s)
    do i = 1, n
      s(i:i) = chars(i)
    end do
  end function from_c_string

  ! The message of the last failure on this thread ("" after a success).
  function umesh_f_last_error_message() result(message)
    character(len=:), allocatable :: message
    message = from_c_string(umesh_last_error_message())
  end function umesh_f_last_error_message

  ! The library version, "MAJOR.MINOR.PATCH".
  function umesh_f_version() result(version)
    character(len=:), allocatable :: version
    version = from_c_string(umesh_version_string())
  end function umesh_f_version

  ! A mesh from coordinates (dim values per vertex) and triangles(3, num_triangles), whose
  ! vertex numbers count from 1. mesh receives a new handle, c_null_ptr on failure.
  function umesh_f_mesh_new(dim, coords, triangles, mesh) result(status)
    integer, intent(in) :: dim
    real(c_double), intent(in), target, contiguous :: coords(:)
    integer(c_int32_t), intent(in) :: triangles(:, :)
    type(c_ptr), intent(out), target :: mesh
    integer(c_int) :: status
    integer(c_int32_t), allocatable, target :: zero_based(:, :)
    allocate (zero_based(size(triangles, 1), size(triangles, 2)))
    zero_based = triangles - 1
    status = umesh_mesh_new(int(dim, c_int32_t), c_loc(coords), int(size(coords) / max(dim, 1), c_int32_t), &
                            c_loc(zero_based), int(size(triangles, 2), c_int32_t), c_loc(mesh))
  end function umesh_f_mesh_new

  ! Reads a mesh file (the format from the extension).
  function umesh_f_mesh_read(path, mesh) result(status)
    character(len=*), intent(in) :: path
    type(c_ptr), intent(out), target :: mesh
    integer(c_int) :: status
    character(kind=c_char), allocatable, target :: c(:)
    allocate (c(len_trim(path) + 1))
    c = to_c_string(path)
    status = umesh_mesh_read(c_loc(c), c_loc(mesh))
  end function umesh_f_mesh_read

  ! Writes a mesh file (the format from the extension).
  function umesh_f_mesh_write(mesh, path) result(status)
    type(c_ptr), intent(in) :: mesh
    character(len=*), intent(in) :: path
    integer(c_int) :: status
    character(kind=c_char), allocatable, target :: c(:)
    allocate (c(len_trim(path) + 1))
    c = to_c_string(path)
    status = umesh_mesh_write(mesh, c_loc(c))
  end function umesh_f_mesh_write

  ! The vertex and triangle counts of a mesh (0 for c_null_ptr).
  subroutine umesh_f_mesh_counts(mesh, num_vertices, num_triangles)
    type(c_ptr), intent(in) :: mesh
    integer, intent(out) :: num_vertices, num_triangles
    num_vertices = int(umesh_mesh_num_vertices(mesh))
    num_triangles = int(umesh_mesh_num_triangles(mesh))
  end subroutine umesh_f_mesh_counts

  ! A copy of the coordinates, dim values per vertex.
  function umesh_f_mesh_coords(mesh, coords) result(status)
    type(c_ptr), intent(in) :: mesh
    real(c_double), allocatable, intent(out), target :: coords(:)
    integer(c_int) :: status
    integer(c_int64_t), target :: needed
    allocate (coords(umesh_mesh_dim(mesh) * umesh_mesh_num_vertices(mesh)))
    status = umesh_mesh_copy_coords(mesh, c_loc(coords), int(size(coords), c_int64_t), c_loc(needed))
  end function umesh_f_mesh_coords

  ! A copy of the triangles, triangles(3, num_triangles), vertex numbers from 1.
  function umesh_f_mesh_triangles(mesh, triangles) result(status)
    type(c_ptr), intent(in) :: mesh
    integer(c_int32_t), allocatable, intent(out), target :: triangles(:, :)
    integer(c_int) :: status
    integer(c_int64_t), target :: needed
    allocate (triangles(3, umesh_mesh_num_triangles(mesh)))
    status = umesh_mesh_copy_triangles(mesh, c_loc(triangles), int(size(triangles), c_int64_t), &
                                       c_loc(needed))
    if (status == UMESH_OK) triangles = triangles + 1
  end function umesh_f_mesh_triangles

  ! Constrained Delaunay triangulation of points(2, n) and segments(2, m) (point numbers from
  ! 1) with hole seeds holes(2, h), refined to min_angle_deg (0: none) and max_area (0: none).
  function umesh_f_triangulate(points, segments, holes, min_angle_deg, max_area, mesh) result(status)
    real(c_double), intent(in), target, contiguous :: points(:, :)
    integer(c_int32_t), intent(in) :: segments(:, :)
    real(c_double), intent(in), target, contiguous :: holes(:, :)
    real(c_double), intent(in) :: min_angle_deg, max_area
    type(c_ptr), intent(out), target :: mesh
    integer(c_int) :: status
    integer(c_int32_t), allocatable, target :: zero_based(:, :)
    type(umesh_pslg), target :: input
    type(umesh_triangulate_options), target :: options
    allocate (zero_based(size(segments, 1), size(segments, 2)))
    zero_based = segments - 1
    input%points = c_loc(points)
    input%num_points = int(size(points, 2), c_int32_t)
    input%segments = c_loc(zero_based)
    input%num_segments = int(size(segments, 2), c_int32_t)
    input%segment_markers = c_null_ptr
    input%point_markers = c_null_ptr
    input%holes = c_loc(holes)
    input%num_holes = int(size(holes, 2), c_int32_t)
    input%regions = c_null_ptr
    input%num_regions = 0
    options = umesh_triangulate_options_default()
    options%min_angle_deg = min_angle_deg
    options%max_area = max_area
    status = umesh_triangulate(c_loc(input), c_loc(options), c_loc(mesh))
  end function umesh_f_triangulate

  ! Renumbers the mesh's vertices by method (UMESH_ORDERING_*); permutation(i), if present,
  ! receives the old number of new vertex i (both from 1).
  function umesh_f_reorder(mesh, method, permutation) result(status)
    type(c_ptr), intent(in) :: mesh
    integer(c_int32_t), intent(in) :: method
    integer(c_int32_t), intent(out), optional, target :: permutation(:)
    integer(c_int) :: status
    integer(c_int32_t), allocatable, target :: perm(:)
    allocate (perm(max(umesh_mesh_num_vertices(mesh), 1)))
    perm = 0
    status = umesh_reorder(mesh, method, c_loc(perm))
    if (status == UMESH_OK .and. present(permutation)) then
      permutation = perm(1:size(permutation)) + 1
    end if
  end function umesh_f_reorder

  ! The bandwidth of the mesh's vertex graph in its current numbering.
  function umesh_f_mesh_bandwidth(mesh, bandwidth) result(status)
    type(c_ptr), intent(in) :: mesh
    integer(c_int32_t), intent(out), target :: bandwidth
    integer(c_int) :: status
    type(c_ptr), target :: graph
    type(umesh_csr), target :: view
    status = umesh_mesh_graph(mesh, UMESH_GRAPH_VERTEX, c_loc(graph))
    if (status /= UMESH_OK) return
    status = umesh_graph_view(graph, c_loc(view))
    if (status == UMESH_OK) status = umesh_graph_bandwidth(c_loc(view), c_null_ptr, c_loc(bandwidth))
    call umesh_graph_free(graph)
  end function umesh_f_mesh_bandwidth

  ! Partitions the mesh's triangles into num_parts parts (multilevel, 3% imbalance):
  ! part(t) receives triangle t's part, from 1 to num_parts. A part array shorter than the
  ! triangles gives UMESH_ERR_BUFFER_TOO_SMALL (the last error is then left as it was).
  function umesh_f_partition(mesh, num_parts, part) result(status)
    type(c_ptr), intent(in) :: mesh
    integer, intent(in) :: num_parts
    integer(c_int32_t), intent(out), target, contiguous :: part(:)
    integer(c_int) :: status
    if (size(part) < umesh_mesh_num_triangles(mesh)) then
      status = UMESH_ERR_BUFFER_TOO_SMALL
      return
    end if
    status = umesh_partition(mesh, int(num_parts, c_int32_t), c_null_ptr, c_loc(part))
    if (status == UMESH_OK) part = part + 1
  end function umesh_f_partition

  ! Reads a mesh file in an explicit format (UMESH_FORMAT_*), whatever the extension.
  function umesh_f_mesh_read_format(path, format, mesh) result(status)
    character(len=*), intent(in) :: path
    integer(c_int32_t), intent(in) :: format
    type(c_ptr), intent(out), target :: mesh
    integer(c_int) :: status
    character(kind=c_char), allocatable, target :: c(:)
    allocate (c(len_trim(path) + 1))
    c = to_c_string(path)
    status = umesh_mesh_read_format(c_loc(c), format, c_loc(mesh))
  end function umesh_f_mesh_read_format

  ! Writes a mesh file in an explicit format (UMESH_FORMAT_*), with its markers.
  function umesh_f_mesh_write_format(mesh, path, format) result(status)
    type(c_ptr), intent(in) :: mesh
    character(len=*), intent(in) :: path
    integer(c_int32_t), intent(in) :: format
    integer(c_int) :: status
    character(kind=c_char), allocatable, target :: c(:)
    allocate (c(len_trim(path) + 1))
    c = to_c_string(path)
    status = umesh_mesh_write_format(mesh, c_loc(c), format)
  end function umesh_f_mesh_write_format

  ! Welds the mesh in place: vertices closer than tolerance (0: equal positions) merged,
  ! collapsed and repeated triangles and unused vertices removed; merged receives the count of
  ! merged vertices when present.
  function umesh_f_mesh_weld(mesh, tolerance, merged) result(status)
    type(c_ptr), intent(in) :: mesh
    real(c_double), intent(in) :: tolerance
    integer, intent(out), optional :: merged
    integer(c_int) :: status
    type(umesh_weld_report), target :: report
    status = umesh_mesh_weld(mesh, tolerance, 1_c_int32_t, c_loc(report))
    if (status == UMESH_OK .and. present(merged)) merged = int(report%merged_vertices)
  end function umesh_f_mesh_weld

  ! Repairs the mesh in place with the defaults: non-manifold edges and vertices cut apart,
  ! components oriented consistently and outward.
  function umesh_f_mesh_repair(mesh, report) result(status)
    type(c_ptr), intent(in) :: mesh
    type(umesh_repair_report), intent(out), optional, target :: report
    integer(c_int) :: status
    type(umesh_repair_report), target :: r
    status = umesh_mesh_repair(mesh, c_null_ptr, c_loc(r))
    if (status == UMESH_OK .and. present(report)) report = r
  end function umesh_f_mesh_repair

  ! Quality statistics of the mesh's triangles.
  function umesh_f_mesh_quality(mesh, quality) result(status)
    type(c_ptr), intent(in) :: mesh
    type(umesh_quality), intent(out), target :: quality
    integer(c_int) :: status
    status = umesh_mesh_quality(mesh, c_loc(quality), c_null_ptr)
  end function umesh_f_mesh_quality

  ! A copy of the triangle markers (allocated with one per triangle; size 0 when the mesh has
  ! none).
  function umesh_f_mesh_triangle_markers(mesh, markers) result(status)
    type(c_ptr), intent(in) :: mesh
    integer(c_int32_t), allocatable, intent(out) :: markers(:)
    integer(c_int) :: status
    integer(c_int32_t), pointer :: view(:)
    type(c_ptr) :: p
    p = umesh_mesh_triangle_markers(mesh)
    status = UMESH_OK
    if (.not. c_associated(p)) then
      allocate (markers(0))
      return
    end if
    call c_f_pointer(p, view, [umesh_mesh_num_triangles(mesh)])
    markers = view
  end function umesh_f_mesh_triangle_markers

  ! The one-ring of vertex (from 1) in order around it: neighbours (from 1; one more than
  ! triangles on the boundary) and triangles (from 1), and whether it is on the boundary.
  function umesh_f_vertex_ring(mesh, vertex, vertices, triangles, boundary) result(status)
    type(c_ptr), intent(in) :: mesh
    integer, intent(in) :: vertex
    integer(c_int32_t), allocatable, intent(out) :: vertices(:), triangles(:)
    logical, intent(out) :: boundary
    integer(c_int) :: status
    type(c_ptr), target :: c
    integer(c_int32_t), target :: v(256), t(256), n, b
    status = umesh_mesh_connectivity(mesh, c_loc(c))
    if (status /= UMESH_OK) return
    status = umesh_connectivity_vertex_ring(c, int(vertex - 1, c_int32_t), c_loc(v), c_loc(t), 256_c_int32_t, &
                                            c_loc(n), c_loc(b))
    call umesh_connectivity_free(c)
    if (status /= UMESH_OK) return
    vertices = v(1:n + b) + 1
    triangles = t(1:n) + 1
    boundary = b /= 0
  end function umesh_f_vertex_ring

end module umesh
