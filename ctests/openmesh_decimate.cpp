// umesh_simplify against OpenMesh's Decimater with ModQuadric on the same inputs and targets,
// measured by one metric written here: sampled symmetric Hausdorff and RMS distances between
// the input and the result (points on each surface to the nearest triangle of the other),
// relative to the input's bounding-box diagonal. OpenMesh also reads umesh's result back and
// must accept every face (its half-edge structure rejects non-manifold ones).
#include <umesh.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;
using V3 = std::array<double, 3>;

static int failures = 0;

struct Soup {
  std::vector<V3> p;
  std::vector<std::array<int, 3>> t;
};

static V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
static double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The squared distance from p to triangle abc (Ericson's closest-point regions).
static double dist2(V3 p, V3 a, V3 b, V3 c) {
  V3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  double d1 = dot(ab, ap), d2 = dot(ac, ap);
  auto at = [&](V3 q) { V3 d = sub(p, q); return dot(d, d); };
  if (d1 <= 0 && d2 <= 0) return at(a);
  V3 bp = sub(p, b);
  double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return at(b);
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    double v = d1 / (d1 - d3);
    return at({a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2]});
  }
  V3 cp = sub(p, c);
  double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return at(c);
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    double w = d2 / (d2 - d6);
    return at({a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2]});
  }
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    V3 bc = sub(c, b);
    return at({b[0] + w * bc[0], b[1] + w * bc[1], b[2] + w * bc[2]});
  }
  double den = 1 / (va + vb + vc), v = vb * den, w = vc * den;
  return at({a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w});
}

// Points on every triangle: its corners' midpoints and centroid (so each face is sampled).
static std::vector<V3> samples(const Soup &s) {
  std::vector<V3> out;
  for (auto &t : s.t) {
    V3 a = s.p[t[0]], b = s.p[t[1]], c = s.p[t[2]];
    out.push_back({(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3});
    out.push_back({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2});
    out.push_back(a);
  }
  return out;
}

// Max and RMS of the distances from the points to the surface, with a uniform grid of
// triangle boxes searched in growing shells.
static std::pair<double, double> one_sided(const std::vector<V3> &pts, const Soup &s) {
  V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (auto &p : s.p)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  int n = std::max(1, (int)std::cbrt((double)s.t.size() / 2));
  double cell = 0;
  for (int a = 0; a < 3; ++a) cell = std::max(cell, (hi[a] - lo[a]) / n);
  cell = cell > 0 ? cell : 1;
  int dims[3];
  for (int a = 0; a < 3; ++a) dims[a] = std::max(1, (int)std::ceil((hi[a] - lo[a]) / cell) + 1);
  std::vector<std::vector<int>> grid((size_t)dims[0] * dims[1] * dims[2]);
  auto idx = [&](int i, int j, int k) { return ((size_t)k * dims[1] + j) * dims[0] + i; };
  auto coord = [&](double x, int a) { return std::clamp((int)((x - lo[a]) / cell), 0, dims[a] - 1); };
  for (int t = 0; t < (int)s.t.size(); ++t) {
    int mn[3], mx[3];
    for (int a = 0; a < 3; ++a) {
      double l = std::min({s.p[s.t[t][0]][a], s.p[s.t[t][1]][a], s.p[s.t[t][2]][a]});
      double h = std::max({s.p[s.t[t][0]][a], s.p[s.t[t][1]][a], s.p[s.t[t][2]][a]});
      mn[a] = coord(l, a), mx[a] = coord(h, a);
    }
    for (int k = mn[2]; k <= mx[2]; ++k)
      for (int j = mn[1]; j <= mx[1]; ++j)
        for (int i = mn[0]; i <= mx[0]; ++i) grid[idx(i, j, k)].push_back(t);
  }
  double mx = 0, sum = 0;
  for (auto &p : pts) {
    int c[3] = {coord(p[0], 0), coord(p[1], 1), coord(p[2], 2)};
    double best = 1e300;
    for (int r = 0;; ++r) {
      for (int k = c[2] - r; k <= c[2] + r; ++k)
        for (int j = c[1] - r; j <= c[1] + r; ++j)
          for (int i = c[0] - r; i <= c[0] + r; ++i) {
            if (i < 0 || j < 0 || k < 0 || i >= dims[0] || j >= dims[1] || k >= dims[2]) continue;
            if (std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) != r) continue;
            for (int t : grid[idx(i, j, k)]) best = std::min(best, dist2(p, s.p[s.t[t][0]], s.p[s.t[t][1]], s.p[s.t[t][2]]));
          }
      // Every triangle within r cells has been seen: stop once the best is closer than that.
      if (best <= std::pow(r * cell, 2) || r > dims[0] + dims[1] + dims[2]) break;
    }
    mx = std::max(mx, best);
    sum += best;
  }
  return {std::sqrt(mx), std::sqrt(sum / std::max<size_t>(1, pts.size()))};
}

