//! SVG pictures of planar meshes: triangles coloured by their smallest angle, edges, optional
//! vertex labels and a Voronoi overlay.

use crate::mesh::TriMesh;
use std::fmt::Write;

/// What to draw beside the triangles.
#[derive(Debug, Clone, Default)]
pub struct SvgOptions {
    /// Draw each vertex's index.
    pub vertex_labels: bool,
    /// Closed polygons drawn over the mesh (Voronoi cells, say).
    pub overlay: Vec<Vec<[f64; 2]>>,
    /// Line segments drawn over the mesh (Voronoi edges, say).
    pub segments: Vec<[[f64; 2]; 2]>,
    /// Width of the picture in pixels (the height follows); 0 means 800.
    pub width: u32,
    /// A group per triangle (a partition's parts, say): triangles are then coloured by group
    /// instead of by their smallest angle. Empty: by angle.
    pub triangle_groups: Vec<u32>,
}

/// A distinct colour for group `g`: hues a golden angle apart, so neighbouring numbers differ.
fn group_colour(g: u32) -> String {
    let h = (g as f64 * 137.507_764) % 360.0;
    let (s, l) = (0.62, if g % 2 == 0 { 0.62 } else { 0.50 });
    let c = (1.0 - (2.0 * l - 1.0_f64).abs()) * s;
    let x = c * (1.0 - ((h / 60.0) % 2.0 - 1.0).abs());
    let (r, gr, b) = match (h / 60.0) as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - c / 2.0;
    let to = |v: f64| ((v + m) * 255.0).round().clamp(0.0, 255.0) as u8;
    format!("#{:02x}{:02x}{:02x}", to(r), to(gr), to(b))
}

/// Smallest angle of a triangle, in degrees.
pub fn min_angle_deg(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    use crate::geom::constructions::angle_at;
    angle_at(c, a, b)
        .min(angle_at(a, b, c))
        .min(angle_at(b, c, a))
        .to_degrees()
}

/// A colour from red (0°) through yellow to green (60°, the equilateral triangle).
fn angle_colour(deg: f64) -> String {
    let t = (deg / 60.0).clamp(0.0, 1.0);
    let (r, g) = if t < 0.5 {
        (255.0, 510.0 * t)
    } else {
        (510.0 * (1.0 - t), 255.0)
    };
    format!("#{:02x}{:02x}60", r as u8, g as u8)
}

