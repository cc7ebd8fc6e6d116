//! Loop subdivision (Loop, 1987), for the simplification benchmark's large input: the bunny
//! with its unreferenced vertices dropped, subdivided twice (about 1.1 million triangles).

use std::collections::HashMap;
use umesh::TriMesh;

/// One Loop subdivision step of a manifold triangle mesh (boundary rules on boundary edges).
pub fn subdivide(m: &TriMesh) -> TriMesh {
    let nv = m.num_vertices();
    let p = |v: u32| m.point3(v as usize);
    let tris = m.triangles();
    // Each edge's opposite vertices.
    let mut opp: HashMap<(u32, u32), Vec<u32>> = HashMap::new();
    for t in tris {
        for i in 0..3 {
            let (a, b, c) = (t[i], t[(i + 1) % 3], t[(i + 2) % 3]);
            opp.entry((a.min(b), a.max(b))).or_default().push(c);
        }
    }
    // The edges in sorted order: the hash map's order changes from run to run, and with it
    // the order of each vertex's neighbour sum below and so the last bits of the new
    // positions (bunny-loop2 was a slightly different mesh on each machine).
    let mut keys: Vec<(u32, u32)> = opp.keys().copied().collect();
    keys.sort_unstable();
    let mut nbrs: Vec<Vec<u32>> = vec![Vec::new(); nv];
    let mut boundary_nbrs: Vec<Vec<u32>> = vec![Vec::new(); nv];
    for &(a, b) in &keys {
        let o = &opp[&(a, b)];
        nbrs[a as usize].push(b);
        nbrs[b as usize].push(a);
        if o.len() == 1 {
            boundary_nbrs[a as usize].push(b);
            boundary_nbrs[b as usize].push(a);
        }
    }
    let mut coords: Vec<f64> = Vec::with_capacity(3 * (nv + opp.len()));
    for v in 0..nv {
        let x = p(v as u32);
        let q: [f64; 3] = if boundary_nbrs[v].len() == 2 {
            let (a, b) = (p(boundary_nbrs[v][0]), p(boundary_nbrs[v][1]));
            std::array::from_fn(|k| 0.75 * x[k] + 0.125 * (a[k] + b[k]))
        } else if nbrs[v].is_empty() || !boundary_nbrs[v].is_empty() {
            x
        } else {
            let n = nbrs[v].len() as f64;
            let c = 0.375 + 0.25 * (2.0 * std::f64::consts::PI / n).cos();
            let beta = (0.625 - c * c) / n;
            let mut s = [0.0; 3];
            for &u in &nbrs[v] {
                let y = p(u);
                for k in 0..3 {
                    s[k] += y[k];
                }
            }
            std::array::from_fn(|k| (1.0 - n * beta) * x[k] + beta * s[k])
        };
        coords.extend_from_slice(&q);
    }
    let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
    for (a, b) in keys {
        let o = &opp[&(a, b)];
        let (pa, pb) = (p(a), p(b));
        let q: [f64; 3] = if o.len() == 2 {
            let (c, d) = (p(o[0]), p(o[1]));
            std::array::from_fn(|k| 0.375 * (pa[k] + pb[k]) + 0.125 * (c[k] + d[k]))
        } else {
            std::array::from_fn(|k| 0.5 * (pa[k] + pb[k]))
        };
        mid.insert((a, b), (coords.len() / 3) as u32);
        coords.extend_from_slice(&q);
    }
    let e = |a: u32, b: u32| mid[&(a.min(b), a.max(b))];
    let mut out = Vec::with_capacity(4 * tris.len());
    for t in tris {
        let (x, y, z) = (e(t[0], t[1]), e(t[1], t[2]), e(t[2], t[0]));
        out.push([t[0], x, z]);
        out.push([x, t[1], y]);
        out.push([z, y, t[2]]);
        out.push([x, y, z]);
    }
    TriMesh::new(3, coords, out).expect("subdivision keeps a valid mesh")
}

/// The mesh without the vertices no triangle uses.
pub fn drop_unreferenced(m: &TriMesh) -> TriMesh {
    let mut map = vec![u32::MAX; m.num_vertices()];
    let mut coords = Vec::new();
    let tris = m
        .triangles()
        .iter()
        .map(|t| {
            t.map(|v| {
                if map[v as usize] == u32::MAX {
                    map[v as usize] = (coords.len() / 3) as u32;
                    coords.extend_from_slice(m.point(v as usize));
                }
                map[v as usize]
            })
        })
        .collect();
    TriMesh::new(3, coords, tris).expect("a valid mesh")
}
