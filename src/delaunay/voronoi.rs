//! The Voronoi diagram of a planar point set, the dual of its Delaunay triangulation:
//! circumcentres as vertices, one edge (or ray) per Delaunay edge, one cell per site, and
//! optionally every cell clipped to a box, to the convex hull or to a simple polygon.

use super::{Delaunay, DelaunayOptions, delaunay};
use crate::error::{Error, Result};
use crate::geom::constructions::circumcentre;
use crate::mesh::NONE;
use crate::mesh::edges::next;

/// What the cells are clipped to.
#[derive(Debug, Clone, PartialEq)]
pub enum Clip {
    /// Nothing: cells of hull sites are unbounded (their rays are in the edges).
    None,
    /// The box `[xmin, ymin, xmax, ymax]`.
    Box([f64; 4]),
    /// The convex hull of the points.
    Hull,
    /// A simple polygon, counter-clockwise or clockwise (x0 y0 x1 y1 ...).
    Polygon(Vec<[f64; 2]>),
}

/// One Voronoi edge: the dual of the Delaunay edge between two sites.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VoronoiEdge {
    /// The two sites it separates (the Delaunay edge, first to second counter-clockwise
    /// around the triangle of `from`).
    pub sites: [u32; 2],
    /// The Voronoi vertex it starts at.
    pub from: u32,
    /// The Voronoi vertex it ends at, or `NONE` for a ray (whose direction is in
    /// [`Voronoi::rays`]).
    pub to: u32,
}

/// A Voronoi diagram; see [`voronoi`].
#[derive(Debug, Clone)]
pub struct Voronoi {
    /// Vertex coordinates: the circumcentres of the Delaunay triangles (vertex `t` is that of
    /// triangle `t` of `delaunay.mesh`), followed, when clipped, by the points where cells
    /// meet the clip boundary.
    pub vertices: Vec<[f64; 2]>,
    /// The edges, one per Delaunay edge (unclipped).
    pub edges: Vec<VoronoiEdge>,
    /// The rays among the edges: (edge index, unit direction), one per hull edge.
    pub rays: Vec<(u32, [f64; 2])>,
    /// Cell of site `i`: `cell_vertices[cell_offsets[i]..cell_offsets[i + 1]]`, counter-clockwise.
    /// Unclipped, a hull site's cell lists its finite vertices from the one where the ray of
    /// its outgoing hull edge enters to the one where its incoming hull edge's ray leaves.
    /// Duplicates share the cell of the point they repeat; a site whose clipped cell is empty
    /// has no vertices.
    pub cell_offsets: Vec<u32>,
    /// See `cell_offsets`.
    pub cell_vertices: Vec<u32>,
    /// Per site: true when its cell is bounded (always, once clipped).
    pub bounded: Vec<bool>,
    /// The triangulation it is the dual of.
    pub delaunay: Delaunay,
}

/// Clips the convex polygon `poly` to the half-plane `n · p <= k` (Sutherland–Hodgman).
fn clip_half_plane(poly: &[[f64; 2]], n: [f64; 2], k: f64) -> Vec<[f64; 2]> {
    let side = |p: [f64; 2]| n[0] * p[0] + n[1] * p[1] - k;
    let mut out = Vec::with_capacity(poly.len() + 1);
    for i in 0..poly.len() {
        let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
        let (sp, sq) = (side(p), side(q));
        if sp <= 0.0 {
            out.push(p);
        }
        if (sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0) {
            let t = sp / (sp - sq);
            out.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
        }
    }
    out
}

/// Clips the (possibly non-convex) simple polygon `subject` by the convex polygon `clip`
/// (both counter-clockwise): the part of `subject` inside `clip`. Where that part has several
/// pieces they come joined along the boundary of `clip` by edges of zero width.
fn clip_by_convex(subject: &[[f64; 2]], clip: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut out = subject.to_vec();
    for i in 0..clip.len() {
        if out.is_empty() {
            break;
        }
        let (a, b) = (clip[i], clip[(i + 1) % clip.len()]);
        // Inside is to the left of a->b: n = (b - a) rotated clockwise.
        let n = [b[1] - a[1], a[0] - b[0]];
        out = clip_half_plane(&out, n, n[0] * a[0] + n[1] * a[1]);
    }
    out
}

fn signed_area(p: &[[f64; 2]]) -> f64 {
    (0..p.len())
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum::<f64>()
        / 2.0
}

