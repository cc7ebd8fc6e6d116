//! Isotropic remeshing (Botsch and Kobbelt, 2004): repeatedly split edges longer than 4/3 of
//! the target length, collapse edges shorter than 4/5 of it (unless that makes an edge longer
//! than 4/3; two free ends merge at the midpoint, or at an end that lies nearer the planes of
//! the triangles around them, so that thin parts keep their tips), swap edges towards valence 6
//! (never bringing a triangle under 20 degrees where the pair was above it), relax vertices
//! tangentially (but bent tips) and project them back onto the input surface. Boundary and
//! feature vertices stay; boundary and feature lines are split and collapsed only along
//! themselves.

use super::smooth::{Smoothing, smooth_projected};
use super::swap::{SwapCriterion, swap_edges};
use crate::error::{Error, Result};
use crate::geom::nearest::SurfaceTree;
use crate::geom::vec3::{P3, dot, norm, sub, triangle_normal};
use crate::mesh::edges::{EdgeGroups, origin, target};
use crate::mesh::{MAX_COUNT, TriMesh};
use std::collections::HashMap;

/// Splits every manifold edge longer than `longest` at its midpoint; each triangle is cut by
/// the pattern of its split edges (one: two triangles; two: three, across the shorter
/// diagonal; three: four), so both sides of an edge agree and orientations are kept.
fn split_long_edges(mesh: &TriMesh, longest: f64) -> (TriMesh, usize) {
    let dim = mesh.dim();
    let tris = mesh.triangles();
    let mut coords = mesh.coords().to_vec();
    let mut pos: Vec<P3> = (0..mesh.num_vertices()).map(|v| mesh.point3(v)).collect();
    let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
    for g in EdgeGroups::new(mesh).iter() {
        if g.len() > 2 {
            continue;
        }
        let (a, b) = (origin(tris, g[0]), target(tris, g[0]));
        let d = sub(pos[a as usize], pos[b as usize]);
        if dot(d, d) > longest * longest {
            let m: P3 = std::array::from_fn(|i| 0.5 * (pos[a as usize][i] + pos[b as usize][i]));
            let id = pos.len() as u32;
            pos.push(m);
            coords.extend_from_slice(&m[..dim]);
            mid.insert((a.min(b), a.max(b)), id);
        }
    }
    let split = mid.len();
    let m = |a: u32, b: u32| mid.get(&(a.min(b), a.max(b))).copied();
    let len2 = |a: u32, b: u32| {
        let d = sub(pos[a as usize], pos[b as usize]);
        dot(d, d)
    };
    let mut out = Vec::with_capacity(tris.len() + 3 * split);
    for t in tris {
        let ms = [m(t[0], t[1]), m(t[1], t[2]), m(t[2], t[0])];
        match ms.iter().filter(|x| x.is_some()).count() {
            0 => out.push(*t),
            1 => {
                let i = ms.iter().position(|x| x.is_some()).unwrap();
                let (a, b, c, x) = (t[i], t[(i + 1) % 3], t[(i + 2) % 3], ms[i].unwrap());
                out.push([a, x, c]);
                out.push([x, b, c]);
            }
            2 => {
                // Rotate so that the unsplit edge is (c, a): splits x on (a, b), y on (b, c).
                let i = (0..3).find(|&i| ms[(i + 2) % 3].is_none()).unwrap();
                let (a, b, c) = (t[i], t[(i + 1) % 3], t[(i + 2) % 3]);
                let (x, y) = (ms[i].unwrap(), ms[(i + 1) % 3].unwrap());
                out.push([x, b, y]);
                if len2(a, y) <= len2(x, c) {
                    out.push([a, x, y]);
                    out.push([a, y, c]);
                } else {
                    out.push([a, x, c]);
                    out.push([x, y, c]);
                }
            }
            _ => {
                let [x, y, z] = ms.map(|v| v.unwrap());
                out.push([t[0], x, z]);
                out.push([x, t[1], y]);
                out.push([z, y, t[2]]);
                out.push([x, y, z]);
            }
        }
    }
    (TriMesh::from_parts_unchecked(dim, coords, out), split)
}