struct Error2 {
  double hausdorff, rms;
};

static Error2 compare(const Soup &a, const Soup &b, double diag) {
  auto [h1, r1] = one_sided(samples(a), b);
  auto [h2, r2] = one_sided(samples(b), a);
  return {std::max(h1, h2) / diag, std::max(r1, r2) / diag};
}

static Soup from_umesh(const umesh_mesh *m) {
  Soup s;
  const double *c = umesh_mesh_coords(m);
  const int32_t *t = umesh_mesh_triangles(m);
  for (int v = 0; v < umesh_mesh_num_vertices(m); ++v) s.p.push_back({c[3 * v], c[3 * v + 1], c[3 * v + 2]});
  for (int i = 0; i < umesh_mesh_num_triangles(m); ++i) s.t.push_back({t[3 * i], t[3 * i + 1], t[3 * i + 2]});
  return s;
}

static Soup from_openmesh(OMesh &m) {
  Soup s;
  for (auto v : m.vertices()) {
    auto p = m.point(v);
    s.p.push_back({p[0], p[1], p[2]});
  }
  for (auto f : m.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : m.fv_range(f)) t[k++] = v.idx();
    s.t.push_back(t);
  }
  return s;
}

int main(int argc, char **argv) {
  if (argc < 2) return 2;
  for (const char *name : {"fandisk", "spot", "rocker-arm"}) {
    std::string path = std::string(argv[1]) + "/meshes/" + name + ".obj";
    umesh_mesh *in = nullptr;
    if (umesh_mesh_read(path.c_str(), &in) != UMESH_OK) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), umesh_last_error_message());
      return 1;
    }
    Soup original = from_umesh(in);
    V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (auto &p : original.p)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    double diag = std::sqrt(dot(sub(hi, lo), sub(hi, lo)));
    for (double ratio : {0.1, 0.02}) {
      int target = (int)std::ceil(ratio * umesh_mesh_num_triangles(in));
      umesh_simplify_options o = umesh_simplify_options_default();
      o.target_triangles = target;
      umesh_mesh *out = nullptr;
      if (umesh_simplify(in, &o, &out) != UMESH_OK) {
        std::fprintf(stderr, "%s: %s\n", name, umesh_last_error_message());
        ++failures;
        continue;
      }
      Soup ours = from_umesh(out);
      OMesh om;
      OpenMesh::IO::read_mesh(om, path);
      OpenMesh::Decimater::DecimaterT<OMesh> dec(om);
      OpenMesh::Decimater::ModQuadricT<OMesh>::Handle quadric;
      dec.add(quadric);
      dec.initialize();
      dec.decimate_to_faces(0, (size_t)target);
      om.garbage_collection();
      Soup theirs = from_openmesh(om);
      Error2 eu = compare(original, ours, diag), eo = compare(original, theirs, diag);
      std::printf("%-11s %4.0f%%: umesh %6zu triangles Hausdorff %.4f%% RMS %.5f%% | OpenMesh %6zu triangles Hausdorff %.4f%% RMS %.5f%%\n",
                  name, 100 * ratio, ours.t.size(), 100 * eu.hausdorff, 100 * eu.rms, theirs.t.size(),
                  100 * eo.hausdorff, 100 * eo.rms);
      if (eu.hausdorff > eo.hausdorff || eu.rms > eo.rms) {
        ++failures;
        std::fprintf(stderr, "FAILED %s at %.0f%%: umesh's error is larger than OpenMesh's\n", name, 100 * ratio);
      }
      // OpenMesh reads umesh's result and accepts every face.
      std::string file = std::string(argc > 2 ? argv[2] : ".") + "/" + name + "-simplified.obj";
      umesh_mesh_write(out, file.c_str());
      OMesh back;
      OpenMesh::IO::read_mesh(back, file);
      if ((int)back.n_faces() != umesh_mesh_num_triangles(out) || (int)back.n_vertices() != umesh_mesh_num_vertices(out)) {
        ++failures;
        std::fprintf(stderr, "FAILED %s: OpenMesh read %zu faces and %zu vertices of %d and %d\n", name, back.n_faces(),
                     back.n_vertices(), umesh_mesh_num_triangles(out), umesh_mesh_num_vertices(out));
      }
      umesh_mesh_free(out);
    }
    umesh_mesh_free(in);
  }
  std::printf("%d failures\n", failures);
  return failures != 0;
}
