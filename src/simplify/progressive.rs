//! Progressive meshes (Hoppe, 1996): the collapses of a run recorded, so that any level of
//! detail between the input and the coarsest can be extracted.

use super::collapse::run;
use super::options::{Operator, SimplifyOptions, check_options};
use crate::error::{Error, Result};
use crate::mesh::TriMesh;

/// One collapse, as the progressive record keeps it: enough to undo it.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Record {
    pub(super) keep: u32,
    pub(super) remove: u32,
    pub(super) keep_before: [f64; 3],
    pub(super) remove_at: [f64; 3],
    /// Triangle slots where `remove` became `keep`.
    pub(super) changed: Vec<u32>,
    /// Triangle slots that died, with their corners then.
    pub(super) dead: Vec<(u32, [u32; 3])>,
    /// Live triangles after this collapse.
    pub(super) count_after: usize,
}

/// A progressive mesh (Hoppe, 1996): the coarsest simplification of an input and the
/// collapses that lead there, from which every level in between is extracted.
#[derive(Debug, Clone)]
pub struct Progressive {
    dim: usize,
    input_triangles: usize,
    /// The coarsest level: live slots with their triangles, and the vertex positions.
    coarse_tris: Vec<(u32, [u32; 3])>,
    coarse_pos: Vec<(u32, [f64; 3])>,
    records: Vec<Record>,
}

impl Progressive {
    /// The fewest triangles a level has (the coarsest level's).
    pub fn min_triangles(&self) -> usize {
        self.coarse_tris.len()
    }

    /// The input's triangle count.
    pub fn max_triangles(&self) -> usize {
        self.input_triangles
    }

    /// The number of collapses recorded.
    pub fn num_collapses(&self) -> usize {
        self.records.len()
    }

    /// The level [`simplify`](super::simplify) with the same options and `target_triangles = num_triangles`
    /// gives (the input for `num_triangles` at or above its count, with any degenerate caps
    /// flipped away as a run does first; the coarsest level below that), in time linear in the
    /// level's size: the collapses after it are undone from the coarsest level.
    pub fn extract(&self, num_triangles: usize) -> TriMesh {
        use std::collections::HashMap;
        // The direct run stops after the first collapse that leaves at most num_triangles.
        let kept = if num_triangles >= self.input_triangles {
            0
        } else {
            let first = self
                .records
                .partition_point(|r| r.count_after > num_triangles);
            (first + 1).min(self.records.len())
        };
        let mut tris: HashMap<u32, [u32; 3]> = self.coarse_tris.iter().copied().collect();
        let mut pos: HashMap<u32, [f64; 3]> = self.coarse_pos.iter().copied().collect();
        for r in self.records[kept..].iter().rev() {
            for &t in &r.changed {
                if let Some(tri) = tris.get_mut(&t) {
                    for v in tri.iter_mut() {
                        if *v == r.keep {
                            *v = r.remove;
                        }
                    }
                }
            }
            for &(t, tri) in &r.dead {
                tris.insert(t, tri);
            }
            pos.insert(r.keep, r.keep_before);
            pos.insert(r.remove, r.remove_at);
        }
        // Slots and vertices in input order, as the direct run numbers them.
        let mut slots: Vec<(u32, [u32; 3])> = tris.into_iter().collect();
        slots.sort_unstable_by_key(|s| s.0);
        let mut used: Vec<u32> = slots.iter().flat_map(|s| s.1).collect();
        used.sort_unstable();
        used.dedup();
        let index: HashMap<u32, u32> = used
            .iter()
            .enumerate()
            .map(|(i, &v)| (v, i as u32))
            .collect();
        let mut coords = Vec::with_capacity(used.len() * self.dim);
        for v in &used {
            coords.extend_from_slice(&pos[v][..self.dim]);
        }
        let out = slots.into_iter().map(|s| s.1.map(|v| index[&v])).collect();
        TriMesh::from_parts_unchecked(self.dim, coords, out)
    }
}

/// Simplifies `mesh` as far as the options allow (their targets are ignored: the run goes to
/// the coarsest valid mesh, or to `max_error` when set) and records every collapse, so that
/// any level in between can be extracted with [`Progressive::extract`].
///
/// Errors: as [`simplify`](super::simplify), except that no stop criterion is needed.
pub fn simplify_progressive(mesh: &TriMesh, o: &SimplifyOptions) -> Result<Progressive> {
    let all = SimplifyOptions {
        target_triangles: 0,
        target_ratio: 0.0,
        // A stop criterion for the checks; the run itself goes as far as it can.
        max_error: if o.max_error > 0.0 {
            o.max_error
        } else {
            f64::MAX
        },
        ..o.clone()
    };
    check_options(mesh, &all)?;
    if o.operator == Operator::VertexRemoval {
        return Err(Error::invalid_argument(
            "a progressive record is made of edge collapses: use EdgeCollapse or HalfEdgeCollapse",
        ));
    }
    let (coarse, records, _) = run(mesh, &all, &mut |_| true, true, None);
    let records = records.unwrap_or_default();
    let coarse_tris = coarse
        .triangle_origin
        .iter()
        .zip(coarse.mesh.triangles())
        .map(|(&slot, t)| (slot, t.map(|v| coarse.vertex_origin[v as usize])))
        .collect();
    let coarse_pos = coarse
        .vertex_origin
        .iter()
        .enumerate()
        .map(|(i, &v)| (v, coarse.mesh.point3(i)))
        .collect();
    Ok(Progressive {
        dim: mesh.dim(),
        input_triangles: mesh.num_triangles(),
        coarse_tris,
        coarse_pos,
        records,
    })
}
