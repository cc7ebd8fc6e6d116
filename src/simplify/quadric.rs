//! Error quadrics (Garland and Heckbert, 1997): the sum of squared distances to a set of
//! planes, as a symmetric 4 x 4 form stored in ten numbers.

/// `Q(p) = p^T A p + 2 b.p + c` for `A` symmetric 3 x 3.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Quadric {
    /// a00 a01 a02 a11 a12 a22
    a: [f64; 6],
    b: [f64; 3],
    c: f64,
}

impl Quadric {
    /// The squared distance to the plane through `p` with unit normal `n`, times `weight`.
    pub fn plane(n: [f64; 3], p: [f64; 3], weight: f64) -> Self {
        let d = -(n[0] * p[0] + n[1] * p[1] + n[2] * p[2]);
        let w = weight;
        Quadric {
            a: [
                w * n[0] * n[0],
                w * n[0] * n[1],
                w * n[0] * n[2],
                w * n[1] * n[1],
                w * n[1] * n[2],
                w * n[2] * n[2],
            ],
            b: [w * d * n[0], w * d * n[1], w * d * n[2]],
            c: w * d * d,
        }
    }

    /// The sum of two quadrics.
    pub fn add(&self, o: &Quadric) -> Quadric {
        let mut q = *self;
        for i in 0..6 {
            q.a[i] += o.a[i];
        }
        for i in 0..3 {
            q.b[i] += o.b[i];
        }
        q.c += o.c;
        q
    }

    /// The quadric times `w`.
    pub fn scaled(&self, w: f64) -> Quadric {
        Quadric {
            a: self.a.map(|x| w * x),
            b: self.b.map(|x| w * x),
            c: w * self.c,
        }
    }

    /// The error at `p` (never negative).
    pub fn eval(&self, p: [f64; 3]) -> f64 {
        let [a00, a01, a02, a11, a12, a22] = self.a;
        let (x, y, z) = (p[0], p[1], p[2]);
        let v = a00 * x * x
            + a11 * y * y
            + a22 * z * z
            + 2.0 * (a01 * x * y + a02 * x * z + a12 * y * z)
            + 2.0 * (self.b[0] * x + self.b[1] * y + self.b[2] * z)
            + self.c;
        v.max(0.0)
    }

    /// The errors at four points at once, each exactly as [`eval`](Self::eval) finds it: the
    /// same operations in the same order, lane by lane, which the compiler may run two lanes
    /// to an instruction.
    pub fn eval4(&self, p: [[f64; 3]; 4]) -> [f64; 4] {
        let [a00, a01, a02, a11, a12, a22] = self.a;
        let [b0, b1, b2] = self.b;
        let (x, y, z) = (p.map(|p| p[0]), p.map(|p| p[1]), p.map(|p| p[2]));
        let mut out = [0.0; 4];
        for i in 0..4 {
            let (x, y, z) = (x[i], y[i], z[i]);
            let v = a00 * x * x
                + a11 * y * y
                + a22 * z * z
                + 2.0 * (a01 * x * y + a02 * x * z + a12 * y * z)
                + 2.0 * (b0 * x + b1 * y + b2 * z)
                + self.c;
            out[i] = v.max(0.0);
        }
        out
    }

    /// The point of least error, when `A` is well conditioned: `A p = -b` by Cramer's rule,
    /// refused when the determinant is small against the matrix's scale (a plane or a line of
    /// minimisers, where the caller picks a point on the edge instead).
    pub fn minimiser(&self) -> Option<[f64; 3]> {
        let [a00, a01, a02, a11, a12, a22] = self.a;
        let c00 = a11 * a22 - a12 * a12;
        let c01 = a02 * a12 - a01 * a22;
        let c02 = a01 * a12 - a02 * a11;
        let det = a00 * c00 + a01 * c01 + a02 * c02;
        let scale = (a00.abs() + a11.abs() + a22.abs()).powi(3);
        // False also for a NaN determinant, and for a zero matrix (scale 0).
        let well_conditioned = det.abs() > 1e-9 * scale;
        if !well_conditioned {
            return None;
        }
        let c11 = a00 * a22 - a02 * a02;
        let c12 = a01 * a02 - a00 * a12;
        let c22 = a00 * a11 - a01 * a01;
        let b = [-self.b[0], -self.b[1], -self.b[2]];
        let p = [
            (c00 * b[0] + c01 * b[1] + c02 * b[2]) / det,
            (c01 * b[0] + c11 * b[1] + c12 * b[2]) / det,
            (c02 * b[0] + c12 * b[1] + c22 * b[2]) / det,
        ];
        // One test for the three: an infinite or NaN coordinate makes the sum so (as does an
        // overflowing sum, and the caller then picks a point on the edge).
        (p[0] + p[1] + p[2]).is_finite().then_some(p)
    }

