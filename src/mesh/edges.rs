//! Half-edges grouped by the undirected edge they lie on, in linear time.
//!
//! Half-edge `h = 3*t + i` runs from corner `i` to corner `(i + 1) % 3` of triangle `t`
//! (DESIGN.md). Grouping is a counting sort on the smaller endpoint followed by a tiny sort of
//! each vertex's bucket on the larger one, so it costs O(n) for bounded valence and never
//! hashes.

use super::TriMesh;

/// The origin vertex of half-edge `h`.
#[inline]
pub fn origin(tris: &[[u32; 3]], h: u32) -> u32 {
    tris[(h / 3) as usize][(h % 3) as usize]
}

/// The target vertex of half-edge `h`.
#[inline]
pub fn target(tris: &[[u32; 3]], h: u32) -> u32 {
    tris[(h / 3) as usize][((h % 3 + 1) % 3) as usize]
}

/// The next half-edge of the same triangle.
#[inline]
pub fn next(h: u32) -> u32 {
    if h % 3 == 2 { h - 2 } else { h + 1 }
}

/// Every half-edge of a mesh, grouped by undirected edge.
#[derive(Debug, Clone)]
pub struct EdgeGroups {
    order: Vec<u32>,
    starts: Vec<u32>,
}

impl EdgeGroups {
    /// Groups the half-edges of `mesh`. Groups come by increasing (smaller, larger) endpoint.
    pub fn new(mesh: &TriMesh) -> Self {
        Self::of_triangles(mesh.triangles(), mesh.num_vertices())
    }

    /// Groups the half-edges of triangles on `num_vertices` vertices (every index below it),
    /// for code that holds triangles without a mesh.
    pub fn of_triangles(tris: &[[u32; 3]], num_vertices: usize) -> Self {
        let nv = num_vertices;
        let nh = tris.len() * 3;
        let low = |h: u32| origin(tris, h).min(target(tris, h));
        let high = |h: u32| origin(tris, h).max(target(tris, h));

        let mut bucket = vec![0u32; nv + 1];
        for h in 0..nh as u32 {
            bucket[low(h) as usize + 1] += 1;
        }
        for v in 0..nv {
            bucket[v + 1] += bucket[v];
        }
        let mut fill = bucket.clone();
        let mut order = vec![0u32; nh];
        for h in 0..nh as u32 {
            let slot = &mut fill[low(h) as usize];
            order[*slot as usize] = h;
            *slot += 1;
        }

        let mut starts = Vec::with_capacity(nh / 2 + 2);
        for v in 0..nv {
            let run = &mut order[bucket[v] as usize..bucket[v + 1] as usize];
            // Buckets hold a vertex's valence worth of half-edges: insertion sort wins there,
            // and sort_by_key falls back to a merge sort for the rare huge fan.
            if run.len() <= 32 {
                for i in 1..run.len() {
                    let mut j = i;
                    while j > 0 && (high(run[j - 1]), run[j - 1]) > (high(run[j]), run[j]) {
                        run.swap(j - 1, j);
                        j -= 1;
                    }
                }
            } else {
                run.sort_by_key(|&h| (high(h), h));
            }
            let base = bucket[v];
            for i in 0..run.len() {
                if i == 0 || high(run[i]) != high(run[i - 1]) {
                    starts.push(base + i as u32);
                }
            }
        }
        starts.push(nh as u32);
        EdgeGroups { order, starts }
    }

    /// The number of distinct undirected edges.
    pub fn len(&self) -> usize {
        self.starts.len() - 1
    }

    /// True for a mesh without triangles.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The half-edges of edge `g`, by increasing index.
    pub fn group(&self, g: usize) -> &[u32] {
        &self.order[self.starts[g] as usize..self.starts[g + 1] as usize]
    }

    /// All groups in order.
    pub fn iter(&self) -> impl Iterator<Item = &[u32]> + '_ {
        (0..self.len()).map(move |g| self.group(g))
    }
}

