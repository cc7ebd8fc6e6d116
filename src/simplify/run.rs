//! What the simplification operators share: reading the stop criteria, reporting progress, and
//! assembling the result from the surviving vertices and triangle slots.

use super::options::{Simplified, SimplifyOptions};
use crate::geom::vec3::{P3, norm, sub};
use crate::mesh::TriMesh;

/// The diagonal of the points' bounding box (0 for none).
pub(crate) fn bbox_diagonal(pos: &[P3]) -> f64 {
    if pos.is_empty() {
        return 0.0;
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in pos {
        for a in 0..3 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    norm(sub(hi, lo))
}

/// The error bound in absolute units (infinite when unset).
pub(crate) fn max_error(o: &SimplifyOptions, diag: f64) -> f64 {
    if o.max_error > 0.0 {
        o.max_error * diag
    } else {
        f64::INFINITY
    }
}

/// Calls a progress callback about a hundred times on the way from the input's triangle count
/// to the goal.
pub(crate) struct Reporter {
    start: usize,
    span: usize,
    step: usize,
    next: usize,
}

impl Reporter {
    pub(crate) fn new(start: usize, goal: usize) -> Self {
        let span = start.saturating_sub(goal).max(1);
        let step = (span / 100).max(1);
        Reporter {
            start,
            span,
            step,
            next: start.saturating_sub(step),
        }
    }

    /// False when a report was due and the callback asked to stop.
    pub(crate) fn keep_going(
        &mut self,
        count: usize,
        progress: &mut dyn FnMut(f64) -> bool,
    ) -> bool {
        if count > self.next {
            return true;
        }
        self.next = count.saturating_sub(self.step);
        progress((self.start - count) as f64 / self.span as f64)
    }
}

/// `error` relative to the diagonal `diag` (0 for a point-sized input).
pub(crate) fn relative(error: f64, diag: f64) -> f64 {
    if diag > 0.0 { error / diag } else { 0.0 }
}

/// The result: the vertices that still have triangles, in input order, and the live triangle
/// slots in order, with the relative `error` reached.
pub(crate) fn assemble<F: std::ops::Deref<Target = [u32]>>(
    dim: usize,
    pos: &[P3],
    tris: &[[u32; 3]],
    alive: &[bool],
    vt: &[F],
    error: f64,
    operations: usize,
) -> Simplified {
    let mut map = vec![u32::MAX; pos.len()];
    let (mut vertex_origin, mut coords) = (Vec::new(), Vec::new());
    for v in 0..pos.len() {
        if !vt[v].is_empty() {
            map[v] = vertex_origin.len() as u32;
            vertex_origin.push(v as u32);
            coords.extend_from_slice(&pos[v][..dim]);
        }
    }
    let triangle_origin: Vec<u32> = (0..tris.len() as u32)
        .filter(|&t| alive[t as usize])
        .collect();
    let out = triangle_origin
        .iter()
        .map(|&t| tris[t as usize].map(|v| map[v as usize]))
        .collect();
    Simplified {
        mesh: TriMesh::from_parts_unchecked(dim, coords, out),
        vertex_origin,
        triangle_origin,
        error,
        num_collapses: operations,
    }
}