    /// The error at the minimiser `p` (never negative): there `A p = -b`, so the form
    /// reduces to `b.p + c`.
    pub fn eval_at_minimiser(&self, p: [f64; 3]) -> f64 {
        (self.b[0] * p[0] + self.b[1] * p[1] + self.b[2] * p[2] + self.c).max(0.0)
    }
}

/// Each vertex's error quadric (unit weights, for the error a collapse reports and the error
/// bound), kept only where it differs from the quadric that prices collapses: everywhere under
/// area weighting, else only at the vertices that hold a boundary or feature line's planes
/// (heavier in the pricing quadric). Elsewhere the two are the same sums, bit for bit.
#[derive(Debug)]
pub(super) enum ErrorQuadrics {
    /// One per vertex.
    All(Vec<Quadric>),
    /// The vertices whose error quadric differs.
    Lined(std::collections::HashMap<u32, Quadric>),
}

impl ErrorQuadrics {
    /// For `n` vertices; one per vertex when the pricing quadrics weigh planes otherwise.
    pub fn new(n: usize, all: bool) -> Self {
        if all {
            ErrorQuadrics::All(vec![Quadric::default(); n])
        } else {
            ErrorQuadrics::Lined(Default::default())
        }
    }

    /// Vertex `v`'s error quadric, where `pricing` is its pricing quadric and `lined` tells
    /// whether it holds a line's planes (only such a vertex has one of its own here).
    pub fn get<'a>(&'a self, v: u32, pricing: &'a Quadric, lined: bool) -> &'a Quadric {
        match self {
            ErrorQuadrics::All(q) => &q[v as usize],
            ErrorQuadrics::Lined(_) if !lined => pricing,
            ErrorQuadrics::Lined(m) => m.get(&v).unwrap_or(pricing),
        }
    }

    /// Adds a plane of the surface (a triangle's, unit weight, or a vertex's tangent plane),
    /// which the pricing quadric also gets (weighted).
    pub fn add_plane(&mut self, v: u32, plane: &Quadric) {
        if let ErrorQuadrics::All(q) = self {
            q[v as usize] = q[v as usize].add(plane);
        }
    }

    /// Adds a line's plane (unit weight) before the pricing quadric `pricing` gets it weighted:
    /// from here on the two differ.
    pub fn add_line(&mut self, v: u32, plane: &Quadric, pricing: &Quadric) {
        match self {
            ErrorQuadrics::All(q) => q[v as usize] = q[v as usize].add(plane),
            ErrorQuadrics::Lined(m) => {
                let q = m.entry(v).or_insert(*pricing);
                *q = q.add(plane);
            }
        }
    }

