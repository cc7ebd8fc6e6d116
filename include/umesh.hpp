// umesh: a header-only C++17 wrapper over umesh.h.
// SPDX-License-Identifier: MIT OR Apache-2.0
//
// umesh::Mesh and umesh::VoronoiDiagram own their handles (move-only); free functions mirror the
// C ones; failures throw umesh::Error carrying the status and the library's message. Arrays come
// in as std::vector (or pointer + count through the C API) and views come out as Span<T>, valid
// while the owning object lives unchanged.
#ifndef UMESH_HPP
#define UMESH_HPP

#include <umesh.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace umesh {

/// A failed umesh call: its status and message.
class Error : public std::runtime_error {
 public:
  Error(umesh_status status, const std::string &message) : std::runtime_error(message), status_(status) {}
  /// The C status code.
  umesh_status status() const noexcept { return status_; }

 private:
  umesh_status status_;
};

namespace detail {
inline void check(umesh_status s) {
  if (s != UMESH_OK) throw Error(s, umesh_last_error_message());
}
template <class T>
std::vector<T> copy(const T *data, std::size_t n) {
  return data ? std::vector<T>(data, data + n) : std::vector<T>();
}
}  // namespace detail

/// A read-only view of contiguous values owned by a umesh object.
template <class T>
class Span {
 public:
  Span(const T *data, std::size_t size) noexcept : data_(size ? data : nullptr), size_(size) {}
  const T *data() const noexcept { return data_; }
  std::size_t size() const noexcept { return size_; }
  bool empty() const noexcept { return size_ == 0; }
  const T &operator[](std::size_t i) const noexcept { return data_[i]; }
  const T *begin() const noexcept { return data_; }
  const T *end() const noexcept { return data_ + size_; }
  std::vector<T> to_vector() const { return std::vector<T>(begin(), end()); }

 private:
  const T *data_;
  std::size_t size_;
};