/// The Voronoi diagram of the points `xy` (x0 y0 x1 y1 ...), clipped as `clip` says.
///
/// Errors: as for [`delaunay`]; `InvalidInput` for a box with min above max or non-finite
/// bounds, a polygon with fewer than 3 vertices, a non-finite vertex or zero area;
/// `InvalidInput` when the points are all collinear (the diagram is a set of parallel lines,
/// which this representation does not hold).
pub fn voronoi(xy: &[f64], clip: &Clip) -> Result<Voronoi> {
    let d = delaunay(xy, &DelaunayOptions::default())?;
    let n = xy.len() / 2;
    if n > 0 && d.mesh.num_triangles() == 0 {
        return Err(Error::invalid_input(
            "the points are collinear (or fewer than 3 are distinct): their Voronoi diagram has no vertex",
        ));
    }
    let p = |v: u32| [xy[2 * v as usize], xy[2 * v as usize + 1]];
    let tris = d.mesh.triangles();
    let twin = d.mesh.twins()?.to_vec();
    let mut vertices: Vec<[f64; 2]> = tris
        .iter()
        .map(|t| circumcentre(p(t[0]), p(t[1]), p(t[2])))
        .collect();

    let mut edges = Vec::with_capacity(twin.len() / 2 + d.hull.len());
    let mut rays = Vec::with_capacity(d.hull.len());
    for h in 0..twin.len() as u32 {
        let g = twin[h as usize];
        let flat = tris.as_flattened();
        let (a, b) = (flat[h as usize], flat[next(h) as usize]);
        if g == NONE {
            let (pa, pb) = (p(a), p(b));
            let dir = [pb[1] - pa[1], pa[0] - pb[0]];
            let len = dir[0].hypot(dir[1]);
            rays.push((edges.len() as u32, [dir[0] / len, dir[1] / len]));
            edges.push(VoronoiEdge {
                sites: [a, b],
                from: h / 3,
                to: NONE,
            });
        } else if g > h {
            edges.push(VoronoiEdge {
                sites: [a, b],
                from: h / 3,
                to: g / 3,
            });
        }
    }

    let flat = tris.as_flattened();
    let prev = |h: u32| if h % 3 == 0 { h + 2 } else { h - 1 };
    // The triangles around site v counter-clockwise, from its hull out-edge if it has one,
    // found by turning clockwise from any of its half-edges `h`.
    let ring = |h: u32, ts: &mut Vec<u32>, nbrs: &mut Vec<u32>| -> bool {
        let mut start = h;
        loop {
            let g = twin[start as usize];
            if g == NONE {
                break;
            }
            start = next(g);
            if start == h {
                break;
            }
        }
        ts.clear();
        nbrs.clear();
        let mut h = start;
        loop {
            ts.push(h / 3);
            nbrs.push(flat[next(h) as usize]);
            let back = prev(h);
            let g = twin[back as usize];
            if g == NONE {
                nbrs.push(flat[back as usize]);
                return false;
            }
            h = g;
            if h == start {
                return true;
            }
        }
    };
    let region: Option<Vec<[f64; 2]>> = match clip {
        Clip::None | Clip::Polygon(_) => None,
        Clip::Box(b) => {
            if !b.iter().all(|x| x.is_finite()) || b[0] >= b[2] || b[1] >= b[3] {
                return Err(Error::invalid_input(format!(
                    "the clip box {b:?} is empty or not finite"
                )));
            }
            Some(vec![[b[0], b[1]], [b[2], b[1]], [b[2], b[3]], [b[0], b[3]]])
        }
        Clip::Hull => Some(d.hull.iter().map(|&v| p(v)).collect()),
    };
    let domain: Option<Vec<[f64; 2]>> = match clip {
        Clip::Polygon(poly) => {
            if poly.len() < 3 {
                return Err(Error::invalid_input(format!(
                    "the clip polygon has {} vertices; at least 3 are needed",
                    poly.len()
                )));
            }
            if let Some(i) = poly
                .iter()
                .position(|q| !q[0].is_finite() || !q[1].is_finite())
            {
                return Err(Error::invalid_input(format!(
                    "clip polygon vertex {i} is not finite"
                )));
            }
            let area = signed_area(poly);
            if area == 0.0 {
                return Err(Error::invalid_input("the clip polygon has zero area"));
            }
            let mut q = poly.clone();
            if area < 0.0 {
                q.reverse();
            }
            Some(q)
        }
        _ => None,
    };
    // Unclipped cells of hull sites are truncated far away before clipping to a polygon.
    let far_box = |extent: &[[f64; 2]]| {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for q in extent.iter().chain(vertices.iter()) {
            for a in 0..2 {
                lo[a] = lo[a].min(q[a]);
                hi[a] = hi[a].max(q[a]);
            }
        }
        let pad = (hi[0] - lo[0]).max(hi[1] - lo[1]) + 1.0;
        vec![
            [lo[0] - pad, lo[1] - pad],
            [hi[0] + pad, lo[1] - pad],
            [hi[0] + pad, hi[1] + pad],
            [lo[0] - pad, hi[1] + pad],
        ]
    };
    let far = match (&region, &domain) {
        (Some(r), _) => far_box(r),
        (None, Some(dm)) => far_box(dm),
        _ => Vec::new(),
    };
    let start_region = match (&region, &domain) {
        (Some(r), _) => Some(r.clone()),
        (None, Some(_)) => Some(far.clone()),
        _ => None,
    };

    // Which circumcentres lie inside the clip region: a cell of an interior site whose
    // vertices all do needs no clipping. For the hull, a short walk from the triangle decides.
    let inside: Vec<bool> = match clip {
        Clip::None | Clip::Polygon(_) => vec![false; tris.len()],
        Clip::Box(b) => vertices
            .iter()
            .map(|q| q[0] >= b[0] && q[0] <= b[2] && q[1] >= b[1] && q[1] <= b[3])
            .collect(),
        Clip::Hull => {
            let view = super::triangulation::View {
                pts: xy,
                tris,
                twin: &twin,
            };
            (0..tris.len() as u32)
                .map(|t| {
                    !matches!(
                        view.locate(vertices[t as usize], t),
                        super::triangulation::Location::Outside(_)
                    )
                })
                .collect()
        }
    };
    // Sites are visited in the order of their first triangle (spatially coherent), each
    // cell written to its own range of the output, sized by the site's triangle count.
    let mut first_edge = vec![NONE; n];
    let mut count = vec![0u32; n + 1];
    for (h, &v) in flat.iter().enumerate() {
        if first_edge[v as usize] == NONE {
            first_edge[v as usize] = h as u32;
        }
        count[v as usize + 1] += 1;
    }
    let mut bounded = vec![false; n];
    let (mut ts, mut nbrs) = (Vec::new(), Vec::new());
    let cell_offsets: Vec<u32>;
    let mut cell_vertices: Vec<u32>;
    if start_region.is_none() {
        // Unclipped: a cell is its ring of circumcentres, one per incident triangle.
        for (v, &k) in d.duplicate_of.iter().enumerate() {
            if k != NONE {
                count[v + 1] = count[k as usize + 1];
            }
        }
        for v in 0..n {
            count[v + 1] += count[v];
        }
        cell_vertices = vec![0u32; count[n] as usize];
        for &v in flat {
            let h = first_edge[v as usize];
            if h == NONE {
                continue;
            }
            first_edge[v as usize] = NONE;
            bounded[v as usize] = ring(h, &mut ts, &mut nbrs);
            let at = count[v as usize] as usize;
            cell_vertices[at..at + ts.len()].copy_from_slice(&ts);
        }
        for (v, &k) in d.duplicate_of.iter().enumerate() {
            if k != NONE {
                let (s, e) = (count[k as usize] as usize, count[k as usize + 1] as usize);
                let at = count[v] as usize;
                cell_vertices.copy_within(s..e, at);
                bounded[v] = bounded[k as usize];
            }
        }
        cell_offsets = count;
    } else {
        let r0 = start_region.clone().unwrap();
        let mut cells: Vec<Vec<[f64; 2]>> = vec![Vec::new(); n];
        let mut own: Vec<Option<Vec<u32>>> = vec![None; n];
        for &v in flat {
            let h = first_edge[v as usize];
            if h == NONE {
                continue;
            }
            first_edge[v as usize] = NONE;
            let closed = ring(h, &mut ts, &mut nbrs);
            bounded[v as usize] = true;
            if domain.is_none() && closed && ts.iter().all(|&t| inside[t as usize]) {
                own[v as usize] = Some(ts.clone());
                continue;
            }
            let pv = p(v);
            let hull_clip = matches!(clip, Clip::Hull);
            let poly = if domain.is_none() && closed && hull_clip {
                // An interior site's cell crossing the hull: clip the cell to the hull.
                let poly: Vec<[f64; 2]> = ts.iter().map(|&t| vertices[t as usize]).collect();
                clip_by_convex(&poly, &r0)
            } else {
                // The region's part nearer to v than to each neighbour; for the hull, start
                // from a far box and clip to the hull last.
                let mut poly = if hull_clip { far.clone() } else { r0.clone() };
                for &u in &nbrs {
                    let pu = p(u);
                    let nrm = [pu[0] - pv[0], pu[1] - pv[1]];
                    let mid = [(pu[0] + pv[0]) / 2.0, (pu[1] + pv[1]) / 2.0];
                    poly = clip_half_plane(&poly, nrm, nrm[0] * mid[0] + nrm[1] * mid[1]);
                    if poly.is_empty() {
                        break;
                    }
                }
                match &domain {
                    Some(dm) if !poly.is_empty() => clip_by_convex(dm, &poly),
                    None if hull_clip && !poly.is_empty() => clip_by_convex(&poly, &r0),
                    _ => poly,
                }
            };
            cells[v as usize] = poly;
        }
        let mut offsets = vec![0u32; n + 1];
        cell_vertices = Vec::new();
        for v in 0..n {
            let owner = if d.duplicate_of[v] != NONE {
                d.duplicate_of[v] as usize
            } else {
                v
            };
            bounded[v] = bounded[owner];
            if let Some(ts) = &own[owner] {
                cell_vertices.extend_from_slice(ts);
            } else if d.duplicate_of[v] != NONE {
                let (s, e) = (offsets[owner] as usize, offsets[owner + 1] as usize);
                cell_vertices.extend_from_within(s..e);
            } else {
                for &q in &cells[v] {
                    cell_vertices.push(vertices.len() as u32);
                    vertices.push(q);
                }
            }
            offsets[v + 1] = cell_vertices.len() as u32;
        }
        cell_offsets = offsets;
    }
    Ok(Voronoi {
        vertices,
        edges,
        rays,
        cell_offsets,
        cell_vertices,
        bounded,
        delaunay: d,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::predicates::orient2d;

    use crate::test_rng::lcg;

    fn cell(v: &Voronoi, i: usize) -> Vec<[f64; 2]> {
        v.cell_vertices[v.cell_offsets[i] as usize..v.cell_offsets[i + 1] as usize]
            .iter()
            .map(|&k| v.vertices[k as usize])
            .collect()
    }

    #[test]
    fn box_clipped_cells_tile_the_box() {
        let mut s = 5;
        let xy: Vec<f64> = (0..2000).map(|_| lcg(&mut s)).collect();
        let v = voronoi(&xy, &Clip::Box([-0.5, -0.5, 1.5, 1.5])).unwrap();
        let total: f64 = (0..1000).map(|i| signed_area(&cell(&v, i))).sum();
        assert!((total - 4.0).abs() < 1e-9, "{total}");
        // Every cell contains its site, and is counter-clockwise.
        for i in 0..1000 {
            let c = cell(&v, i);
            assert!(signed_area(&c) > 0.0);
            let q = [xy[2 * i], xy[2 * i + 1]];
            assert!((0..c.len()).all(|k| orient2d(c[k], c[(k + 1) % c.len()], q) >= 0.0));
        }
    }

    #[test]
    fn hull_and_polygon_clips_tile_their_regions() {
        let mut s = 9;
        let mut xy: Vec<f64> = (0..1000).map(|_| lcg(&mut s)).collect();
        xy.extend_from_slice(&[xy[0], xy[1]]); // a duplicate shares its cell
        let v = voronoi(&xy, &Clip::Hull).unwrap();
        let hull: Vec<[f64; 2]> = v
            .delaunay
            .hull
            .iter()
            .map(|&k| [xy[2 * k as usize], xy[2 * k as usize + 1]])
            .collect();
        let total: f64 = (0..500).map(|i| signed_area(&cell(&v, i))).sum();
        assert!((total - signed_area(&hull)).abs() < 1e-9);
        assert_eq!(cell(&v, 500), cell(&v, 0));
        // An L-shaped domain (non-convex).
        let l = vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 0.5],
            [0.5, 0.5],
            [0.5, 1.0],
            [0.0, 1.0],
        ];
        let v = voronoi(&xy, &Clip::Polygon(l)).unwrap();
        let total: f64 = (0..500).map(|i| signed_area(&cell(&v, i))).sum();
        assert!((total - 0.75).abs() < 1e-9, "{total}");
    }

    #[test]
    fn unclipped_edges_and_rays() {
        let xy = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.5, 0.4];
        let v = voronoi(&xy, &Clip::None).unwrap();
        assert_eq!(v.edges.len(), 8);
        assert_eq!(v.edges.iter().filter(|e| e.to == NONE).count(), 4);
        assert!(v.bounded[4] && !v.bounded[0]);
        assert_eq!(v.cell_offsets[5] - v.cell_offsets[4], 4);
        assert!(voronoi(&[0.0, 0.0, 1.0, 1.0, 2.0, 2.0], &Clip::None).is_err());
        assert!(voronoi(&xy, &Clip::Box([1.0, 0.0, 0.0, 1.0])).is_err());
    }
}
