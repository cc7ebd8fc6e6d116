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
        if det.is_nan() || det.abs() <= 1e-9 * scale || scale == 0.0 {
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
        p.iter().all(|v| v.is_finite()).then_some(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    }
}
