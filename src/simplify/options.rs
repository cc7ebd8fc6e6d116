//! What a simplification is asked for, and what it gives back.

use crate::error::{Error, Result};
use crate::mesh::TriMesh;

/// How an edge is collapsed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Operator {
    /// Both ends merge at the position of least quadric error.
    #[default]
    EdgeCollapse,
    /// One end moves onto the other: the output's vertices are input vertices, unmoved.
    HalfEdgeCollapse,
    /// A vertex is removed and its hole triangulated anew, priced by quadric error as the
    /// collapses are; the hole's triangulation is the valid one of least quadric error, the
    /// better shaped between equal ones, or the one whose smallest angle is largest (see
    /// [`HoleFill`]). Interior vertices go, and so do a boundary's and a feature line's,
    /// the line running on through the new edge between the vertex's neighbours on it; corners
    /// stay, and the output's vertices are input vertices at their input positions (see
    /// [`super::removal`]).
    VertexRemoval,
}

/// What a collapse costs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Criterion {
    /// The quadric error of the merged vertex (Garland–Heckbert): squared distances to the
    /// planes of the input triangles it gathered and to the input's tangent planes at the
    /// input vertices it gathered (each of these counting as two triangles).
    #[default]
    Quadric,
    /// The one-sided distance from the input: the largest distance from the input vertices
    /// gathered into the two ends to the triangles around the merged vertex. Slower, and its
    /// error bound is a true distance.
    Distance,
}

/// How vertex removal fills the hole a removed vertex leaves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HoleFill {
    /// The valid triangulation of least error: the removed vertex's quadric integrated over
    /// the new triangles, so that the hole is filled along the planes the vertex stands for
    /// (across a crease or a ridge, the diagonal along it); the better shaped between equal
    /// ones.
    #[default]
    LeastError,
    /// The valid triangulation whose smallest angle is largest, the one of least error
    /// between equal ones: better shaped, farther from the input. To a tenth, the mean of
    /// the triangles' smallest angles comes to 30.2, 33.9 and 37.0 degrees on fandisk, the
    /// rocker-arm and the bunny, against 20.7, 22.6 and 29.6 under least error (edge
    /// collapse's 28.8 on the rocker-arm, 35.1 on the bunny), and the sampled Hausdorff error
    /// to 0.24, 0.64 and 0.52 % of the diagonal, against 0.063, 0.57 and 0.28 %.
    MaxMinAngle,
}

/// What to simplify to and what to keep.
#[derive(Debug, Clone, PartialEq)]
pub struct SimplifyOptions {
    /// Stop at this many triangles (0: unused).
    pub target_triangles: usize,
    /// Stop at this fraction of the input's triangles (0: unused).
    pub target_ratio: f64,
    /// Stop before a collapse whose error exceeds this, relative to the bounding-box diagonal
    /// (0: unused). The error is the root of the collapse's quadric error with unit weights
    /// (see [`Criterion::Quadric`]): at least the largest distance of the new vertex to the
    /// planes of the merged triangles.
    pub max_error: f64,
    /// The collapse operator.
    pub operator: Operator,
    /// Weight each triangle's plane by its area in the priority, counted in mean triangles so
    /// that the result does not depend on the mesh's units (the error bound stays
    /// unweighted).
    pub area_weighted: bool,
    /// The cost of a collapse (edge and half-edge collapse; vertex removal prices by the
    /// removed vertex's quadric error, see [`Operator::VertexRemoval`]).
    pub criterion: Criterion,
    /// How vertex removal fills its holes (vertex removal only: another operator with
    /// anything but the default is refused).
    pub hole_fill: HoleFill,
    /// Boundary vertices never move (true), or slide along the boundary held by boundary
    /// quadrics (false; under vertex removal they may be removed, the boundary running
    /// straight on between their neighbours, priced by the same quadrics).
    pub lock_boundary: bool,
    /// A hole whose boundary has shrunk to three edges may close: the collapse of one of its
    /// edges joins the other two into one interior edge, and the boundary loop is gone (the
    /// genus and the components are kept all the same: a gap between surfaces that touch at a
    /// vertex never closes). Off: every boundary loop is kept. Edge and half-edge collapse
    /// only, with the boundary free to move.
    pub close_holes: bool,
    /// Edges whose two triangles meet at more than this dihedral angle, degrees, are features
    /// kept like the boundary (0: no features): their vertices stay on them, corners where
    /// three or more meet never move, and an open line's ends move only along it (vertex
    /// removal takes a line's vertices out along it, and may take its ends).
    pub feature_angle_deg: f64,
    /// No triangle's normal may turn by more than this, degrees (default 60).
    pub max_normal_deviation_deg: f64,
    /// No collapse may make a triangle's smallest angle fall below this, degrees, unless it was
    /// already smaller, and no vertex removal may fill its hole with one sharper than both this
    /// and the triangles it replaces (default 5, for finite-element use; 0: no shape
    /// constraint, which is faster and leaves some slivers).
    pub min_angle_deg: f64,
    /// Vertices that must stay exactly where they are.
    pub locked: Vec<u32>,
    /// Collapse in one queue over the whole mesh, in exact cost order, as a progressive record
    /// does (its levels are these results). Off (default): edge and half-edge collapses of a
    /// mesh of 8192 triangles or more (with every edge of one or two triangles) run in two
    /// halves side by side, a queue each, up to near the goal, and one queue over the whole
    /// finishes; the result differs from one queue's in the order of collapses alone, not in
    /// what is kept, and is the same on any number of threads. On one thread the halves take
    /// turns, about a sixth slower than one queue (the bunny, fandisk, the rocker-arm), and one
    /// queue also takes less memory at its peak (the halves are copies: bunny-loop2 to a tenth,
    /// 261 MB against 422 MB): where a run has one core, one queue is the better choice.
    pub single_queue: bool,
}

