//! Checks shared by the integration tests.

use std::collections::{HashMap, HashSet};
use umesh::refine::Pslg;
use umesh::refine::cdt::Cdt;

/// Every segment of `p` joined end to end in `c` by constrained edges through vertices within
/// `within` times the coordinates' resolution (2^-40 of the largest magnitude) of its line.
pub fn assert_segments_are_chains(p: &Pslg, c: &Cdt, within: f64) {
    let magnitude = p
        .points
        .iter()
        .flatten()
        .fold(0.0f64, |m, &x| m.max(x.abs()));
    let resolution = 2f64.powi(-40) * magnitude;
    let mut joined: HashMap<u32, Vec<u32>> = HashMap::new();
    for e in &c.constrained_edges {
        joined.entry(e[0]).or_default().push(e[1]);
        joined.entry(e[1]).or_default().push(e[0]);
    }
    let at = |v: u32| c.mesh.point(v as usize);
    let canon = |v: u32| match c.duplicate_of[v as usize] {
        u32::MAX => v,
        d => d,
    };
    for (s, seg) in p.segments.iter().enumerate() {
        let (a, b) = (canon(seg[0]), canon(seg[1]));
        let (pa, pb) = (at(a), at(b));
        let len = (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
        let near = |v: u32| {
            let q = at(v);
            let cross = (pb[0] - pa[0]) * (q[1] - pa[1]) - (pb[1] - pa[1]) * (q[0] - pa[0]);
            cross.abs() <= within * resolution * len
        };
        let mut seen = HashSet::from([a]);
        let mut stack = vec![a];
        while let Some(v) = stack.pop() {
            for &w in joined.get(&v).map_or(&[][..], |x| x.as_slice()) {
                if near(w) && seen.insert(w) {
                    stack.push(w);
                }
            }
        }
        assert!(
            seen.contains(&b),
            "cdt: segment {s} is no chain of constrained edges"
        );
    }
}
