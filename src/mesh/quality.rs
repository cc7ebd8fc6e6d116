//! Triangle quality statistics: angles, radius ratio, aspect ratio, areas, and a histogram of
//! smallest angles.

use super::TriMesh;

/// Width of a bin of the smallest-angle histogram, in degrees; bins cover 0–60°.
pub const HISTOGRAM_BIN_DEG: f64 = 5.0;
/// Bins of the smallest-angle histogram: [0, 5), [5, 10), … [55, 60].
pub const HISTOGRAM_BINS: usize = 12;

/// Per-triangle measures.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TriangleQuality {
    /// Smallest angle, degrees.
    pub min_angle: f64,
    /// Largest angle, degrees.
    pub max_angle: f64,
    /// 2 · inradius / circumradius: 1 for an equilateral triangle, 0 for a degenerate one.
    pub radius_ratio: f64,
    /// Longest edge / (2√3 · inradius): 1 for an equilateral triangle, growing without bound
    /// (infinite when degenerate).
    pub aspect_ratio: f64,
    /// Area; signed (negative when clockwise) for a 2D mesh.
    pub area: f64,
}

/// Statistics over all triangles (zeros for a mesh without triangles).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Quality {
    /// Triangles measured.
    pub num_triangles: usize,
    /// Triangles whose corners are collinear by the exact test.
    pub num_degenerate: usize,
    /// Smallest angle of any triangle, degrees.
    pub min_angle: f64,
    /// Largest angle of any triangle, degrees.
    pub max_angle: f64,
    /// Mean of the triangles' smallest angles.
    pub mean_min_angle: f64,
    /// Mean of the triangles' largest angles.
    pub mean_max_angle: f64,
    /// Worst (smallest) radius ratio.
    pub min_radius_ratio: f64,
    /// Mean radius ratio.
    pub mean_radius_ratio: f64,
    /// Worst (largest) aspect ratio.
    pub max_aspect_ratio: f64,
    /// Mean aspect ratio over the non-degenerate triangles.
    pub mean_aspect_ratio: f64,
    /// Smallest area (signed in 2D).
    pub min_area: f64,
    /// Largest area.
    pub max_area: f64,
    /// Triangles per smallest-angle bin of [`HISTOGRAM_BIN_DEG`] degrees.
    pub min_angle_histogram: [u64; HISTOGRAM_BINS],
}

/// The measures of triangle `t` of `mesh`.
pub fn triangle_quality(mesh: &TriMesh, t: usize) -> TriangleQuality {
    let [a, b, c] = mesh.triangles()[t].map(|v| mesh.point3(v as usize));
    let d = |p: [f64; 3], q: [f64; 3]| {
        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
    };
    let (la, lb, lc) = (d(b, c), d(c, a), d(a, b));
    let n = crate::geom::vec3::triangle_normal(a, b, c);
    let mut area = 0.5 * crate::geom::vec3::norm(n);
    if mesh.dim() == 2 && n[2] < 0.0 {
        area = -area;
    }
    // Angles from the law of cosines in the robust form of atan2(|cross|, dot).
    let angle = |p: [f64; 3], q: [f64; 3], r: [f64; 3]| {
        let u = crate::geom::vec3::sub(q, p);
        let v = crate::geom::vec3::sub(r, p);
        let cr = crate::geom::vec3::norm(crate::geom::vec3::cross(u, v));
        cr.atan2(crate::geom::vec3::dot(u, v)).to_degrees()
    };
    let angs = [angle(a, b, c), angle(b, c, a), angle(c, a, b)];
    let min_angle = angs.iter().copied().fold(f64::INFINITY, f64::min);
    let max_angle = angs.iter().copied().fold(0.0, f64::max);
    let perim = la + lb + lc;
    let abs_area = area.abs();
    let (radius_ratio, aspect_ratio) = if abs_area > 0.0 && perim > 0.0 {
        let inr = 2.0 * abs_area / perim;
        let circ = la * lb * lc / (4.0 * abs_area);
        let lmax = la.max(lb).max(lc);
        (2.0 * inr / circ, lmax / (2.0 * 3f64.sqrt() * inr))
    } else {
        (0.0, f64::INFINITY)
    };
    TriangleQuality {
        min_angle,
        max_angle,
        radius_ratio,
        aspect_ratio,
        area,
    }
}

