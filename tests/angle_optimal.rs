//! Brute force over every triangulation of small convex polygons: the farthest-point Delaunay
//! triangulation has the lexicographically smallest sorted angle sequence, the Delaunay one the
//! largest, the optimal-angle triangulations match the brute-force optima also with exactly
//! cocircular vertices, and the sharpest angle is the minimum over all triples.

use std::cmp::Ordering;
use umesh::delaunay::angle_optimal::{
    Objective, angle_sequence, compare_sequences, optimal_angle_triangulation,
};
use umesh::delaunay::farthest::{Criterion, sharpest_angle, triangulate_convex};
use umesh::geom::constructions::angle_at;

fn lcg(s: &mut u64) -> f64 {
    *s = s
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*s >> 11) as f64 / (1u64 << 53) as f64
}

/// Every triangulation of the convex polygon 0..m (as index triples into the polygon order).
fn all_triangulations(i: usize, j: usize) -> Vec<Vec<[u32; 3]>> {
    if j < i + 2 {
        return vec![Vec::new()];
    }
    let mut out = Vec::new();
    for k in i + 1..j {
        for l in all_triangulations(i, k) {
            for r in all_triangulations(k, j) {
                let mut t = l.clone();
                t.extend_from_slice(&r);
                t.push([i as u32, k as u32, j as u32]);
                out.push(t);
            }
        }
    }
    out
}

fn extremes(xy: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let m = xy.len() / 2;
    let seqs: Vec<Vec<f64>> = all_triangulations(0, m - 1)
        .iter()
        .map(|t| angle_sequence(xy, t))
        .collect();
    let min = seqs
        .iter()
        .min_by(|a, b| compare_sequences(a, b))
        .unwrap()
        .clone();
    let max = seqs
        .iter()
        .max_by(|a, b| compare_sequences(a, b))
        .unwrap()
        .clone();
    (min, max)
}

fn brute_sharpest(xy: &[f64]) -> f64 {
    let m = xy.len() / 2;
    let p = |i: usize| [xy[2 * i], xy[2 * i + 1]];
    let mut best = f64::INFINITY;
    for a in 0..m {
        for b in 0..m {
            for c in 0..m {
                if a != b && b != c && a != c {
                    best = best.min(angle_at(p(a), p(b), p(c)));
                }
            }
        }
    }
    best
}

/// A random strictly convex polygon of m vertices: m of the hull vertices of random points.
fn random_convex(m: usize, s: &mut u64) -> Vec<f64> {
    loop {
        let pts: Vec<f64> = (0..400).map(|_| lcg(s)).collect();
        let hull = umesh::delaunay::hull::convex_hull(&pts, false).unwrap();
        if hull.len() < m {
            continue;
        }
        let mut pick: Vec<usize> = (0..hull.len()).collect();
        for i in 0..hull.len() {
            let j = i + (lcg(s) * (hull.len() - i) as f64) as usize;
            pick.swap(i, j);
        }
        let mut pick = pick[..m].to_vec();
        pick.sort();
        return pick
            .iter()
            .flat_map(|&k| [pts[2 * hull[k] as usize], pts[2 * hull[k] as usize + 1]])
            .collect();
    }
}

/// Integer points on x² + y² = 5⁴·13², in angular order.
fn circle_points() -> Vec<[f64; 2]> {
    let r2 = 625i64 * 169;
    let mut p: Vec<[f64; 2]> = Vec::new();
    for x in -325i64..=325 {
        for y in -325i64..=325 {
            if x * x + y * y == r2 {
                p.push([x as f64, y as f64]);
            }
        }
    }
    p.sort_by(|a, b| a[1].atan2(a[0]).total_cmp(&b[1].atan2(b[0])));
    p
}

fn check(xy: &[f64], what: &str) {
    let (min, max) = extremes(xy);
    let poly: Vec<u32> = (0..xy.len() as u32 / 2).collect();
    for (objective, want) in [(Objective::LexMin, &min), (Objective::MaxMin, &max)] {
        let t = optimal_angle_triangulation(xy, objective).unwrap();
        assert_eq!(t.len(), poly.len() - 2);
        let got = angle_sequence(xy, &t);
        assert_eq!(
            compare_sequences(&got, want),
            Ordering::Equal,
            "{what} {objective:?}"
        );
    }
    let (_, _, _, sharp) = sharpest_angle(xy).unwrap();
    assert!(
        (sharp - brute_sharpest(xy)).abs() <= 1e-12,
        "{what}: sharpest angle"
    );
}

#[test]
fn random_convex_polygons() {
    let mut s = 17;
    for m in 3..=11 {
        for k in 0..(if m <= 8 { 40 } else { 8 }) {
            let xy = random_convex(m, &mut s);
            check(&xy, &format!("random {m}-gon #{k}"));
            // In general position the Chew triangulations are exactly the extremes.
            let poly: Vec<u32> = (0..m as u32).collect();
            let (min, max) = extremes(&xy);
            let f = angle_sequence(&xy, &triangulate_convex(&xy, &poly, Criterion::Farthest));
            let d = angle_sequence(&xy, &triangulate_convex(&xy, &poly, Criterion::Delaunay));
            assert_eq!(compare_sequences(&f, &min), Ordering::Equal);
            assert_eq!(compare_sequences(&d, &max), Ordering::Equal);
        }
    }
}

#[test]
fn exactly_cocircular_polygons() {
    let circle = circle_points();
    assert!(circle.len() >= 12, "{}", circle.len());
    let mut s = 5;
    for m in 4..=11 {
        for k in 0..12 {
            let mut pick: Vec<usize> = (0..circle.len()).collect();
            for i in 0..circle.len() {
                let j = i + (lcg(&mut s) * (circle.len() - i) as f64) as usize;
                pick.swap(i, j);
            }
            let mut pick = pick[..m].to_vec();
            pick.sort();
            let xy: Vec<f64> = pick.iter().flat_map(|&i| circle[i]).collect();
            check(&xy, &format!("cocircular {m}-gon #{k}"));
        }
    }
    // A regular hexagon's worth of ties: every other point of a symmetric set.
    let sym: Vec<f64> = [[325.0, 0.0], [0.0, 325.0], [-325.0, 0.0], [0.0, -325.0]]
        .iter()
        .flatten()
        .copied()
        .collect();
    check(&sym, "square");
}

#[test]
fn bad_polygons_are_named() {
    let reflex = [0.0, 0.0, 2.0, 0.0, 1.0, 0.5, 2.0, 2.0, 0.0, 2.0];
    let e = optimal_angle_triangulation(&reflex, Objective::LexMin).unwrap_err();
    assert!(
        e.message().contains("vertex 2") && e.message().contains("reflex"),
        "{e}"
    );
    let straight = [0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 1.0, 1.0];
    assert!(
        sharpest_angle(&straight)
            .unwrap_err()
            .message()
            .contains("vertex 1")
    );
    assert!(sharpest_angle(&[0.0, 0.0, 1.0, 0.0]).is_err());
    assert!(
        sharpest_angle(&[0.0, 0.0, 1.0, f64::NAN, 0.0, 1.0])
            .unwrap_err()
            .message()
            .contains("point 1")
    );
    // Clockwise input is fine.
    assert!(sharpest_angle(&[0.0, 0.0, 0.0, 1.0, 1.0, 0.0]).is_ok());
}