impl SimplifyOptions {
    /// The triangle count a simplification of `input_triangles` stops at: the larger of the
    /// count and ratio targets (0 when neither is set). It may stop above it, where
    /// `max_error` is reached first or no collapse left passes the checks.
    pub fn target_count(&self, input_triangles: usize) -> usize {
        let mut t = 0usize;
        if self.target_triangles > 0 {
            t = t.max(self.target_triangles);
        }
        if self.target_ratio > 0.0 {
            t = t.max((self.target_ratio * input_triangles as f64).ceil() as usize);
        }
        t
    }
}

impl Default for SimplifyOptions {
    fn default() -> Self {
        SimplifyOptions {
            target_triangles: 0,
            target_ratio: 0.0,
            max_error: 0.0,
            operator: Operator::EdgeCollapse,
            area_weighted: false,
            criterion: Criterion::Quadric,
            hole_fill: HoleFill::LeastError,
            lock_boundary: false,
            close_holes: false,
            feature_angle_deg: 0.0,
            max_normal_deviation_deg: 60.0,
            min_angle_deg: 5.0,
            locked: Vec::new(),
            single_queue: false,
        }
    }
}

/// A simplified mesh.
#[derive(Debug, Clone)]
pub struct Simplified {
    /// The mesh; its vertices are the surviving input vertices in input order.
    pub mesh: TriMesh,
    /// The input vertex each output vertex comes from.
    pub vertex_origin: Vec<u32>,
    /// The input triangle each output triangle descends from (it kept that triangle's place and
    /// orientation through the collapses): per-triangle data such as region markers carry over.
    /// A degenerate cap flipped away before the collapses hands its place to half of the
    /// triangle across it, which then descends from the cap.
    pub triangle_origin: Vec<u32>,
    /// The largest error of a collapse made, relative to the bounding-box diagonal.
    pub error: f64,
    /// Collapses made.
    pub num_collapses: usize,
}

pub(super) fn check_options(mesh: &TriMesh, o: &SimplifyOptions) -> Result<()> {
    if o.target_triangles == 0 && o.target_ratio == 0.0 && o.max_error == 0.0 {
        return Err(Error::invalid_argument(
            "no stop criterion: set target_triangles, target_ratio or max_error",
        ));
    }
    if o.criterion == Criterion::Distance && o.operator == Operator::VertexRemoval {
        return Err(Error::invalid_argument(
            "the distance criterion prices collapses; vertex removal prices by quadric error",
        ));
    }
    if o.hole_fill != HoleFill::LeastError && o.operator != Operator::VertexRemoval {
        return Err(Error::invalid_argument(
            "hole_fill chooses how vertex removal fills its holes; the collapses make none",
        ));
    }
    if o.close_holes && o.operator == Operator::VertexRemoval {
        return Err(Error::invalid_argument(
            "close_holes closes holes by edge collapse; vertex removal keeps every boundary loop",
        ));
    }
    if o.close_holes && o.lock_boundary {
        return Err(Error::invalid_argument(
            "close_holes needs the boundary free to move, and lock_boundary holds it",
        ));
    }
    if o.target_triangles > mesh.num_triangles() {
        return Err(Error::invalid_argument(format!(
            "target_triangles is {}, more than the input's {} triangles",
            o.target_triangles,
            mesh.num_triangles()
        )));
    }
    if !(0.0..=1.0).contains(&o.target_ratio) {
        return Err(Error::invalid_argument(format!(
            "target_ratio is {}; it must be in [0, 1]",
            o.target_ratio
        )));
    }
    for (name, v) in [
        ("max_error", o.max_error),
        ("min_angle_deg", o.min_angle_deg),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(Error::invalid_argument(format!(
                "{name} is {v}; it must be finite and >= 0"
            )));
        }
    }
    crate::mesh::edges::check_feature_angle(o.feature_angle_deg)?;
    if !(o.max_normal_deviation_deg > 0.0 && o.max_normal_deviation_deg <= 180.0) {
        return Err(Error::invalid_argument(format!(
            "max_normal_deviation_deg is {}; it must be in (0, 180]",
            o.max_normal_deviation_deg
        )));
    }
    if o.min_angle_deg >= 60.0 {
        return Err(Error::invalid_argument(format!(
            "min_angle_deg is {}; it must be below 60",
            o.min_angle_deg
        )));
    }
    if let Some(&v) = o
        .locked
        .iter()
        .find(|&&v| v as usize >= mesh.num_vertices())
    {
        return Err(Error::invalid_argument(format!(
            "locked vertex {v} is out of range (the mesh has {} vertices)",
            mesh.num_vertices()
        )));
    }
    Ok(())
}