    /// `r` merges into `k`: their pricing quadrics (before the merge) and whether each holds a
    /// line's planes, as for [`ErrorQuadrics::get`]. Inline: after every collapse, and most
    /// often with nothing to do.
    #[inline]
    pub fn merge(
        &mut self,
        (k, qk, k_lined): (u32, &Quadric, bool),
        (r, qr, r_lined): (u32, &Quadric, bool),
    ) {
        match self {
            ErrorQuadrics::All(q) => q[k as usize] = q[k as usize].add(&q[r as usize]),
            ErrorQuadrics::Lined(_) if !(k_lined || r_lined) => {}
            ErrorQuadrics::Lined(_) => {
                let sum = self.get(k, qk, k_lined).add(self.get(r, qr, r_lined));
                if let ErrorQuadrics::Lined(m) = self {
                    m.remove(&r);
                    m.insert(k, sum);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Four errors at once are the errors one at a time, bit for bit.
    #[test]
    fn eval4_is_eval_lane_by_lane() {
        let q = Quadric::plane([0.6, 0.0, 0.8], [1.0, 2.0, 3.0], 1.5).add(&Quadric::plane(
            [0.0, 1.0, 0.0],
            [0.3, -2.0, 0.1],
            0.7,
        ));
        let p = [
            [0.1, 0.2, 0.3],
            [-1.5, 2.25, 1e3],
            [1e-9, -3.0, 7.5],
            [0.0; 3],
        ];
        let four = q.eval4(p);
        for i in 0..4 {
            assert_eq!(four[i].to_bits(), q.eval(p[i]).to_bits());
        }
    }

    /// Kept only where they differ, the error quadrics are those of a full record, bit for
    /// bit, through triangle planes, line planes (weighted ten times in the pricing quadric)
    /// and merges.
    #[test]
    fn sparse_error_quadrics_match_a_full_record() {
        let mut seed = 99u64;
        let mut rand = move || crate::test_rng::lcg(&mut seed);
        let n = 40;
        let mut plane = || {
            let v = [rand() - 0.5, rand() - 0.5, rand() - 0.5];
            let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            Quadric::plane(v.map(|x| x / l), [rand(), rand(), rand()], 1.0)
        };
        let mut pricing = vec![Quadric::default(); n];
        let mut lined = vec![false; n];
        let mut full = vec![Quadric::default(); n];
        let mut sparse = ErrorQuadrics::new(n, false);
        for v in 0..n {
            for _ in 0..3 {
                let p = plane();
                pricing[v] = pricing[v].add(&p);
                full[v] = full[v].add(&p);
                sparse.add_plane(v as u32, &p);
            }
        }
        for v in (0..n).step_by(5) {
            let p = plane();
            sparse.add_line(v as u32, &p, &pricing[v]);
            let mut heavy = p;
            for _ in 0..9 {
                heavy = heavy.add(&p);
            }
            pricing[v] = pricing[v].add(&heavy);
            full[v] = full[v].add(&p);
            lined[v] = true;
        }
        for (k, r) in [(0, 1), (2, 3), (5, 6), (7, 10), (0, 2), (11, 12), (0, 11)] {
            sparse.merge(
                (k, &pricing[k as usize], lined[k as usize]),
                (r, &pricing[r as usize], lined[r as usize]),
            );
            let (k, r) = (k as usize, r as usize);
            pricing[k] = pricing[k].add(&pricing[r]);
            full[k] = full[k].add(&full[r]);
            lined[k] |= lined[r];
        }
        for v in [0usize, 5, 7, 11, 13, 14, 15, 20] {
            assert_eq!(
                *sparse.get(v as u32, &pricing[v], lined[v]),
                full[v],
                "vertex {v}"
            );
        }
        // Line vertices' error quadrics are not their pricing ones.
        assert_ne!(full[5], pricing[5]);
        assert!(matches!(&sparse, ErrorQuadrics::Lined(m) if m.len() < n / 4));
    }

    #[test]
    fn corner_of_three_planes() {
        let q = Quadric::plane([1.0, 0.0, 0.0], [2.0, 0.0, 0.0], 1.0)
            .add(&Quadric::plane([0.0, 1.0, 0.0], [0.0, 3.0, 0.0], 1.0))
            .add(&Quadric::plane([0.0, 0.0, 1.0], [0.0, 0.0, -1.0], 1.0));
        let p = q.minimiser().unwrap();
        assert!(
            (p[0] - 2.0).abs() < 1e-12 && (p[1] - 3.0).abs() < 1e-12 && (p[2] + 1.0).abs() < 1e-12
        );
        assert!(q.eval(p) < 1e-20);
        assert!((q.eval([0.0, 0.0, 0.0]) - 14.0).abs() < 1e-12);
        // One plane alone has a plane of minimisers.
        assert!(
            Quadric::plane([0.0, 0.0, 1.0], [0.0; 3], 1.0)
                .minimiser()
                .is_none()
        );
        // No planes, and planes through a NaN or an infinite point, have no least point either.
        assert!(Quadric::default().minimiser().is_none());
        for bad in [f64::NAN, f64::INFINITY] {
            let q = q.add(&Quadric::plane([0.0, 0.0, 1.0], [0.0, 0.0, bad], 1.0));
            assert!(q.minimiser().is_none(), "a plane through z = {bad}");
        }
    }

    /// Four planes with no common point: the shortcut's value at the least point agrees with
    /// the full form there, and no point nearby does better.
    #[test]
    fn least_error_by_the_shortcut() {
        let s = 1.0 / 3f64.sqrt();
        let q = Quadric::plane([1.0, 0.0, 0.0], [1.0, 0.0, 0.0], 1.0)
            .add(&Quadric::plane([0.0, 1.0, 0.0], [0.0, 2.0, 0.0], 2.0))
            .add(&Quadric::plane([0.0, 0.0, 1.0], [0.0, 0.0, 3.0], 1.0))
            .add(&Quadric::plane([s, s, s], [0.0; 3], 1.0));
        let p = q.minimiser().unwrap();
        let least = q.eval_at_minimiser(p);
        assert!(least > 1.0, "the planes miss each other: {least}");
        assert!((least - q.eval(p)).abs() < 1e-12 * least);
        for d in [
            [1e-3, 0.0, 0.0],
            [0.0, -1e-3, 0.0],
            [0.0, 0.0, 1e-3],
            [1e-3, 1e-3, -1e-3],
        ] {
            assert!(q.eval([p[0] + d[0], p[1] + d[1], p[2] + d[2]]) > least);
        }
    }
}
