//! Distances between surfaces for the simplification benchmark: points sampled on each
//! triangle (centroid, an edge midpoint, a corner) and their distance to the nearest triangle
//! of the other surface, found through a uniform grid of triangle boxes.

use umesh::TriMesh;

type P = [f64; 3];

fn sub(a: P, b: P) -> P {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: P, b: P) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: P, b: P) -> P {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The squared distance from p to triangle abc (closest-point regions).
fn dist2(p: P, a: P, b: P, c: P) -> f64 {
    let (ab, ac, ap) = (sub(b, a), sub(c, a), sub(p, a));
    let at = |q: P| dot(sub(p, q), sub(p, q));
    let (d1, d2) = (dot(ab, ap), dot(ac, ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return at(a);
    }
    let bp = sub(p, b);
    let (d3, d4) = (dot(ab, bp), dot(ac, bp));
    if d3 >= 0.0 && d4 <= d3 {
        return at(b);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return at([a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2]]);
    }
    let cp = sub(p, c);
    let (d5, d6) = (dot(ab, cp), dot(ac, cp));
    if d6 >= 0.0 && d5 <= d6 {
        return at(c);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return at([a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2]]);
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        let bc = sub(c, b);
        return at([b[0] + w * bc[0], b[1] + w * bc[1], b[2] + w * bc[2]]);
    }
    let den = 1.0 / (va + vb + vc);
    let (v, w) = (vb * den, vc * den);
    at([
        a[0] + ab[0] * v + ac[0] * w,
        a[1] + ab[1] * v + ac[1] * w,
        a[2] + ab[2] * v + ac[2] * w,
    ])
}

/// A triangle surface with a grid for nearest-triangle queries.
pub struct Surface {
    pub p: Vec<P>,
    pub t: Vec<[u32; 3]>,
    lo: P,
    cell: f64,
    dims: [usize; 3],
    grid: Vec<Vec<u32>>,
    pub diag: f64,
}

impl Surface {
    pub fn new(m: &TriMesh) -> Self {
        let p: Vec<P> = (0..m.num_vertices()).map(|v| m.point3(v)).collect();
        let t = m.triangles().to_vec();
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for q in &p {
            for a in 0..3 {
                lo[a] = lo[a].min(q[a]);
                hi[a] = hi[a].max(q[a]);
            }
        }
        let diag = dot(sub(hi, lo), sub(hi, lo)).sqrt();
        let n = ((t.len() as f64 / 2.0).cbrt() as usize).max(1);
        let cell = (0..3)
            .map(|a| (hi[a] - lo[a]) / n as f64)
            .fold(0.0, f64::max)
            .max(1e-300);
        let dims = [0, 1, 2].map(|a| (((hi[a] - lo[a]) / cell).ceil() as usize + 1).max(1));
        let mut grid = vec![Vec::new(); dims[0] * dims[1] * dims[2]];
        let coord = |x: f64, a: usize| (((x - lo[a]) / cell) as usize).min(dims[a] - 1);
        for (i, tri) in t.iter().enumerate() {
            let mut mn = [0; 3];
            let mut mx = [0; 3];
            for a in 0..3 {
                let vals = tri.map(|v| p[v as usize][a]);
                mn[a] = coord(vals.iter().copied().fold(f64::INFINITY, f64::min), a);
                mx[a] = coord(vals.iter().copied().fold(f64::NEG_INFINITY, f64::max), a);
            }
            for k in mn[2]..=mx[2] {
                for j in mn[1]..=mx[1] {
                    for ii in mn[0]..=mx[0] {
                        grid[(k * dims[1] + j) * dims[0] + ii].push(i as u32);
                    }
                }
            }
        }
        Surface {
            p,
            t,
            lo,
            cell,
            dims,
            grid,
            diag,
        }
    }