/// Whether each of `num_vertices` vertices is a corner of some triangle of `tris`.
pub(crate) fn referenced_vertices(tris: &[[u32; 3]], num_vertices: usize) -> Vec<bool> {
    let mut referenced = vec![false; num_vertices];
    for tri in tris {
        for &v in tri {
            referenced[v as usize] = true;
        }
    }
    referenced
}

/// The triangles of each of `num_vertices` vertices, by increasing triangle.
pub fn vertex_triangles(tris: &[[u32; 3]], num_vertices: usize) -> Vec<Vec<u32>> {
    // Counted first, so that each list is allocated once at its size.
    let mut count = vec![0u32; num_vertices];
    for tri in tris {
        for &v in tri {
            count[v as usize] += 1;
        }
    }
    let mut vt: Vec<Vec<u32>> = count
        .iter()
        .map(|&n| Vec::with_capacity(n as usize))
        .collect();
    for (t, tri) in tris.iter().enumerate() {
        for &v in tri {
            vt[v as usize].push(t as u32);
        }
    }
    vt
}

/// Checks a feature angle (degrees) given by a caller: finite and in [0, 180]. Two normals are
/// at most 180 degrees apart, so a larger bound would mark no crease, as 0 does; it is refused
/// as the mistake it most likely is (radians, say), as NaN is.
pub(crate) fn check_feature_angle(feature_angle_deg: f64) -> crate::error::Result<()> {
    if (0.0..=180.0).contains(&feature_angle_deg) {
        Ok(())
    } else {
        Err(crate::error::Error::invalid_argument(format!(
            "feature_angle_deg is {feature_angle_deg}; it must be in [0, 180] degrees"
        )))
    }
}

/// Marks the vertices on a line the surface algorithms keep: a boundary edge, a non-manifold
/// edge, or a crease sharper than `feature_angle_deg` (0: no creases).
pub fn line_vertices(mesh: &TriMesh, feature_angle_deg: f64) -> Vec<bool> {
    use crate::geom::vec3::{is_crease, triangle_normal};
    let tris = mesh.triangles();
    let normal = |h: u32| {
        let [a, b, c] = tris[(h / 3) as usize].map(|v| mesh.point3(v as usize));
        triangle_normal(a, b, c)
    };
    let mut on = vec![false; mesh.num_vertices()];
    for g in EdgeGroups::new(mesh).iter() {
        if g.len() != 2 || is_crease(normal(g[0]), normal(g[1]), feature_angle_deg) {
            on[origin(tris, g[0]) as usize] = true;
            on[target(tris, g[0]) as usize] = true;
        }
    }
    on
}

/// Marks the vertices on a boundary edge (an edge with one triangle).
pub fn boundary_vertices(mesh: &TriMesh) -> Vec<bool> {
    let tris = mesh.triangles();
    let mut on = vec![false; mesh.num_vertices()];
    for g in EdgeGroups::new(mesh).iter() {
        if g.len() == 1 {
            on[origin(tris, g[0]) as usize] = true;
            on[target(tris, g[0]) as usize] = true;
        }
    }
    on
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_a_square_split_in_two() {
        let m = TriMesh::new(
            2,
            vec![0., 0., 1., 0., 1., 1., 0., 1.],
            vec![[0, 1, 2], [0, 2, 3]],
        )
        .unwrap();
        let g = EdgeGroups::new(&m);
        assert_eq!(g.len(), 5);
        let sizes: Vec<usize> = g.iter().map(|s| s.len()).collect();
        assert_eq!(sizes.iter().sum::<usize>(), 6);
        assert_eq!(sizes.iter().filter(|&&s| s == 2).count(), 1);
        for grp in g.iter() {
            let t = m.triangles();
            let key = |h| {
                (
                    origin(t, h).min(target(t, h)),
                    origin(t, h).max(target(t, h)),
                )
            };
            assert!(grp.iter().all(|&h| key(h) == key(grp[0])));
        }
    }
}