/// True when the corners of triangle `t` are collinear, by exact orientation tests (in 3D,
/// on all three coordinate planes).
pub fn is_degenerate(mesh: &TriMesh, t: usize) -> bool {
    let [a, b, c] = mesh.triangles()[t].map(|v| mesh.point3(v as usize));
    crate::geom::predicates::collinear(a, b, c)
}

/// Statistics of every triangle of `mesh`, with the per-triangle measures when `per_triangle`.
pub fn quality(mesh: &TriMesh, per_triangle: bool) -> (Quality, Vec<TriangleQuality>) {
    let nt = mesh.num_triangles();
    let mut q = Quality {
        num_triangles: nt,
        min_angle: f64::INFINITY,
        min_radius_ratio: f64::INFINITY,
        min_area: f64::INFINITY,
        max_area: f64::NEG_INFINITY,
        ..Quality::default()
    };
    let mut all = Vec::with_capacity(if per_triangle { nt } else { 0 });
    let mut finite_aspects = 0usize;
    for t in 0..nt {
        let m = triangle_quality(mesh, t);
        let degenerate = is_degenerate(mesh, t);
        q.num_degenerate += degenerate as usize;
        q.min_angle = q.min_angle.min(m.min_angle);
        q.max_angle = q.max_angle.max(m.max_angle);
        q.mean_min_angle += m.min_angle;
        q.mean_max_angle += m.max_angle;
        q.min_radius_ratio = q.min_radius_ratio.min(m.radius_ratio);
        q.mean_radius_ratio += m.radius_ratio;
        q.max_aspect_ratio = q.max_aspect_ratio.max(m.aspect_ratio);
        if m.aspect_ratio.is_finite() {
            q.mean_aspect_ratio += m.aspect_ratio;
            finite_aspects += 1;
        }
        q.min_area = q.min_area.min(m.area);
        q.max_area = q.max_area.max(m.area);
        let bin = ((m.min_angle / HISTOGRAM_BIN_DEG) as usize).min(HISTOGRAM_BINS - 1);
        q.min_angle_histogram[bin] += 1;
        if per_triangle {
            all.push(m);
        }
    }
    if nt == 0 {
        return (Quality::default(), all);
    }
    q.mean_min_angle /= nt as f64;
    q.mean_max_angle /= nt as f64;
    q.mean_radius_ratio /= nt as f64;
    if finite_aspects > 0 {
        q.mean_aspect_ratio /= finite_aspects as f64;
    }
    (q, all)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equilateral_and_right_triangles() {
        let h = 3f64.sqrt() / 2.0;
        let m = TriMesh::new(
            2,
            vec![0., 0., 1., 0., 0.5, h, 0., 0., 1., 0., 0., 1.],
            vec![[0, 1, 2], [3, 4, 5]],
        )
        .unwrap();
        let (q, per) = quality(&m, true);
        assert!((per[0].min_angle - 60.0).abs() < 1e-12);
        assert!((per[0].radius_ratio - 1.0).abs() < 1e-12);
        assert!((per[0].aspect_ratio - 1.0).abs() < 1e-12);
        assert!((per[1].min_angle - 45.0).abs() < 1e-12 && (per[1].max_angle - 90.0).abs() < 1e-12);
        assert_eq!(q.min_angle_histogram[9], 1);
        assert_eq!(q.min_angle_histogram[11], 1);
        assert_eq!((q.max_area, q.min_area), (0.5, h / 2.0));
        assert_eq!(q.num_degenerate, 0);
        let flat =
            TriMesh::new(3, vec![0., 0., 0., 1., 1., 1., 2., 2., 2.], vec![[0, 1, 2]]).unwrap();
        let (q, _) = quality(&flat, false);
        assert_eq!((q.num_degenerate, q.min_radius_ratio), (1, 0.0));
    }
}