/// The SVG text of a 2D mesh (a 3D mesh is drawn from above, by x and y).
pub fn render(mesh: &TriMesh, options: &SvgOptions) -> String {
    let p = |v: usize| {
        let q = mesh.point(v);
        [q[0], q[1]]
    };
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for v in 0..mesh.num_vertices() {
        for a in 0..2 {
            lo[a] = lo[a].min(p(v)[a]);
            hi[a] = hi[a].max(p(v)[a]);
        }
    }
    if mesh.num_vertices() == 0 {
        (lo, hi) = ([0.0, 0.0], [1.0, 1.0]);
    }
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(f64::MIN_POSITIVE);
    let width = if options.width == 0 {
        800
    } else {
        options.width
    } as f64;
    let scale = width / span * 0.96;
    let margin = width * 0.02;
    let height = (hi[1] - lo[1]) * scale + 2.0 * margin;
    // SVG's y axis points down: flip it.
    let xy = |q: [f64; 2]| {
        (
            (q[0] - lo[0]) * scale + margin,
            (hi[1] - q[1]) * scale + margin,
        )
    };
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r##"<g stroke="#203040" stroke-width="0.6" stroke-linejoin="round">"##
    );
    for (i, t) in mesh.triangles().iter().enumerate() {
        let [a, b, c] = t.map(|v| p(v as usize));
        let ((x0, y0), (x1, y1), (x2, y2)) = (xy(a), xy(b), xy(c));
        let fill = match options.triangle_groups.get(i) {
            Some(&g) => group_colour(g),
            None => angle_colour(min_angle_deg(a, b, c)),
        };
        let _ = writeln!(
            s,
            r#"<polygon points="{x0:.2},{y0:.2} {x1:.2},{y1:.2} {x2:.2},{y2:.2}" fill="{fill}"/>"#
        );
    }
    let _ = writeln!(s, "</g>");
    if !options.overlay.is_empty() {
        let _ = writeln!(
            s,
            r##"<g fill="none" stroke="#1f5fbf" stroke-width="1.2">"##
        );
        for poly in &options.overlay {
            let pts: Vec<String> = poly
                .iter()
                .map(|&q| {
                    let (x, y) = xy(q);
                    format!("{x:.2},{y:.2}")
                })
                .collect();
            let _ = writeln!(s, r#"<polygon points="{}"/>"#, pts.join(" "));
        }
        let _ = writeln!(s, "</g>");
    }
    if !options.segments.is_empty() {
        let _ = writeln!(s, r##"<g stroke="#1f5fbf" stroke-width="1.2">"##);
        for seg in &options.segments {
            let ((x0, y0), (x1, y1)) = (xy(seg[0]), xy(seg[1]));
            let _ = writeln!(
                s,
                r#"<line x1="{x0:.2}" y1="{y0:.2}" x2="{x1:.2}" y2="{y1:.2}"/>"#
            );
        }
        let _ = writeln!(s, "</g>");
    }
    if options.vertex_labels {
        let _ = writeln!(
            s,
            r#"<g font-family="sans-serif" font-size="10" fill="black">"#
        );
        for v in 0..mesh.num_vertices() {
            let (x, y) = xy(p(v));
            let _ = writeln!(
                s,
                r#"<text x="{:.2}" y="{:.2}">{v}</text>"#,
                x + 2.0,
                y - 2.0
            );
        }
        let _ = writeln!(s, "</g>");
    }
    let _ = writeln!(s, "</svg>");
    s
}

/// Two pictures from [`render`] side by side in one SVG.
pub fn side_by_side(left: &str, right: &str) -> String {
    let size = |svg: &str| -> (f64, f64) {
        let attr = |name: &str| {
            let at = svg
                .find(&format!("{name}=\""))
                .map(|i| i + name.len() + 2)
                .unwrap_or(0);
            svg[at..]
                .split('"')
                .next()
                .and_then(|v| v.parse().ok())
                .unwrap_or(0.0)
        };
        (attr("width"), attr("height"))
    };
    let ((wl, hl), (wr, hr)) = (size(left), size(right));
    let place = |svg: &str, x: f64| svg.replacen("<svg ", &format!("<svg x=\"{x:.0}\" "), 1);
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0}\" height=\"{:.0}\">\n{}{}</svg>\n",
        wl + wr,
        hl.max(hr),
        place(left, 0.0),
        place(right, wl)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_every_triangle_and_overlay() {
        let m = TriMesh::new(
            2,
            vec![0., 0., 1., 0., 0., 1., 1., 1.],
            vec![[0, 1, 2], [1, 3, 2]],
        )
        .unwrap();
        let svg = render(
            &m,
            &SvgOptions {
                vertex_labels: true,
                overlay: vec![vec![[0.0, 0.0], [1.0, 0.0], [0.5, 0.5]]],
                segments: vec![[[0.0, 0.0], [1.0, 1.0]]],
                width: 400,
                triangle_groups: vec![3, 4],
            },
        );
        // Coloured by group, not by angle: two distinct fills.
        assert!(svg.contains(&format!("fill=\"{}\"", group_colour(3))));
        assert_ne!(group_colour(3), group_colour(4));
        assert_eq!(svg.matches("<line").count(), 1);
        let both = side_by_side(&svg, &svg);
        assert!(both.contains(r#"width="800""#) && both.matches("<svg").count() == 3);
        assert_eq!(svg.matches("<polygon").count(), 3);
        assert_eq!(svg.matches("<text").count(), 4);
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert!(
            (min_angle_deg([0.0, 0.0], [1.0, 0.0], [0.5, 3f64.sqrt() / 2.0]) - 60.0).abs() < 1e-9
        );
    }
}