/// Remeshes `mesh` (manifold, consistently oriented) towards edges of `target_edge_length`
/// in `iterations` rounds.
///
/// Errors: `InvalidArgument` for a target length that is not positive and finite or so short
/// that the result would have more than [`MAX_COUNT`] triangles (the surface's area in
/// equilateral triangles of it), no rounds, or a feature angle outside [0, 180]; `Topology`
/// for a non-manifold or inconsistently oriented mesh (named).
pub fn remesh(
    mesh: &TriMesh,
    target_edge_length: f64,
    iterations: usize,
    feature_angle_deg: f64,
) -> Result<TriMesh> {
    remesh_with_progress(
        mesh,
        target_edge_length,
        iterations,
        feature_angle_deg,
        &mut |_| true,
    )
}

/// [`remesh`], calling `progress` with the fraction of rounds done after each round; when it
/// returns false the run stops with `Cancelled`.
pub fn remesh_with_progress(
    mesh: &TriMesh,
    target_edge_length: f64,
    iterations: usize,
    feature_angle_deg: f64,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<TriMesh> {
    if !(target_edge_length.is_finite() && target_edge_length > 0.0) {
        return Err(Error::invalid_argument(format!(
            "target_edge_length is {target_edge_length}; it must be finite and > 0"
        )));
    }
    crate::mesh::edges::check_feature_angle(feature_angle_deg)?;
    if iterations == 0 {
        return Err(Error::invalid_argument(
            "iterations is 0: no round would run, and the target length would go unused",
        ));
    }
    mesh.twins()?;
    // The result's size, the area in equilateral triangles of the target length: a length in
    // the wrong unit would otherwise split until memory runs out.
    let area: f64 = mesh
        .triangles()
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| mesh.point3(v as usize));
            0.5 * norm(triangle_normal(a, b, c))
        })
        .sum();
    let expected = area / (3f64.sqrt() / 4.0 * target_edge_length * target_edge_length);
    if expected > MAX_COUNT as f64 {
        return Err(Error::invalid_argument(format!(
            "target_edge_length is {target_edge_length:?}: the result would have some \
             {expected:.1e} triangles, more than the {MAX_COUNT} a mesh may hold"
        )));
    }
    let (longest, shortest) = (4.0 / 3.0 * target_edge_length, 0.8 * target_edge_length);
    let input = SurfaceTree::new(mesh);
    let mut m = mesh.clone();
    for round in 0..iterations {
        if !progress(round as f64 / iterations as f64) {
            return Err(Error::new(
                crate::ErrorKind::Cancelled,
                "the progress callback cancelled the remeshing",
            ));
        }
        // Splitting repeats until no edge is too long: one pass halves them.
        for _ in 0..32 {
            let (next, n) = split_long_edges(&m, longest);
            m = next;
            if n == 0 {
                break;
            }
        }
        m = crate::simplify::collapse_short_edges(&m, shortest, longest, feature_angle_deg);
        swap_edges(
            &mut m,
            SwapCriterion::Valence,
            feature_angle_deg,
            60.0,
            100,
            &|_, _| false,
        )?;
        smooth_projected(
            &mut m,
            Smoothing::Tangential,
            1,
            feature_angle_deg,
            &[],
            false,
        )?;
        // Every vertex back onto the input: collapses along curved boundary and feature lines
        // leave midpoints a little off them too.
        if m.dim() == 3 {
            let coords: Vec<f64> = (0..m.num_vertices())
                .flat_map(|v| {
                    let p = m.point3(v);
                    input.nearest(p).map_or(p, |n| n.point)
                })
                .collect();
            let tris = m.triangles().to_vec();
            m = TriMesh::from_parts_unchecked(3, coords, tris);
        }
    }
    Ok(m)
}
