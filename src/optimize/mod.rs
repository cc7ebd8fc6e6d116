//! Mesh optimisation: edge swaps for a chosen cost, vertex smoothing, isotropic remeshing.

pub mod remesh;
pub mod smooth;
pub mod swap;

pub use remesh::{remesh, remesh_with_progress};
pub use smooth::{Smoothing, smooth};
pub use swap::{SwapCriterion, VALENCE_SWAP_MIN_ANGLE_DEG, swap_edges};

use crate::error::Result;
use crate::mesh::TriMesh;

/// What to improve.
#[derive(Debug, Clone, PartialEq)]
pub struct OptimizeOptions {
    /// The swap cost (`None`: no swaps).
    pub swap: Option<SwapCriterion>,
    /// The smoothing (`None`: none).
    pub smoothing: Option<Smoothing>,
    /// Smoothing rounds, at least 1 with a smoothing (a smoothing of none would be set and
    /// ignored).
    pub smoothing_iterations: usize,
    /// Edges sharper than this (degrees) are kept and their vertices fixed (0: no features).
    pub feature_angle_deg: f64,
    /// No swap may turn a triangle's normal by more than this, degrees.
    pub max_normal_deviation_deg: f64,
    /// Vertices smoothing must not move.
    pub locked: Vec<u32>,
}

impl Default for OptimizeOptions {
    fn default() -> Self {
        OptimizeOptions {
            swap: Some(SwapCriterion::MaxMinAngle),
            smoothing: None,
            smoothing_iterations: 0,
            feature_angle_deg: 0.0,
            max_normal_deviation_deg: 60.0,
            locked: Vec::new(),
        }
    }
}

/// Swaps, then smooths, `mesh` in place; returns the number of swaps. `protected(a, b)` marks
/// edges that must not be swapped (a triangulation's constrained segments, say). On failure the
/// mesh is unchanged.
///
/// Errors: as [`swap_edges`] and [`smooth()`], and `InvalidArgument` for a smoothing with no
/// rounds.
pub fn optimize(
    mesh: &mut TriMesh,
    o: &OptimizeOptions,
    protected: &dyn Fn(u32, u32) -> bool,
) -> Result<u64> {
    if o.smoothing.is_some() && o.smoothing_iterations == 0 {
        return Err(crate::error::Error::invalid_argument(
            "smoothing is set and smoothing_iterations is 0: no round would run",
        ));
    }
    let mut work = mesh.clone();
    let mut swaps = 0;
    if let Some(c) = o.swap {
        // Each pass visits every edge; swaps settle long before this bound on meshes.
        swaps = swap_edges(
            &mut work,
            c,
            o.feature_angle_deg,
            o.max_normal_deviation_deg,
            1000,
            protected,
        )?;
    }
    if let Some(s) = o.smoothing {
        smooth(
            &mut work,
            s,
            o.smoothing_iterations,
            o.feature_angle_deg,
            &o.locked,
        )?;
    }
    *mesh = work;
    Ok(swaps)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn jittered_grid() -> TriMesh {
        // A grid with every square split the same way and the points jittered: not Delaunay.
        let (w, h) = (12u32, 9u32);
        let mut c = Vec::new();
        let mut s = 5u64;
        for j in 0..=h {
            for i in 0..=w {
                let inner = i > 0 && j > 0 && i < w && j < h;
                let jit = if inner {
                    0.3 * (crate::test_rng::lcg(&mut s) - 0.5)
                } else {
                    0.0
                };
                let jit2 = if inner {
                    0.3 * (crate::test_rng::lcg(&mut s) - 0.5)
                } else {
                    0.0
                };
                c.extend([i as f64 + jit, j as f64 + jit2]);
            }
        }
        let mut t = Vec::new();
        for j in 0..h {
            for i in 0..w {
                let a = j * (w + 1) + i;
                t.push([a, a + 1, a + w + 2]);
                t.push([a, a + w + 2, a + w + 1]);
            }
        }
        TriMesh::new(2, c, t).unwrap()
    }

    #[test]
    fn a_feature_angle_outside_a_half_turn_is_refused_and_nothing_changes() {
        let m = jittered_grid();
        for (swap, smoothing) in [
            (Some(SwapCriterion::MaxMinAngle), None),
            (None, Some(Smoothing::Laplacian)),
        ] {
            for angle in [f64::NAN, -1.0, 180.5, f64::INFINITY] {
                let mut work = m.clone();
                let o = OptimizeOptions {
                    swap,
                    smoothing,
                    smoothing_iterations: 2,
                    feature_angle_deg: angle,
                    ..Default::default()
                };
                let e = optimize(&mut work, &o, &|_, _| false).unwrap_err();
                assert_eq!(e.kind(), crate::ErrorKind::InvalidArgument);
                assert!(e.message().contains("feature_angle_deg"), "{e}");
                assert_eq!(work, m);
            }
        }
        let mut work = m.clone();
        let o = OptimizeOptions {
            feature_angle_deg: 180.0,
            ..Default::default()
        };
        assert!(optimize(&mut work, &o, &|_, _| false).is_ok());
    }

    #[test]
    fn a_smoothing_without_rounds_is_refused() {
        let m = jittered_grid();
        let mut work = m.clone();
        let o = OptimizeOptions {
            smoothing: Some(Smoothing::Taubin),
            ..Default::default()
        };
        let e = optimize(&mut work, &o, &|_, _| false).unwrap_err();
        assert!(e.message().contains("smoothing_iterations is 0"), "{e}");
        assert_eq!(work, m);
        let o = OptimizeOptions {
            smoothing_iterations: 2,
            ..o
        };
        assert!(optimize(&mut work, &o, &|_, _| false).is_ok());
        assert_ne!(work.coords(), m.coords());
    }

    #[test]
    fn delaunay_swaps_reach_the_delaunay_triangulation() {
        let mut m = jittered_grid();
        let o = OptimizeOptions {
            swap: Some(SwapCriterion::Delaunay),
            ..Default::default()
        };
        let swaps = optimize(&mut m, &o, &|_, _| false).unwrap();
        assert!(swaps > 0);
        assert!(
            crate::delaunay::verify::check_delaunay(&m)
                .unwrap()
                .is_delaunay()
        );
        assert!(m.first_non_ccw_triangle().is_none());
    }

    #[test]
    fn max_min_angle_never_lowers_the_smallest_angle() {
        let mut m = jittered_grid();
        let smallest = |m: &TriMesh| {
            m.triangles()
                .iter()
                .map(|t| crate::geom::vec3::min_angle(t.map(|v| m.point3(v as usize))))
                .fold(f64::INFINITY, f64::min)
        };
        let before = smallest(&m);
        optimize(&mut m, &OptimizeOptions::default(), &|_, _| false).unwrap();
        assert!(smallest(&m) >= before);
        // Smoothing keeps every triangle proper.
        let o = OptimizeOptions {
            swap: None,
            smoothing: Some(Smoothing::Laplacian),
            smoothing_iterations: 5,
            ..Default::default()
        };
        optimize(&mut m, &o, &|_, _| false).unwrap();
        assert!(m.first_non_ccw_triangle().is_none());
        // Boundary vertices did not move.
        let g = jittered_grid();
        for v in [0usize, 12, 13 * 9, 13 * 10 - 1] {
            assert_eq!(m.point(v), g.point(v));
        }
    }
}