/// A triangle mesh (2D or 3D) owning its umesh_mesh handle.
class Mesh {
 public:
  /// Takes ownership of a handle from the C API (NULL makes an empty Mesh).
  explicit Mesh(umesh_mesh *handle = nullptr) noexcept : h_(handle) {}
  /// A mesh from coordinates (dim per vertex) and triangles (3 per triangle, 0-based).
  Mesh(int dim, const std::vector<double> &coords, const std::vector<int32_t> &triangles) {
    if (dim <= 0 || coords.size() % static_cast<std::size_t>(dim) != 0 || triangles.size() % 3 != 0)
      throw Error(UMESH_ERR_INVALID_ARGUMENT, "coords must hold dim values per vertex and triangles 3 per triangle");
    detail::check(umesh_mesh_new(dim, coords.data(), static_cast<int32_t>(coords.size() / static_cast<std::size_t>(dim)),
                                 triangles.data(), static_cast<int32_t>(triangles.size() / 3), &h_));
  }
  Mesh(const Mesh &) = delete;
  Mesh &operator=(const Mesh &) = delete;
  Mesh(Mesh &&o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
  Mesh &operator=(Mesh &&o) noexcept {
    if (this != &o) {
      umesh_mesh_free(h_);
      h_ = std::exchange(o.h_, nullptr);
    }
    return *this;
  }
  ~Mesh() { umesh_mesh_free(h_); }

  /// The handle, still owned by this Mesh.
  umesh_mesh *get() const noexcept { return h_; }
  /// Gives up ownership of the handle.
  umesh_mesh *release() noexcept { return std::exchange(h_, nullptr); }

  int dim() const noexcept { return umesh_mesh_dim(h_); }
  int num_vertices() const noexcept { return umesh_mesh_num_vertices(h_); }
  int num_triangles() const noexcept { return umesh_mesh_num_triangles(h_); }
  /// dim() values per vertex.
  Span<double> coords() const noexcept {
    return {umesh_mesh_coords(h_), static_cast<std::size_t>(dim()) * static_cast<std::size_t>(num_vertices())};
  }
  /// 3 vertex indices per triangle.
  Span<int32_t> triangles() const noexcept { return {umesh_mesh_triangles(h_), 3 * static_cast<std::size_t>(num_triangles())}; }
  /// The constrained edges of a mesh from triangulate(): 2 indices each.
  Span<int32_t> constrained_edges() const noexcept {
    return {umesh_mesh_constrained_edges(h_), 2 * static_cast<std::size_t>(umesh_mesh_num_constrained_edges(h_))};
  }
  /// The region attribute of each triangle of a mesh from triangulate() (empty otherwise).
  Span<double> triangle_attributes() const noexcept {
    const double *a = umesh_mesh_triangle_attributes(h_);
    return {a, a ? static_cast<std::size_t>(num_triangles()) : 0};
  }

  umesh_topology topology() const {
    umesh_topology t{};
    detail::check(umesh_mesh_topology(h_, &t));
    return t;
  }
  /// The point vertex repeats exactly, or -1 (meshes from delaunay()).
  int duplicate_of(int vertex) const {
    int32_t k = -1;
    detail::check(umesh_mesh_duplicate_of(h_, vertex, &k));
    return k;
  }
  void write(const std::string &path) const { detail::check(umesh_mesh_write(h_, path.c_str())); }
  /// Writes in an explicit format (UMESH_FORMAT_...), markers included where it has a place.
  void write(const std::string &path, umesh_format format) const {
    detail::check(umesh_mesh_write_format(h_, path.c_str(), format));
  }
  /// One marker per vertex, or empty.
  Span<int32_t> vertex_markers() const noexcept {
    const int32_t *m = umesh_mesh_vertex_markers(h_);
    return {m, m ? static_cast<std::size_t>(num_vertices()) : 0};
  }
  /// One marker per triangle (Gmsh physical tags, regions), or empty.
  Span<int32_t> triangle_markers() const noexcept {
    const int32_t *m = umesh_mesh_triangle_markers(h_);
    return {m, m ? static_cast<std::size_t>(num_triangles()) : 0};
  }
  /// Sets one marker per triangle (an empty vector removes them).
  void set_triangle_markers(const std::vector<int32_t> &markers) {
    detail::check(umesh_mesh_set_triangle_markers(h_, markers.empty() ? nullptr : markers.data(),
                                                  static_cast<int32_t>(markers.size())));
  }
  /// Merges vertices closer than tolerance (0: equal positions), removes collapsed and repeated
  /// triangles (and unused vertices when asked).
  umesh_weld_report weld(double tolerance = 0.0, bool remove_isolated = true) {
    umesh_weld_report r{};
    detail::check(umesh_mesh_weld(h_, tolerance, remove_isolated ? 1 : 0, &r));
    return r;
  }
  /// Cuts non-manifold edges and vertices apart, orients, turns closed components outward.
  umesh_repair_report repair(const umesh_repair_options &options = umesh_repair_options_default()) {
    umesh_repair_report r{};
    detail::check(umesh_mesh_repair(h_, &options, &r));
    return r;
  }
  /// Quality statistics; per_triangle (when given) receives 5 values per triangle.
  umesh_quality quality(std::vector<double> *per_triangle = nullptr) const {
    umesh_quality q{};
    if (per_triangle) per_triangle->assign(5 * static_cast<std::size_t>(num_triangles()), 0.0);
    detail::check(umesh_mesh_quality(h_, &q, per_triangle ? per_triangle->data() : nullptr));
    return q;
  }

  /// Adds a point to a Delaunay triangulation; returns its vertex (or the one it equals).
  int insert(double x, double y) {
    int32_t i = -1;
    detail::check(umesh_delaunay_insert(h_, x, y, &i));
    return i;
  }
  /// Flips edges until every interior edge is locally Delaunay; returns the flip count.
  int64_t make_delaunay() {
    int64_t flips = 0;
    detail::check(umesh_make_delaunay(h_, &flips));
    return flips;
  }
  /// Edges and triangles that break the Delaunay property (0 for a Delaunay triangulation).
  int delaunay_violations() const {
    int32_t v = 0;
    detail::check(umesh_check_delaunay(h_, &v));
    return v;
  }
  /// The hull of a Delaunay mesh, counter-clockwise.
  std::vector<int32_t> hull() const {
    std::vector<int32_t> h(static_cast<std::size_t>(num_vertices()));
    int32_t n = 0;
    detail::check(umesh_delaunay_hull(h_, h.data(), &n));
    h.resize(static_cast<std::size_t>(n));
    return h;
  }

  /// Where a point is: the triangle (-1 outside) and barycentric coordinates.
  struct Location {
    int triangle;
    double barycentric[3];
  };
  Location locate(double x, double y, int hint = -1) const {
    Location l{hint, {0, 0, 0}};
    int32_t t = hint;
    detail::check(umesh_locate(h_, x, y, &t, l.barycentric));
    l.triangle = t;
    return l;
  }
  std::vector<int32_t> nearest_neighbors() const {
    std::vector<int32_t> n(static_cast<std::size_t>(num_vertices()));
    detail::check(umesh_nearest_neighbors(h_, n.data()));
    return n;
  }
  /// The Euclidean minimum spanning tree, 2 indices per edge.
  std::vector<int32_t> euclidean_mst() const {
    std::vector<int32_t> e(2 * static_cast<std::size_t>(num_vertices() > 0 ? num_vertices() - 1 : 0));
    int32_t n = 0;
    detail::check(umesh_euclidean_mst(h_, e.data(), &n));
    e.resize(2 * static_cast<std::size_t>(n));
    return e;
  }
  std::vector<double> interpolate_linear(const std::vector<double> &values, const std::vector<double> &queries) const {
    std::vector<double> out(queries.size() / 2);
    detail::check(umesh_interpolate_linear(h_, values.data(), queries.data(), static_cast<int32_t>(out.size()), out.data()));
    return out;
  }
  std::vector<double> interpolate_natural(const std::vector<double> &values, const std::vector<double> &queries) const {
    std::vector<double> out(queries.size() / 2);
    detail::check(umesh_interpolate_natural(h_, values.data(), queries.data(), static_cast<int32_t>(out.size()), out.data()));
    return out;
  }
  /// The sorted angles of its triangles, radians.
  std::vector<double> angle_sequence() const {
    std::vector<double> a(3 * static_cast<std::size_t>(num_triangles()));
    detail::check(umesh_angle_sequence(h_, a.data()));
    return a;
  }

 private:
  umesh_mesh *h_;
};

/// Reads a mesh file (.off, .obj).
/// The half-edge connectivity of a mesh (a snapshot), owning its handle.
class Connectivity {
 public:
  explicit Connectivity(const Mesh &mesh) { detail::check(umesh_mesh_connectivity(mesh.get(), &h_)); }
  Connectivity(const Connectivity &) = delete;
  Connectivity &operator=(const Connectivity &) = delete;
  Connectivity(Connectivity &&o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
  Connectivity &operator=(Connectivity &&o) noexcept {
    if (this != &o) {
      umesh_connectivity_free(h_);
      h_ = std::exchange(o.h_, nullptr);
    }
    return *this;
  }
  ~Connectivity() { umesh_connectivity_free(h_); }
  /// A vertex's one-ring in order: neighbours (one more than triangles on the boundary) and
  /// triangles.
  struct Ring {
    std::vector<int32_t> vertices, triangles;
    bool boundary = false;
  };
  Ring ring(int vertex) const {
    Ring r;
    std::vector<int32_t> v(16), t(16);
    int32_t n = 0, b = 0;
    umesh_status s = umesh_connectivity_vertex_ring(h_, vertex, v.data(), t.data(), 16, &n, &b);
    if (s == UMESH_ERR_BUFFER_TOO_SMALL) {
      v.resize(static_cast<std::size_t>(n) + 1);
      t.resize(static_cast<std::size_t>(n) + 1);
      s = umesh_connectivity_vertex_ring(h_, vertex, v.data(), t.data(), n + 1, &n, &b);
    }
    detail::check(s);
    v.resize(static_cast<std::size_t>(n + b));
    t.resize(static_cast<std::size_t>(n));
    r.vertices = std::move(v);
    r.triangles = std::move(t);
    r.boundary = b != 0;
    return r;
  }
  /// The boundary loops as vertex lists.
  std::vector<std::vector<int32_t>> boundary_loops() const {
    umesh_lists *l = nullptr;
    detail::check(umesh_connectivity_boundary_loops(h_, &l));
    std::vector<std::vector<int32_t>> out(static_cast<std::size_t>(umesh_lists_count(l)));
    const int32_t *off = umesh_lists_offsets(l), *items = umesh_lists_items(l);
    for (std::size_t k = 0; k < out.size(); ++k) out[k].assign(items + off[k], items + off[k + 1]);
    umesh_lists_free(l);
    return out;
  }
  umesh_connectivity *get() const noexcept { return h_; }

 private:
  umesh_connectivity *h_ = nullptr;
};

/// Reads a mesh file in an explicit format.
inline Mesh read(const std::string &path, umesh_format format) {
  umesh_mesh *h = nullptr;
  detail::check(umesh_mesh_read_format(path.c_str(), format, &h));
  return Mesh(h);
}

inline Mesh read(const std::string &path) {
  umesh_mesh *h = nullptr;
  detail::check(umesh_mesh_read(path.c_str(), &h));
  return Mesh(h);
}

/// The Delaunay triangulation of x y pairs.
inline Mesh delaunay(const std::vector<double> &xy, const umesh_delaunay_options &options = umesh_delaunay_options_default()) {
  umesh_mesh *h = nullptr;
  detail::check(umesh_delaunay(xy.data(), static_cast<int32_t>(xy.size() / 2), &options, &h));
  return Mesh(h);
}

/// The farthest-point Delaunay triangulation of x y pairs.
inline Mesh farthest_delaunay(const std::vector<double> &xy) {
  umesh_mesh *h = nullptr;
  detail::check(umesh_farthest_delaunay(xy.data(), static_cast<int32_t>(xy.size() / 2), &h, nullptr));
  return Mesh(h);
}

/// The angle-optimal triangulation of a strictly convex polygon (UMESH_ANGLE_MAX_MIN or
/// UMESH_ANGLE_LEX_MIN).
inline Mesh optimal_angle_triangulation(const std::vector<double> &xy, int objective) {
  umesh_mesh *h = nullptr;
  detail::check(umesh_optimal_angle_triangulation(xy.data(), static_cast<int32_t>(xy.size() / 2), objective, &h));
  return Mesh(h);
}

/// The sharpest angle among three vertices of a strictly convex polygon.
struct SharpestAngle {
  int a, b, c;
  double angle;
};
inline SharpestAngle sharpest_angle(const std::vector<double> &xy) {
  int32_t a = 0, b = 0, c = 0;
  double t = 0;
  detail::check(umesh_sharpest_angle(xy.data(), static_cast<int32_t>(xy.size() / 2), &a, &b, &c, &t));
  return {a, b, c, t};
}

/// The convex hull of x y pairs, counter-clockwise.
inline std::vector<int32_t> convex_hull(const std::vector<double> &xy, bool include_collinear = false) {
  std::vector<int32_t> h(xy.size() / 2);
  int32_t n = 0;
  detail::check(umesh_convex_hull(xy.data(), static_cast<int32_t>(h.size()), include_collinear ? 1 : 0, h.data(), &n));
  h.resize(static_cast<std::size_t>(n));
  return h;
}

/// -1, 0 or 1 as sorted angle sequence a is lexicographically below, equal to or above b.
inline int compare_angle_sequences(const std::vector<double> &a, const std::vector<double> &b) {
  int32_t r = 0;
  detail::check(umesh_compare_angle_sequences(a.data(), static_cast<int32_t>(a.size()), b.data(), static_cast<int32_t>(b.size()), &r));
  return r;
}

/// A planar straight-line graph held in vectors.
struct Pslg {
  std::vector<double> points;          // x y pairs
  std::vector<int32_t> segments;       // index pairs
  std::vector<int32_t> segment_markers;  // empty, or one per segment
  std::vector<int32_t> point_markers;    // empty, or one per point
  std::vector<double> holes;           // x y pairs
  std::vector<double> regions;         // x y attribute max_area quadruples
};

/// The constrained Delaunay triangulation of a graph.
inline Mesh triangulate(const Pslg &g, const umesh_triangulate_options &options = umesh_triangulate_options_default()) {
  umesh_pslg p{};
  p.points = g.points.data();
  p.num_points = static_cast<int32_t>(g.points.size() / 2);
  p.segments = g.segments.data();
  p.num_segments = static_cast<int32_t>(g.segments.size() / 2);
  p.segment_markers = g.segment_markers.empty() ? nullptr : g.segment_markers.data();
  p.point_markers = g.point_markers.empty() ? nullptr : g.point_markers.data();
  p.holes = g.holes.data();
  p.num_holes = static_cast<int32_t>(g.holes.size() / 2);
  p.regions = g.regions.data();
  p.num_regions = static_cast<int32_t>(g.regions.size() / 4);
  umesh_mesh *h = nullptr;
  detail::check(umesh_triangulate(&p, &options, &h));
  return Mesh(h);
}

/// Refines an existing planar mesh: max_area holds one bound per triangle (empty: none; <= 0:
/// none there), options as for triangulate. Throws with UMESH_ERR_LIMIT when the point budget
/// stops it (the partial mesh is released).
inline Mesh refine(const Mesh &mesh, const std::vector<double> &max_area,
                   const umesh_triangulate_options &options = umesh_triangulate_options_default()) {
  if (!max_area.empty() && max_area.size() != static_cast<std::size_t>(mesh.num_triangles()))
    throw Error(UMESH_ERR_INVALID_ARGUMENT, "max_area must hold one value per triangle");
  umesh_mesh *h = nullptr;
  umesh_status s = umesh_refine(mesh.get(), max_area.empty() ? nullptr : max_area.data(), &options, &h);
  Mesh result(h);
  detail::check(s);
  return result;
}

/// Meshes a Selig .dat airfoil in a far-field box, graded (markers 1 on the airfoil, 2 on the
/// box).
inline Mesh airfoil_mesh(const std::string &path, const umesh_airfoil_options &options = umesh_airfoil_options_default()) {
  umesh_mesh *h = nullptr;
  umesh_status s = umesh_airfoil_mesh(path.c_str(), &options, &h);
  Mesh result(h);
  detail::check(s);
  return result;
}

/// Reads a Triangle .poly file into a Pslg.
inline Pslg read_poly(const std::string &path) {
  umesh_pslg_file *f = nullptr;
  detail::check(umesh_pslg_read(path.c_str(), &f));
  const umesh_pslg *p = umesh_pslg_file_view(f);
  Pslg g;
  const auto np = static_cast<std::size_t>(p->num_points), ns = static_cast<std::size_t>(p->num_segments);
  g.points = detail::copy(p->points, 2 * np);
  g.segments = detail::copy(p->segments, 2 * ns);
  g.segment_markers = detail::copy(p->segment_markers, ns);
  g.point_markers = detail::copy(p->point_markers, np);
  g.holes = detail::copy(p->holes, 2 * static_cast<std::size_t>(p->num_holes));
  g.regions = detail::copy(p->regions, 4 * static_cast<std::size_t>(p->num_regions));
  umesh_pslg_file_free(f);
  return g;
}

/// A Voronoi diagram owning its handle.
class VoronoiDiagram {
 public:
  explicit VoronoiDiagram(umesh_voronoi_diagram *h = nullptr) noexcept : h_(h) {}
  VoronoiDiagram(const VoronoiDiagram &) = delete;
  VoronoiDiagram &operator=(const VoronoiDiagram &) = delete;
  VoronoiDiagram(VoronoiDiagram &&o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
  VoronoiDiagram &operator=(VoronoiDiagram &&o) noexcept {
    if (this != &o) {
      umesh_voronoi_free(h_);
      h_ = std::exchange(o.h_, nullptr);
    }
    return *this;
  }
  ~VoronoiDiagram() { umesh_voronoi_free(h_); }

  /// x y per vertex.
  Span<double> vertices() const noexcept { return {umesh_voronoi_vertices(h_), 2 * static_cast<std::size_t>(umesh_voronoi_num_vertices(h_))}; }
  /// site a, site b, from vertex, to vertex (-1 for a ray) per edge.
  Span<int32_t> edges() const noexcept { return {umesh_voronoi_edges(h_), 4 * static_cast<std::size_t>(umesh_voronoi_num_edges(h_))}; }
  /// A ray's unit direction per edge ((0, 0) for finite edges).
  Span<double> ray_directions() const noexcept {
    return {umesh_voronoi_ray_directions(h_), 2 * static_cast<std::size_t>(umesh_voronoi_num_edges(h_))};
  }
  /// The vertex indices of site i's cell, counter-clockwise.
  Span<int32_t> cell(int site) const noexcept {
    const int32_t *off = umesh_voronoi_cell_offsets(h_);
    const int32_t *cells = umesh_voronoi_cell_vertices(h_);
    return {cells ? cells + off[site] : nullptr, static_cast<std::size_t>(off[site + 1] - off[site])};
  }
  umesh_voronoi_diagram *get() const noexcept { return h_; }

 private:
  umesh_voronoi_diagram *h_;
};

/// The Voronoi diagram of x y pairs, optionally clipped (see umesh_voronoi_options).
inline VoronoiDiagram voronoi(const std::vector<double> &xy, const umesh_voronoi_options &options = umesh_voronoi_options_default()) {
  umesh_voronoi_diagram *h = nullptr;
  detail::check(umesh_voronoi(xy.data(), static_cast<int32_t>(xy.size() / 2), &options, &h));
  return VoronoiDiagram(h);
}

/// The farthest-point Voronoi diagram of x y pairs.
inline VoronoiDiagram farthest_voronoi(const std::vector<double> &xy) {
  umesh_voronoi_diagram *h = nullptr;
  detail::check(umesh_farthest_voronoi(xy.data(), static_cast<int32_t>(xy.size() / 2), &h));
  return VoronoiDiagram(h);
}

/// A simplified copy of a mesh (see umesh_simplify_options; a stop criterion is needed).
inline Mesh simplify(const Mesh &mesh, const umesh_simplify_options &options) {
  umesh_mesh *out = nullptr;
  detail::check(umesh_simplify(mesh.get(), &options, &out));
  return Mesh(out);
}

/// The vertex or dual graph of a mesh (UMESH_GRAPH_VERTEX / UMESH_GRAPH_DUAL), owning its
/// handle; view() is a umesh_csr for the graph functions (or METIS).
class Graph {
 public:
  Graph(const Mesh &mesh, int kind) { detail::check(umesh_mesh_graph(mesh.get(), kind, &h_)); }
  Graph(const Graph &) = delete;
  Graph &operator=(const Graph &) = delete;
  Graph(Graph &&o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
  Graph &operator=(Graph &&o) noexcept {
    if (this != &o) {
      umesh_graph_free(h_);
      h_ = std::exchange(o.h_, nullptr);
    }
    return *this;
  }
  ~Graph() { umesh_graph_free(h_); }
  umesh_csr view() const {
    umesh_csr c{};
    detail::check(umesh_graph_view(h_, &c));
    return c;
  }
  int num_vertices() const { return view().num_vertices; }

 private:
  umesh_graph *h_ = nullptr;
};

/// Renumbers a mesh's vertices (and triangles) by a UMESH_ORDERING_* method; returns the
/// vertex permutation, new->old.
inline std::vector<int32_t> reorder(Mesh &mesh, umesh_ordering method = UMESH_ORDERING_REVERSE_CUTHILL_MCKEE) {
  std::vector<int32_t> perm(static_cast<std::size_t>(mesh.num_vertices()));
  detail::check(umesh_reorder(mesh.get(), method, perm.data()));
  return perm;
}

/// An ordering (new->old) of a caller's graph; coords (dim per vertex) for Hilbert only.
inline std::vector<int32_t> order(const umesh_csr &graph, umesh_ordering method, const std::vector<double> &coords = {},
                                  int dim = 0) {
  std::vector<int32_t> perm(static_cast<std::size_t>(graph.num_vertices > 0 ? graph.num_vertices : 0));
  detail::check(umesh_graph_order(&graph, method, coords.empty() ? nullptr : coords.data(), dim, perm.data()));
  return perm;
}

/// Bandwidth, profile and the edges outside `band` of a graph numbered by perm (empty: as is).
inline umesh_ordering_metrics ordering_metrics(const umesh_csr &graph, const std::vector<int32_t> &perm = {},
                                               int32_t band = 0) {
  umesh_ordering_metrics m{};
  detail::check(umesh_graph_ordering_metrics(&graph, perm.empty() ? nullptr : perm.data(), band, &m));
  return m;
}

/// Each triangle's part (or each vertex's, with options.vertices = 1), 0..num_parts-1.
inline std::vector<int32_t> partition(const Mesh &mesh, int num_parts,
                                      const umesh_partition_options &options = umesh_partition_options_default()) {
  std::size_t n = static_cast<std::size_t>(options.vertices ? mesh.num_vertices() : mesh.num_triangles());
  std::vector<int32_t> part(n);
  detail::check(umesh_partition(mesh.get(), num_parts, &options, part.data()));
  return part;
}

/// Each vertex's part of a caller's graph; coords (dim per vertex) for the geometric methods.
inline std::vector<int32_t> partition(const umesh_csr &graph, int num_parts,
                                      const umesh_partition_options &options = umesh_partition_options_default(),
                                      const std::vector<double> &coords = {}, int dim = 0) {
  std::vector<int32_t> part(static_cast<std::size_t>(graph.num_vertices > 0 ? graph.num_vertices : 0));
  detail::check(umesh_graph_partition(&graph, num_parts, &options, coords.empty() ? nullptr : coords.data(), dim,
                                      part.data()));
  return part;
}

/// Cut, communication volume, balance and connectivity of a partition of a graph.
inline umesh_partition_metrics partition_metrics(const umesh_csr &graph, int num_parts, const std::vector<int32_t> &part) {
  umesh_partition_metrics m{};
  detail::check(umesh_graph_partition_metrics(&graph, num_parts, part.data(), &m));
  return m;
}

/// The communication rounds of a partition, owning its handle.
class Schedule {
 public:
  Schedule(const umesh_csr &graph, int num_parts, const std::vector<int32_t> &part) {
    detail::check(umesh_schedule_new(&graph, num_parts, part.data(), &h_));
  }
  Schedule(const Schedule &) = delete;
  Schedule &operator=(const Schedule &) = delete;
  Schedule(Schedule &&o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
  Schedule &operator=(Schedule &&o) noexcept {
    if (this != &o) {
      umesh_schedule_free(h_);
      h_ = std::exchange(o.h_, nullptr);
    }
    return *this;
  }
  ~Schedule() { umesh_schedule_free(h_); }
  int num_rounds() const noexcept { return umesh_schedule_num_rounds(h_); }
  int max_degree() const noexcept { return umesh_schedule_max_degree(h_); }
  /// The part `part` exchanges with in `round`, or -1.
  int partner(int round, int part) const noexcept { return umesh_schedule_partner(h_, round, part); }
  double exchange_time(double latency, double inverse_bandwidth) const noexcept {
    return umesh_schedule_exchange_time(h_, latency, inverse_bandwidth);
  }

 private:
  umesh_schedule *h_ = nullptr;
};

/// The library's version, "MAJOR.MINOR.PATCH".
inline std::string version() { return umesh_version_string(); }

}  // namespace umesh

#endif