    /// The nearest triangle to q and its squared distance.
    pub fn nearest(&self, q: P) -> (u32, f64) {
        let c = [0, 1, 2]
            .map(|a| (((q[a] - self.lo[a]) / self.cell).max(0.0) as usize).min(self.dims[a] - 1));
        let mut best = (u32::MAX, f64::INFINITY);
        let limit = self.dims.iter().sum::<usize>();
        for r in 0..=limit {
            for k in c[2].saturating_sub(r)..=(c[2] + r).min(self.dims[2] - 1) {
                for j in c[1].saturating_sub(r)..=(c[1] + r).min(self.dims[1] - 1) {
                    for i in c[0].saturating_sub(r)..=(c[0] + r).min(self.dims[0] - 1) {
                        let ring = i.abs_diff(c[0]).max(j.abs_diff(c[1])).max(k.abs_diff(c[2]));
                        if ring != r {
                            continue;
                        }
                        for &t in &self.grid[(k * self.dims[1] + j) * self.dims[0] + i] {
                            let [a, b, cc] = self.t[t as usize].map(|v| self.p[v as usize]);
                            let d = dist2(q, a, b, cc);
                            if d < best.1 {
                                best = (t, d);
                            }
                        }
                    }
                }
            }
            if best.1 <= (r as f64 * self.cell).powi(2) {
                break;
            }
        }
        best
    }

    fn samples(&self) -> Vec<P> {
        let mut s = Vec::with_capacity(3 * self.t.len());
        for tri in &self.t {
            let [a, b, c] = tri.map(|v| self.p[v as usize]);
            s.push([
                (a[0] + b[0] + c[0]) / 3.0,
                (a[1] + b[1] + c[1]) / 3.0,
                (a[2] + b[2] + c[2]) / 3.0,
            ]);
            s.push([
                (a[0] + b[0]) / 2.0,
                (a[1] + b[1]) / 2.0,
                (a[2] + b[2]) / 2.0,
            ]);
            s.push(a);
        }
        s
    }

    fn normal(&self, t: u32) -> P {
        let [a, b, c] = self.t[t as usize].map(|v| self.p[v as usize]);
        cross(sub(b, a), sub(c, a))
    }

    /// The smallest angle of any triangle, degrees.
    pub fn min_angle_deg(&self) -> f64 {
        let mut m = 180.0f64;
        for tri in &self.t {
            let p = tri.map(|v| self.p[v as usize]);
            for i in 0..3 {
                let (u, w) = (sub(p[(i + 1) % 3], p[i]), sub(p[(i + 2) % 3], p[i]));
                let c = dot(u, w) / (dot(u, u) * dot(w, w)).sqrt();
                m = m.min(c.clamp(-1.0, 1.0).acos().to_degrees());
            }
        }
        m
    }

    /// Triangles of `other` facing against the triangle of this surface nearest their centroid.
    pub fn inverted(&self, other: &Surface) -> usize {
        other
            .t
            .iter()
            .enumerate()
            .filter(|(i, tri)| {
                let [a, b, c] = tri.map(|v| other.p[v as usize]);
                let centroid = [
                    (a[0] + b[0] + c[0]) / 3.0,
                    (a[1] + b[1] + c[1]) / 3.0,
                    (a[2] + b[2] + c[2]) / 3.0,
                ];
                let (t, _) = self.nearest(centroid);
                dot(self.normal(t), other.normal(*i as u32)) < 0.0
            })
            .count()
    }
}

/// Symmetric errors relative to `a`'s bounding-box diagonal.
pub struct Comparison {
    pub hausdorff: f64,
    pub rms: f64,
}

pub fn compare(a: &Surface, b: &Surface) -> Comparison {
    let one = |from: &Surface, to: &Surface| {
        let s = from.samples();
        let (mut mx, mut sum) = (0.0f64, 0.0);
        for q in &s {
            let d = to.nearest(*q).1;
            mx = mx.max(d);
            sum += d;
        }
        (mx.sqrt(), (sum / s.len().max(1) as f64).sqrt())
    };
    let (h1, r1) = one(a, b);
    let (h2, r2) = one(b, a);
    Comparison {
        hausdorff: h1.max(h2) / a.diag,
        rms: r1.max(r2) / a.diag,
    }
}
