//! Degenerate caps flipped away before a run. A cap is a triangle of zero area whose middle
//! corner lies strictly inside its opposite side (exactly: every projection of the three
//! corners is collinear). It has no normal, so the checks can neither turn it nor compare with
//! it, and every collapse that would move it is refused: it freezes the edges at its corners
//! but its own. Flipping its long side, to join the middle corner to the vertex across, splits
//! the neighbour across at the middle corner instead: two triangles of the neighbour's plane
//! and orientation that cover the same surface, so nothing of the geometry changes.

use crate::geom::predicates::collinear;
use crate::mesh::TriMesh;

/// Whether `c` lies strictly between `a` and `b`, all three exactly on one line.
fn strictly_between(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> bool {
    // On the line through distinct a and b, c is inside the segment where each coordinate lies
    // between theirs, and is neither end.
    collinear(a, b, c)
        && a != b
        && c != a
        && c != b
        && (0..3).all(|i| a[i].min(b[i]) <= c[i] && c[i] <= a[i].max(b[i]))
}

/// The triangles of `fan` (indices into `tris`) that hold `v`.
fn holding(tris: &[[u32; 3]], fan: &[u32], v: u32) -> Vec<u32> {
    fan.iter()
        .copied()
        .filter(|&t| tris[t as usize].contains(&v))
        .collect()
}

/// `mesh` with every cap that can be flipped flipped (see the module), or None when it has
/// none; `maybe` are the triangles [`apart`](crate::geom::vec3::apart) could not rule out (the others are no caps). A cap
/// stays where its long side is a boundary or non-manifold edge, where the triangle across is
/// degenerate too or turns the other way, or where its middle corner is joined to the vertex
/// across already. Triangle slots keep their number: the cap's and its neighbour's hold the two
/// new triangles.
pub(super) fn flip_caps(mesh: &TriMesh, maybe: &[u32]) -> Option<TriMesh> {
    let p = |v: u32| mesh.point3(v as usize);
    // Three distinct points on a line: one lies strictly between the others.
    let degenerate = |t: [u32; 3]| {
        let [a, b, c] = t.map(p);
        collinear(a, b, c) && a != b && b != c && c != a
    };
    let caps: Vec<u32> = maybe
        .iter()
        .copied()
        .filter(|&t| degenerate(mesh.triangles()[t as usize]))
        .collect();
    if caps.is_empty() {
        return None;
    }
    let mut tris = mesh.triangles().to_vec();
    let mut fans = crate::mesh::edges::vertex_triangles(&tris, mesh.num_vertices());
    let mut flipped = 0;
    // A flip may free a cap that waited on it (one whose neighbour across was a cap), so the
    // caps are gone over until none flips; each flip removes one.
    let mut left = caps;
    loop {
        let before = flipped;
        let mut waiting = Vec::new();
        for t in left {
            // The cap as (a, b, c), c inside side (a, b); a flip before may have replaced it.
            let tri = tris[t as usize];
            let Some(i) = (0..3).find(|&i| {
                let (a, b, c) = (tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]);
                strictly_between(p(a), p(b), p(c))
            }) else {
                continue;
            };
            let (a, b, c) = (tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]);
            let on_side: Vec<u32> = holding(&tris, &fans[a as usize], b);
            let &[x, y] = on_side.as_slice() else {
                continue; // a boundary or non-manifold side
            };
            let u = if x == t { y } else { x };
            let across = tris[u as usize];
            // The neighbour must run the side the other way, (b, a, d).
            let Some(j) = (0..3).find(|&j| across[j] == b && across[(j + 1) % 3] == a) else {
                continue;
            };
            let d = across[(j + 2) % 3];
            // (d is c where the cap is doubled back on itself: nothing to flip.)
            if d == c {
                continue;
            }
            if degenerate(across) || !holding(&tris, &fans[c as usize], d).is_empty() {
                waiting.push(t);
                continue;
            }
            tris[t as usize] = [c, a, d];
            tris[u as usize] = [c, d, b];
            // The cap's slot leaves b and gains d; the neighbour's leaves a and gains c.
            fans[b as usize].retain(|&s| s != t);
            fans[d as usize].push(t);
            fans[a as usize].retain(|&s| s != u);
            fans[c as usize].push(u);
            flipped += 1;
        }
        if flipped == before || waiting.is_empty() {
            break;
        }
        left = waiting;
    }
    if flipped == 0 {
        return None;
    }
    // Every index stays in range and every new triangle has three corners (d is neither a nor
    // b, nor c), so the checks pass; were one to fail, the run would keep the caps.
    TriMesh::new(mesh.dim(), mesh.coords().to_vec(), tris).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every triangle of `m`, as candidates.
    fn all(m: &TriMesh) -> Vec<u32> {
        (0..m.num_triangles() as u32).collect()
    }

    /// The unit square: below its diagonal two triangles meeting at the diagonal's middle
    /// (vertex 4), the cap (4, 2, 0) along the diagonal, and the triangle above. The cap flips
    /// into (4, 2, 3) and (4, 3, 0): four triangles around vertex 4, the same square, every
    /// one turning the same way; then nothing is left to flip. In the plane too; and a cap on
    /// the boundary stays.
    #[test]
    fn a_cap_flips_into_the_triangle_across() {
        let c = vec![
            0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.5, 0.0,
        ];
        let t = vec![[0, 1, 4], [1, 2, 4], [4, 2, 0], [0, 2, 3]];
        let m = TriMesh::new(3, c, t).unwrap();
        let f = flip_caps(&m, &all(&m)).expect("one cap");
        assert_eq!(f.triangles(), &[[0, 1, 4], [1, 2, 4], [4, 2, 3], [4, 3, 0]]);
        let topo = crate::topology(&f);
        assert!(topo.is_manifold && topo.is_consistently_oriented);
        assert_eq!(topo.num_boundary_loops, 1);
        assert!(flip_caps(&f, &all(&f)).is_none());
        // The same square in the plane flips alike.
        let flat: Vec<f64> = m.coords().chunks(3).flat_map(|p| [p[0], p[1]]).collect();
        let planar = TriMesh::new(2, flat, m.triangles().to_vec()).unwrap();
        assert_eq!(
            flip_caps(&planar, &all(&planar)).unwrap().triangles(),
            f.triangles()
        );
        // A cap whose long side is the boundary stays.
        let open = TriMesh::new(
            3,
            m.coords().to_vec(),
            vec![[0, 1, 4], [1, 2, 4], [4, 2, 0]],
        )
        .unwrap();
        assert!(flip_caps(&open, &all(&open)).is_none());
    }
}
