//! The `umesh` command-line tool.

use clap::{Parser, Subcommand};

/// println! that ends the program quietly when stdout is closed (`umesh info x | head`), where
/// println! would panic.
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write;
        if writeln!(std::io::stdout(), $($t)*).is_err() {
            std::process::exit(0);
        }
    }};
}
use std::path::PathBuf;
use std::process::ExitCode;
use umesh::delaunay::voronoi::Clip;
use umesh::delaunay::{Algorithm, DelaunayOptions};
use umesh::ffi::umesh_status;
use umesh::io::svg::SvgOptions;
use umesh::{Error, Topology, TriMesh};

/// Unstructured triangle meshes: inspect, convert, generate.
#[derive(Parser)]
#[command(name = "umesh", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print a mesh's counts, topology (per component), Euler relations and quality.
    Info {
        /// A mesh file (.off .obj .stl .ply .ele .msh .vtk .cgns .wrl .iv).
        file: PathBuf,
    },
    /// Convert a mesh file to another format, markers kept where both formats have them.
    Convert {
        /// The input mesh file.
        input: PathBuf,
        /// The output mesh file.
        output: PathBuf,
        /// The output format, when not the extension's default: off obj stl stl-ascii ply
        /// ply-be ply-ascii triangle msh msh-binary msh22 msh22-binary vtk vtk-ascii
        /// vtk-polydata vtk-polydata-ascii vtu vtu-ascii cgns.
        #[arg(long)]
        format: Option<String>,
    },
    /// Repair a mesh: weld, cut non-manifold edges and vertices apart, orient consistently and
    /// outward, remove small components. Without step flags, does --manifold --orient.
    Repair {
        /// The input mesh file.
        input: PathBuf,
        /// The output mesh file.
        output: PathBuf,
        /// Merge vertices closer than this first (0: equal positions).
        #[arg(long)]
        weld: Option<f64>,
        /// Make each component consistently oriented, closed ones outward.
        #[arg(long)]
        orient: bool,
        /// Cut non-manifold edges and vertices apart.
        #[arg(long)]
        manifold: bool,
        /// Remove components of fewer triangles than this.
        #[arg(long, default_value_t = 0)]
        min_component: usize,
    },
    /// Delaunay triangulation of a point file (.node, plain "x y" text, or binary).
    Delaunay {
        /// The points.
        points: PathBuf,
        /// The mesh file to write, in the format its extension names.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// An SVG picture to write, triangles coloured by their smallest angle.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// The algorithm.
        #[arg(long, value_enum, default_value = "auto")]
        algorithm: AlgorithmArg,
        /// Label the vertices in the picture (with --svg).
        #[arg(long)]
        labels: bool,
    },
    /// Voronoi diagram of a point file, drawn over its Delaunay triangulation.
    Voronoi {
        /// The points.
        points: PathBuf,
        /// The SVG picture to write.
        #[arg(long)]
        svg: PathBuf,
        /// What to clip the cells to.
        #[arg(long, value_enum, default_value = "hull")]
        clip: ClipArg,
    },
    /// Constrained Delaunay triangulation of a planar straight-line graph (Triangle's .poly).
    Mesh {
        /// The graph.
        poly: PathBuf,
        /// The mesh file to write, in the format its extension names.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// An SVG picture to write.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// Keep the whole convex hull as the domain (only holes are removed).
        #[arg(long)]
        convex_hull: bool,
        /// Reject crossing segments instead of splitting them where they cross.
        #[arg(long)]
        no_split_crossing: bool,
        /// Refine until every triangle has this smallest angle (degrees).
        #[arg(long, default_value_t = 0.0)]
        min_angle: f64,
        /// Refine until no triangle is larger than this.
        #[arg(long, default_value_t = 0.0)]
        max_area: f64,
        /// At most this many points added by refinement.
        #[arg(long)]
        max_steiner: Option<usize>,
        /// Conforming Delaunay: split segments until the whole mesh is Delaunay.
        #[arg(long)]
        conforming: bool,
        /// Add no point on boundary segments.
        #[arg(long)]
        no_boundary_steiner: bool,
        /// Frontal point placement: rows of near-equilateral triangles grown from the boundary.
        #[arg(long)]
        frontal: bool,
        /// Passes of smoothing of the added interior points (0: none).
        #[arg(long, default_value_t = 0, value_parser = clap::value_parser!(u32).range(0..=umesh::refine::quality::MAX_SMOOTHING_PASSES as i64))]
        smooth: u32,
    },
    /// Mesh an airfoil (Selig .dat) as a hole in a far-field box, graded away from it.
    Airfoil {
        /// The airfoil coordinates.
        file: PathBuf,
        /// Half-size of the far-field box, in chords.
        #[arg(long, default_value_t = 20.0)]
        farfield: f64,
        /// Edge length wanted at the airfoil.
        #[arg(long, default_value_t = 0.005)]
        size_near: f64,
        /// Growth of the edge length per its own length away from the airfoil (1.2: 20%).
        #[arg(long, default_value_t = 1.2)]
        growth: f64,
        /// Smallest angle, degrees.
        #[arg(long, default_value_t = 30.0)]
        min_angle: f64,
        /// The mesh file to write, in the format its extension names.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// An SVG picture of the whole mesh.
        #[arg(long)]
        svg: Option<PathBuf>,
    },
    /// Mesh the built-in plate with three holes at 30 degrees; write demo.vtk and demo.svg.
    Demo {
        /// The folder to write into.
        #[arg(short, long, default_value = ".")]
        output: PathBuf,
    },
    /// Delaunay and farthest-point Delaunay triangulations of a point file side by side, the
    /// latter with its farthest-point Voronoi diagram.
    Farthest {
        /// The points.
        points: PathBuf,
        /// The SVG picture to write.
        #[arg(long)]
        svg: PathBuf,
    },
    /// Renumber a mesh's vertices (and triangles) for a narrow band or for locality.
    Reorder {
        /// The input mesh file.
        input: PathBuf,
        /// The renumbered mesh file.
        output: PathBuf,
        /// The ordering.
        #[arg(long, value_enum, default_value = "rcm")]
        method: OrderingArg,
    },
    /// Partition a mesh's triangles (or vertices) for a parallel run; print the metrics and
    /// the communication rounds.
    Partition(PartitionArgs),
    /// Simplify a mesh by quadric-error edge collapses, keeping its topology.
    Simplify {
        /// The input mesh file.
        input: PathBuf,
        /// The simplified mesh file.
        output: PathBuf,
        /// Keep this fraction of the triangles.
        #[arg(long)]
        ratio: Option<f64>,
        /// Keep this many triangles.
        #[arg(long)]
        triangles: Option<i32>,
        /// Stop before an error above this, relative to the bounding-box diagonal.
        #[arg(long)]
        max_error: Option<f64>,
        /// The collapse operator.
        #[arg(long, value_enum, default_value = "edge")]
        operator: CollapseArg,
        /// How vertex removal fills its holes (--operator vertex-removal only).
        #[arg(long, value_enum, default_value = "least-error")]
        hole_fill: HoleFillArg,
        /// Boundary vertices never move (nor, under vertex removal, go).
        #[arg(long)]
        keep_boundary: bool,
        /// Let a hole whose boundary has shrunk to three edges close (the genus is kept).
        #[arg(long)]
        close_holes: bool,
        /// Keep edges sharper than this dihedral angle (degrees) as features.
        #[arg(long, default_value_t = 0.0)]
        feature_angle: f64,
        /// Refuse collapses that make a smallest angle fall below this (degrees; 0: no shape
        /// constraint, faster).
        #[arg(long, default_value_t = umesh::simplify::SimplifyOptions::default().min_angle_deg)]
        min_angle: f64,
        /// Refuse collapses that turn a triangle's normal by more than this (degrees).
        #[arg(long, default_value_t = umesh::simplify::SimplifyOptions::default().max_normal_deviation_deg)]
        max_normal_deviation: f64,
        /// Weight each triangle's plane by its area, counted in mean triangles, in the
        /// collapse costs.
        #[arg(long)]
        area_weighted: bool,
        /// Price collapses by the distance from the input instead of the quadric error.
        #[arg(long)]
        distance: bool,
        /// Collapse in one queue over the whole mesh, in exact cost order (by default a large
        /// mesh runs in two halves side by side up to near the target).
        #[arg(long)]
        single_queue: bool,
    },
    /// Improve a mesh in place: edge swaps for a cost, then smoothing.
    Optimize {
        /// The input mesh file.
        input: PathBuf,
        /// The improved mesh file.
        output: PathBuf,
        /// The swap cost.
        #[arg(long, value_enum, default_value = "max-min-angle")]
        swap: SwapArg,
        /// The smoothing.
        #[arg(long, value_enum, default_value = "none")]
        smooth: SmoothArg,
        /// Smoothing rounds (with --smooth; 5 unless set).
        #[arg(long)]
        iterations: Option<usize>,
        /// Keep edges sharper than this dihedral angle (degrees) and fix their vertices.
        #[arg(long, default_value_t = 0.0)]
        feature_angle: f64,
    },
    /// Remesh a surface towards edges of one length (isotropic remeshing).
    Remesh {
        /// The input mesh file.
        input: PathBuf,
        /// The remeshed file.
        output: PathBuf,
        /// The target edge length.
        #[arg(long)]
        length: f64,
        /// Rounds of split, collapse, swap, relax and project.
        #[arg(long, default_value_t = 5)]
        iterations: usize,
        /// Keep edges sharper than this dihedral angle (degrees) as features.
        #[arg(long, default_value_t = 0.0)]
        feature_angle: f64,
    },
    /// Orient a mesh's edges with the fewest out-edges per vertex (3 on planar meshes).
    Orient {
        /// The mesh file.
        input: PathBuf,
    },
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum SwapArg {
    /// No swaps.
    None,
    /// In-circle (planar meshes).
    Delaunay,
    /// Raise the smallest angle.
    MaxMinAngle,
    /// Lower the angle between neighbouring normals.
    Dihedral,
    /// Bring valences to 6 (4 on the boundary).
    Valence,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum SmoothArg {
    /// No smoothing.
    None,
    /// Laplacian.
    Laplacian,
    /// Taubin (no shrinking).
    Taubin,
    /// Tangential, projected back onto the input.
    Tangential,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum CollapseArg {
    /// Both ends merge at the point of least error.
    Edge,
    /// One end moves onto the other (vertices stay input vertices).
    HalfEdge,
    /// Vertices are removed and their holes triangulated anew (along boundaries and feature
    /// lines too; vertices stay input vertices).
    VertexRemoval,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum HoleFillArg {
    /// The valid triangulation of least quadric error, the better shaped between equal ones.
    LeastError,
    /// The valid triangulation whose smallest angle is largest (better shaped, farther from
    /// the input).
    MaxMinAngle,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum OrderingArg {
    /// Cuthill-McKee.
    Cm,
    /// Reverse Cuthill-McKee.
    Rcm,
    /// Reverse Cuthill-McKee, then Rosen's exchanges.
    Rosen,
    /// Sloan's profile reduction.
    Sloan,
    /// Hilbert curve of the coordinates.
    Hilbert,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum PartitionArg {
    /// Multilevel k-way.
    Multilevel,
    /// Recursive coordinate bisection.
    Rcb,
    /// Recursive inertial bisection.
    Inertial,
    /// Cuthill-McKee level sets.
    Levelset,
    /// Recursive spectral bisection.
    Spectral,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum AlgorithmArg {
    Auto,
    Incremental,
    DivideAndConquer,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum ClipArg {
    /// The convex hull of the points.
    Hull,
    /// The bounding box of the points, enlarged by a tenth on each side.
    Box,
}

fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

fn print_info(path: &std::path::Path, m: &TriMesh, t: &Topology) {
    say!("file                  {}", path.display());
    say!("dimension             {}", m.dim());
    say!(
        "vertices              {} ({} isolated)",
        t.num_vertices,
        t.num_isolated_vertices
    );
    say!("edges                 {}", t.num_edges);
    say!("triangles             {}", t.num_triangles);
    say!("boundary edges        {}", t.num_boundary_edges);
    say!("boundary loops        {}", t.num_boundary_loops);
    say!("non-manifold edges    {}", t.num_nonmanifold_edges);
    say!("non-manifold vertices {}", t.num_nonmanifold_vertices);
    say!("components            {}", t.num_components);
    say!("euler characteristic  {}", t.euler_characteristic);
    match t.genus {
        Some(g) => say!("genus                 {g}"),
        None => say!("genus                 undefined (non-manifold edge or non-orientable)"),
    }
    say!("manifold              {}", yes(t.is_manifold));
    say!("orientable            {}", yes(t.is_orientable));
    say!("consistently oriented {}", yes(t.is_consistently_oriented));
    say!("closed                {}", yes(t.is_closed));
    if m.num_vertices() > 0 {
        let d = m.dim();
        let (mut lo, mut hi) = (vec![f64::INFINITY; d], vec![f64::NEG_INFINITY; d]);
        for p in m.coords().chunks_exact(d) {
            for a in 0..d {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        say!("bounding box          {lo:?} .. {hi:?}");
    }
    // Euler's formula with the handshake lemma 2E = 3F + B (edges of two triangles):
    // F = 2V - 2χ - B and E = 3V - 3χ - B, χ = Σ (2 - 2g - b) over components.
    let v = (t.num_vertices - t.num_isolated_vertices) as i64;
    let (e, f, b, chi) = (
        t.num_edges as i64,
        t.num_triangles as i64,
        t.num_boundary_edges as i64,
        t.euler_characteristic,
    );
    let holds = |x: bool| {
        if x {
            "holds"
        } else {
            "fails: non-manifold edges"
        }
    };
    say!(
        "F = 2V - 2χ - B       {f} = 2·{v} - 2·{chi} - {b} = {}  {}",
        2 * v - 2 * chi - b,
        holds(f == 2 * v - 2 * chi - b)
    );
    say!(
        "E = 3V - 3χ - B       {e} = 3·{v} - 3·{chi} - {b} = {}  {}",
        3 * v - 3 * chi - b,
        holds(e == 3 * v - 3 * chi - b)
    );
    if t.num_triangles > 0 {
        let comp = umesh::mesh::repair::components(m);
        let mut ids: Vec<u32> = comp.clone();
        ids.sort_unstable();
        ids.dedup();
        if ids.len() > 1 {
            say!("per component (first 20 of {}):", ids.len());
            for &c in ids.iter().take(20) {
                let tris: Vec<[u32; 3]> = m
                    .triangles()
                    .iter()
                    .zip(&comp)
                    .filter(|(_, k)| **k == c)
                    .map(|(t, _)| *t)
                    .collect();
                let sub = TriMesh::new(m.dim(), m.coords().to_vec(), tris).expect("a sub-mesh");
                let st = umesh::topology(&sub);
                say!(
                    "  component {c:>7}: {:>7} triangles, {:>3} boundary loops, χ {:>4}, genus {}",
                    st.num_triangles,
                    st.num_boundary_loops,
                    st.euler_characteristic,
                    st.genus.map_or("n/a".to_string(), |g| g.to_string())
                );
            }
        }
        let (q, _) = umesh::mesh::quality::quality(m, false);
        say!(
            "angles                min {:.3}°, max {:.3}°, mean smallest {:.3}°",
            q.min_angle,
            q.max_angle,
            q.mean_min_angle
        );
        say!(
            "radius ratio          min {:.4}, mean {:.4}",
            q.min_radius_ratio,
            q.mean_radius_ratio
        );
        say!(
            "aspect ratio          max {:.4}, mean {:.4}",
            q.max_aspect_ratio,
            q.mean_aspect_ratio
        );
        say!(
            "area                  min {:.6e}, max {:.6e}",
            q.min_area,
            q.max_area
        );
        say!("degenerate triangles  {}", q.num_degenerate);
        let hist: Vec<String> = q
            .min_angle_histogram
            .iter()
            .map(|c| c.to_string())
            .collect();
        say!("smallest angle by 5°  {}", hist.join(" "));
    }
}

/// Checks the mesh files `command` will write before it runs: a long run should not end on an
/// unknown or read-only extension.
fn check_mesh_outputs(command: &Command) -> Result<(), Error> {
    let outputs: Vec<&PathBuf> = match command {
        Command::Convert {
            output,
            format: None,
            ..
        }
        | Command::Repair { output, .. }
        | Command::Reorder { output, .. }
        | Command::Simplify { output, .. }
        | Command::Optimize { output, .. }
        | Command::Remesh { output, .. } => vec![output],
        Command::Delaunay { output, .. }
        | Command::Mesh { output, .. }
        | Command::Airfoil { output, .. } => output.iter().collect(),
        _ => Vec::new(),
    };
    for path in outputs {
        umesh::io::writable_format(path)?;
    }
    Ok(())
}

fn run(cli: Cli) -> Result<(), Error> {
    check_mesh_outputs(&cli.command)?;
    match cli.command {
        Command::Info { file } => {
            let m = umesh::io::read(&file)?;
            print_info(&file, &m, &umesh::topology(&m));
        }
        Command::Reorder {
            input,
            output,
            method,
        } => reorder(&input, &output, method)?,
        Command::Partition(args) => partition(args)?,
        Command::Simplify {
            input,
            output,
            ratio,
            triangles,
            max_error,
            operator,
            hole_fill,
            keep_boundary,
            close_holes,
            feature_angle,
            min_angle,
            max_normal_deviation,
            area_weighted,
            distance,
            single_queue,
        } => {
            use umesh::simplify::{Criterion, HoleFill, Operator, SimplifyOptions};
            let m = umesh::io::read(&input)?;
            let target_triangles = match triangles {
                Some(t) => usize::try_from(t).map_err(|_| {
                    Error::invalid_argument(format!("--triangles is {t}; it must be >= 0"))
                })?,
                None => 0,
            };
            let o = SimplifyOptions {
                target_triangles,
                target_ratio: ratio.unwrap_or(0.0),
                max_error: max_error.unwrap_or(0.0),
                operator: match operator {
                    CollapseArg::Edge => Operator::EdgeCollapse,
                    CollapseArg::HalfEdge => Operator::HalfEdgeCollapse,
                    CollapseArg::VertexRemoval => Operator::VertexRemoval,
                },
                hole_fill: match hole_fill {
                    HoleFillArg::LeastError => HoleFill::LeastError,
                    HoleFillArg::MaxMinAngle => HoleFill::MaxMinAngle,
                },
                lock_boundary: keep_boundary,
                close_holes,
                feature_angle_deg: feature_angle,
                min_angle_deg: min_angle,
                max_normal_deviation_deg: max_normal_deviation,
                area_weighted,
                criterion: if distance {
                    Criterion::Distance
                } else {
                    Criterion::Quadric
                },
                single_queue,
                ..Default::default()
            };
            let start = std::time::Instant::now();
            let bar = long_run_bar(m.num_triangles(), "simplifying");
            let s = umesh::simplify::simplify_with_progress(&m, &o, &mut |f| {
                if let Some(b) = &bar {
                    b.set_position((f * 1000.0) as u64);
                }
                true
            })?;
            if let Some(b) = bar {
                b.finish_and_clear();
            }
            let target = o.target_count(m.num_triangles());
            let (steps, step) = if o.operator == Operator::VertexRemoval {
                ("removals", "removal")
            } else {
                ("collapses", "collapse")
            };
            let criterion = if o.criterion == Criterion::Distance {
                "distance"
            } else {
                "quadric"
            };
            // Short of the target with no error bound to stop it: the checks held it.
            let short = if o.max_error == 0.0 && s.mesh.num_triangles() > target {
                format!(" (short of the target {target}: no {step} left keeps the mesh valid)")
            } else {
                String::new()
            };
            say!(
                "{} -> {} triangles by {} {steps} in {:.3} s, {criterion} error {:.3e} of the \
                 diagonal{short}",
                m.num_triangles(),
                s.mesh.num_triangles(),
                s.num_collapses,
                start.elapsed().as_secs_f64(),
                s.error,
            );
            umesh::io::write(&s.mesh, &output)?;
            say!("wrote {}", output.display());
        }
        Command::Optimize {
            input,
            output,
            swap,
            smooth,
            iterations,
            feature_angle,
        } => {
            use umesh::optimize::{OptimizeOptions, Smoothing, SwapCriterion, optimize};
            if iterations.is_some() && matches!(smooth, SmoothArg::None) {
                return Err(Error::invalid_argument(
                    "--iterations counts smoothing rounds: it needs --smooth",
                ));
            }
            let mut m = umesh::io::read(&input)?;
            let o = OptimizeOptions {
                swap: match swap {
                    SwapArg::None => None,
                    SwapArg::Delaunay => Some(SwapCriterion::Delaunay),
                    SwapArg::MaxMinAngle => Some(SwapCriterion::MaxMinAngle),
                    SwapArg::Dihedral => Some(SwapCriterion::DihedralSmoothness),
                    SwapArg::Valence => Some(SwapCriterion::Valence),
                },
                smoothing: match smooth {
                    SmoothArg::None => None,
                    SmoothArg::Laplacian => Some(Smoothing::Laplacian),
                    SmoothArg::Taubin => Some(Smoothing::Taubin),
                    SmoothArg::Tangential => Some(Smoothing::Tangential),
                },
                smoothing_iterations: if matches!(smooth, SmoothArg::None) {
                    0
                } else {
                    iterations.unwrap_or(5)
                },
                feature_angle_deg: feature_angle,
                ..Default::default()
            };
            let start = std::time::Instant::now();
            // Swaps and smoothing report no fractions: a spinner shows the run is alive.
            let spinner = (m.num_triangles() > LONG_RUN_TRIANGLES).then(|| {
                let s = indicatif::ProgressBar::new_spinner();
                s.set_message("optimising");
                s.enable_steady_tick(std::time::Duration::from_millis(120));
                s
            });
            let swaps = optimize(&mut m, &o, &|_, _| false)?;
            if let Some(s) = spinner {
                s.finish_and_clear();
            }
            say!("{swaps} swaps in {:.3} s", start.elapsed().as_secs_f64());
            umesh::io::write(&m, &output)?;
            say!("wrote {}", output.display());
        }
        Command::Remesh {
            input,
            output,
            length,
            iterations,
            feature_angle,
        } => {
            let m = umesh::io::read(&input)?;
            let start = std::time::Instant::now();
            let bar = long_run_bar(m.num_triangles(), "remeshing");
            let r = umesh::optimize::remesh_with_progress(
                &m,
                length,
                iterations,
                feature_angle,
                &mut |f| {
                    if let Some(b) = &bar {
                        b.set_position((f * 1000.0) as u64);
                    }
                    true
                },
            )?;
            if let Some(b) = bar {
                b.finish_and_clear();
            }
            say!(
                "{} -> {} triangles in {:.3} s",
                m.num_triangles(),
                r.num_triangles(),
                start.elapsed().as_secs_f64()
            );
            umesh::io::write(&r, &output)?;
            say!("wrote {}", output.display());
        }
        Command::Orient { input } => {
            let m = umesh::io::read(&input)?;
            let g = umesh::graph::Graph::of_mesh(&m, umesh::graph::MeshGraph::Vertex);
            let start = std::time::Instant::now();
            let o = umesh::graph::orient_mesh(&m);
            say!(
                "{} vertices, {} edges: at most {} out-edges per vertex (the optimum){}, in {:.3} s; \
                 {} bytes against {} for the CSR graph",
                g.num_vertices(),
                g.num_edges(),
                o.max_out_degree(),
                if o.reduction_completed {
                    ", by the linear-time planar reduction"
                } else {
                    ", the planar reduction finished by path reversal"
                },
                start.elapsed().as_secs_f64(),
                o.bytes(),
                4 * (g.xadj().len() + g.adjncy().len())
            );
        }
        Command::Convert {
            input,
            output,
            format,
        } => {
            let f = umesh::io::read_file(&input)?;
            let fmt = match format {
                Some(name) => umesh::io::Format::from_name(&name).ok_or_else(|| {
                    Error::invalid_argument(format!("--format '{name}' is not a format name"))
                })?,
                None => umesh::io::Format::from_path(&output)?,
            };
            umesh::io::write_file(&f.mesh, &f.labels, &output, fmt)?;
            say!(
                "wrote {} as {} ({} vertices, {} triangles{})",
                output.display(),
                fmt.name(),
                f.mesh.num_vertices(),
                f.mesh.num_triangles(),
                if f.skipped_elements > 0 {
                    format!("; {} other elements skipped", f.skipped_elements)
                } else {
                    String::new()
                }
            );
        }
        Command::Repair {
            input,
            output,
            weld,
            orient,
            manifold,
            min_component,
        } => {
            let f = umesh::io::read_file(&input)?;
            let all = !orient && !manifold && weld.is_none() && min_component == 0;
            let o = umesh::mesh::repair::RepairOptions {
                weld,
                manifold: manifold || all,
                orient: orient || all,
                outward: orient || all,
                min_component_triangles: min_component,
            };
            let r = umesh::mesh::repair::repair(&f.mesh, &o)?;
            let rep = r.report;
            if let Some(tol) = weld {
                say!(
                    "weld (tolerance {tol}): {} vertices merged, {} degenerate and {} duplicate triangles removed",
                    rep.weld.merged_vertices,
                    rep.weld.degenerate_triangles,
                    rep.weld.duplicate_triangles
                );
            }
            if o.manifold {
                say!(
                    "manifold: {} non-manifold edges cut, {} vertex copies added",
                    rep.cut_edges,
                    rep.split_vertices
                );
            }
            if o.orient {
                say!(
                    "orient: {} triangles flipped, {} closed components turned outward, {} non-orientable components",
                    rep.flipped_triangles,
                    rep.reversed_components,
                    rep.non_orientable_components
                );
            }
            if min_component > 0 {
                say!(
                    "small components: {} removed ({} triangles)",
                    rep.removed_components,
                    rep.removed_triangles
                );
            }
            let labels = f.labels.gather(&r.vertex_origin, &r.triangle_origin);
            umesh::io::write_file(
                &r.mesh,
                &labels,
                &output,
                umesh::io::Format::from_path(&output)?,
            )?;
            let t = umesh::topology(&r.mesh);
            say!(
                "wrote {} ({} vertices, {} triangles; manifold {}, consistently oriented {})",
                output.display(),
                r.mesh.num_vertices(),
                r.mesh.num_triangles(),
                yes(t.is_manifold),
                yes(t.is_consistently_oriented)
            );
        }
        Command::Delaunay {
            points,
            output,
            svg,
            algorithm,
            labels,
        } => {
            if labels && svg.is_none() {
                return Err(Error::invalid_argument(
                    "--labels labels the picture's vertices: it needs --svg",
                ));
            }
            let xy = umesh::io::points::read_points(&points)?;
            let algorithm = match algorithm {
                AlgorithmArg::Auto => Algorithm::Auto,
                AlgorithmArg::Incremental => Algorithm::Incremental,
                AlgorithmArg::DivideAndConquer => Algorithm::DivideAndConquer,
            };
            let start = std::time::Instant::now();
            let d = umesh::delaunay::delaunay(&xy, &DelaunayOptions { algorithm })?;
            let seconds = start.elapsed().as_secs_f64();
            say!(
                "{} points ({} duplicates), {} triangles, {} hull vertices, in {seconds:.3} s",
                xy.len() / 2,
                d.num_duplicates,
                d.mesh.num_triangles(),
                d.hull.len()
            );
            if let Some(out) = output {
                umesh::io::write(&d.mesh, &out)?;
                say!("wrote {}", out.display());
            }
            if let Some(file) = svg {
                let options = SvgOptions {
                    vertex_labels: labels,
                    ..Default::default()
                };
                write_svg(&file, &umesh::io::svg::render(&d.mesh, &options))?;
            }
        }
        Command::Voronoi { points, svg, clip } => {
            let xy = umesh::io::points::read_points(&points)?;
            let clip = match clip {
                ClipArg::Hull => Clip::Hull,
                ClipArg::Box => {
                    let (lo, hi) = bounds(&xy);
                    let pad = 0.1 * (hi[0] - lo[0]).max(hi[1] - lo[1]);
                    Clip::Box([lo[0] - pad, lo[1] - pad, hi[0] + pad, hi[1] + pad])
                }
            };
            let v = umesh::delaunay::voronoi::voronoi(&xy, &clip)?;
            let cells: Vec<Vec<[f64; 2]>> = (0..xy.len() / 2)
                .map(|i| {
                    v.cell_vertices[v.cell_offsets[i] as usize..v.cell_offsets[i + 1] as usize]
                        .iter()
                        .map(|&k| v.vertices[k as usize])
                        .collect()
                })
                .collect();
            say!(
                "{} sites, {} Voronoi vertices, {} edges",
                xy.len() / 2,
                v.vertices.len(),
                v.edges.len()
            );
            let options = SvgOptions {
                overlay: cells,
                ..Default::default()
            };
            write_svg(&svg, &umesh::io::svg::render(&v.delaunay.mesh, &options))?;
        }
        Command::Mesh {
            poly,
            output,
            svg,
            convex_hull,
            no_split_crossing,
            min_angle,
            max_area,
            max_steiner,
            conforming,
            no_boundary_steiner,
            frontal,
            smooth,
        } => {
            let pslg = umesh::io::poly::read_poly(&poly)?;
            let options = umesh::refine::cdt::CdtOptions {
                split_crossing: !no_split_crossing,
                convex_hull,
                ..Default::default()
            };
            let q = umesh::refine::quality::QualityOptions {
                min_angle_deg: min_angle,
                max_area,
                max_steiner,
                conforming,
                no_boundary_steiner,
                frontal,
                smoothing_passes: smooth,
            };
            let r = umesh::refine::quality::refine_pslg(&pslg, &options, &q)?;
            say!(
                "{} points, {} segments, {} holes: {} triangles, {} constrained edges, {} crossing points, {} refinement points",
                pslg.points.len(),
                pslg.segments.len(),
                pslg.holes.len(),
                r.cdt.mesh.num_triangles(),
                r.cdt.constrained_edges.len(),
                r.cdt.num_steiner,
                r.num_added
            );
            report_quality(&r);
            if let Some(out) = output {
                umesh::io::write(&r.cdt.mesh, &out)?;
                say!("wrote {}", out.display());
            }
            if let Some(file) = svg {
                write_svg(&file, &mesh_picture(&r.cdt))?;
            }
        }
        Command::Airfoil {
            file,
            farfield,
            size_near,
            growth,
            min_angle,
            output,
            svg,
        } => {
            let (name, air) = umesh::io::airfoil::read_selig(&file)?;
            let q = umesh::refine::quality::QualityOptions {
                min_angle_deg: min_angle,
                max_area: 0.0,
                max_steiner: None,
                ..Default::default()
            };
            let start = std::time::Instant::now();
            let (_, r) =
                umesh::io::airfoil::mesh_airfoil(&air, farfield, size_near, growth, &q, None)?;
            say!(
                "{name}: {} points on the airfoil, far field {farfield} chords: {} triangles in {:.3} s",
                air.len(),
                r.cdt.mesh.num_triangles(),
                start.elapsed().as_secs_f64()
            );
            report_quality(&r);
            if let Some(out) = output {
                umesh::io::write(&r.cdt.mesh, &out)?;
                say!("wrote {}", out.display());
            }
            if let Some(file) = svg {
                write_svg(&file, &mesh_picture(&r.cdt))?;
            }
        }
        Command::Demo { output } => {
            let pslg = umesh::refine::demo::plate_with_holes();
            let q = umesh::refine::quality::QualityOptions {
                min_angle_deg: 30.0,
                max_area: 0.004,
                max_steiner: None,
                ..Default::default()
            };
            let start = std::time::Instant::now();
            let r = umesh::refine::quality::refine_pslg(&pslg, &Default::default(), &q)?;
            say!(
                "plate with three holes at 30 degrees: {} vertices, {} triangles in {:.3} s",
                r.cdt.mesh.num_vertices()
                    - r.cdt
                        .duplicate_of
                        .iter()
                        .filter(|&&d| d != u32::MAX)
                        .count(),
                r.cdt.mesh.num_triangles(),
                start.elapsed().as_secs_f64()
            );
            report_quality(&r);
            std::fs::create_dir_all(&output).map_err(|e| {
                Error::new(
                    umesh::ErrorKind::Io,
                    format!("cannot create '{}': {e}", output.display()),
                )
            })?;
            let vtk = output.join("demo.vtk");
            let m = &r.cdt.mesh;
            let angles = min_angles(m);
            let mut text = Vec::new();
            umesh::io::vtk::write(
                m,
                &umesh::io::Labels::default(),
                umesh::io::vtk::Layout {
                    binary: false,
                    polydata: false,
                },
                Some(("min_angle_deg", &angles)),
                &mut text,
            )
            .and_then(|_| std::fs::write(&vtk, &text))
            .map_err(|e| {
                Error::new(
                    umesh::ErrorKind::Io,
                    format!("cannot write '{}': {e}", vtk.display()),
                )
            })?;
            say!("wrote {}", vtk.display());
            write_svg(&output.join("demo.svg"), &mesh_picture(&r.cdt))?;
        }
        Command::Farthest { points, svg } => {
            let xy = umesh::io::points::read_points(&points)?;
            let d = umesh::delaunay::delaunay(&xy, &DelaunayOptions::default())?;
            let v = umesh::delaunay::farthest::farthest_voronoi(&xy)?;
            let fd = &v.triangulation;
            let (lo, hi) = bounds(&xy);
            let reach = (hi[0] - lo[0]).hypot(hi[1] - lo[1]);
            let mut segments: Vec<[[f64; 2]; 2]> = Vec::new();
            let mut ray = vec![None; v.edges.len()];
            for &(e, dir) in &v.rays {
                ray[e as usize] = Some(dir);
            }
            for (e, edge) in v.edges.iter().enumerate() {
                let a = v.vertices[edge.from as usize];
                let b = match ray[e] {
                    Some(dir) => [a[0] + reach * dir[0], a[1] + reach * dir[1]],
                    None => v.vertices[edge.to as usize],
                };
                segments.push([a, b]);
            }
            say!(
                "{} points: Delaunay {} triangles; farthest-point Delaunay {} triangles on {} hull vertices ({} points unused)",
                xy.len() / 2,
                d.mesh.num_triangles(),
                fd.mesh.num_triangles(),
                fd.hull.len(),
                fd.num_unused
            );
            let left = umesh::io::svg::render(
                &d.mesh,
                &SvgOptions {
                    width: 600,
                    ..Default::default()
                },
            );
            let right = umesh::io::svg::render(
                &fd.mesh,
                &SvgOptions {
                    width: 600,
                    segments,
                    ..Default::default()
                },
            );
            write_svg(&svg, &umesh::io::svg::side_by_side(&left, &right))?;
        }
    }
    Ok(())
}

/// The smallest angle of each triangle of a 2D mesh, degrees.
fn min_angles(m: &TriMesh) -> Vec<f64> {
    let p = |v: u32| [m.point(v as usize)[0], m.point(v as usize)[1]];
    m.triangles()
        .iter()
        .map(|t| umesh::io::svg::min_angle_deg(p(t[0]), p(t[1]), p(t[2])))
        .collect()
}

/// The bounding box (low and high corners) of x y pairs.
fn bounds(xy: &[f64]) -> ([f64; 2], [f64; 2]) {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in xy.chunks_exact(2) {
        for a in 0..2 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    (lo, hi)
}

fn report_quality(r: &umesh::refine::quality::Refined) {
    let m = &r.cdt.mesh;
    let angles = min_angles(m);
    if angles.is_empty() {
        return;
    }
    let min = angles.iter().copied().fold(f64::INFINITY, f64::min);
    let mean = angles.iter().sum::<f64>() / angles.len() as f64;
    say!("smallest angle {min:.2} deg, mean smallest angle {mean:.2} deg");
    say!(
        "refinement {}: {} triangles off the bounds ({} in small input angles)",
        if r.outcome == umesh::refine::quality::Outcome::Complete {
            "complete"
        } else {
            "stopped by the point budget"
        },
        r.num_bad,
        r.num_small_input_angle
    );
}

fn mesh_picture(c: &umesh::refine::cdt::Cdt) -> String {
    let segments = c
        .constrained_edges
        .iter()
        .map(|e| {
            [e[0], e[1]].map(|v| {
                let p = c.mesh.point(v as usize);
                [p[0], p[1]]
            })
        })
        .collect();
    umesh::io::svg::render(
        &c.mesh,
        &SvgOptions {
            segments,
            ..Default::default()
        },
    )
}

fn reorder(
    input: &std::path::Path,
    output: &std::path::Path,
    method: OrderingArg,
) -> Result<(), Error> {
    use umesh::graph::{Graph, MeshGraph, Ordering, ordering_metrics};
    let m = umesh::io::read(input)?;
    let method = match method {
        OrderingArg::Cm => Ordering::CuthillMcKee,
        OrderingArg::Rcm => Ordering::ReverseCuthillMcKee,
        OrderingArg::Rosen => Ordering::Rosen,
        OrderingArg::Sloan => Ordering::Sloan,
        OrderingArg::Hilbert => Ordering::Hilbert,
    };
    let before = ordering_metrics(&Graph::of_mesh(&m, MeshGraph::Vertex), None, 0);
    let start = std::time::Instant::now();
    let r = umesh::graph::ordering::reorder_mesh(&m, method)?;
    let seconds = start.elapsed().as_secs_f64();
    let after = ordering_metrics(&Graph::of_mesh(&r.mesh, MeshGraph::Vertex), None, 0);
    say!(
        "bandwidth {} -> {}, profile {} -> {}, in {seconds:.3} s",
        before.bandwidth,
        after.bandwidth,
        before.profile,
        after.profile
    );
    umesh::io::write(&r.mesh, output)?;
    say!("wrote {}", output.display());
    Ok(())
}

/// The arguments of `umesh partition`.
#[derive(clap::Args)]
struct PartitionArgs {
    /// The mesh file.
    input: PathBuf,
    /// The number of parts.
    #[arg(short = 'k', long, default_value_t = 8)]
    parts: i32,
    /// The method.
    #[arg(long, value_enum, default_value = "multilevel")]
    method: PartitionArg,
    /// Partition the vertices instead of the triangles.
    #[arg(long)]
    vertices: bool,
    /// How much heavier than the average a part may be (0.03 = 3%).
    #[arg(long, default_value_t = 0.03)]
    imbalance: f64,
    /// The seed of the random choices.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Write each cell's part, one per line.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Draw the (2D) mesh coloured by part.
    #[arg(long)]
    svg: Option<PathBuf>,
    /// Message latency, for the estimated exchange time (seconds).
    #[arg(long, default_value_t = 1e-6)]
    latency: f64,
    /// Seconds per cell sent, for the estimated exchange time.
    #[arg(long, default_value_t = 1e-9)]
    inverse_bandwidth: f64,
}

fn partition(p: PartitionArgs) -> Result<(), Error> {
    use umesh::graph::{
        Cells, Graph, MeshGraph, PartitionMethod, PartitionOptions, partition_mesh,
        partition_metrics, schedule,
    };
    let m = umesh::io::read(&p.input)?;
    let options = PartitionOptions {
        method: match p.method {
            PartitionArg::Multilevel => PartitionMethod::Multilevel,
            PartitionArg::Rcb => PartitionMethod::CoordinateBisection,
            PartitionArg::Inertial => PartitionMethod::InertialBisection,
            PartitionArg::Levelset => PartitionMethod::LevelSet,
            PartitionArg::Spectral => PartitionMethod::Spectral,
        },
        imbalance: p.imbalance,
        seed: p.seed,
    };
    let (cells, kind) = if p.vertices {
        (Cells::Vertices, MeshGraph::Vertex)
    } else {
        (Cells::Triangles, MeshGraph::Dual)
    };
    let k = usize::try_from(p.parts)
        .map_err(|_| Error::invalid_argument(format!("-k is {}; it must be >= 1", p.parts)))?;
    let start = std::time::Instant::now();
    let part = partition_mesh(&m, k, &options, cells)?;
    let seconds = start.elapsed().as_secs_f64();
    let g = Graph::of_mesh(&m, kind);
    let pm = partition_metrics(&g, k, &part)?;
    let s = schedule(&g, k, &part)?;
    say!(
        "{k} parts of {} {} in {seconds:.3} s: edge cut {}, communication volume {}, imbalance {:.2}%, \
         at most {} neighbouring parts, {} parts not connected",
        part.len(),
        if p.vertices { "vertices" } else { "triangles" },
        pm.edge_cut,
        pm.communication_volume,
        100.0 * pm.imbalance,
        pm.max_neighbour_parts,
        pm.num_disconnected_parts
    );
    say!(
        "schedule: {} exchanges in {} rounds (maximum degree {}), estimated exchange time {:.3e} s",
        s.exchanges.len(),
        s.rounds.len(),
        s.max_degree,
        s.exchange_time(p.latency, p.inverse_bandwidth)
    );
    for (r, round) in s.rounds.iter().enumerate() {
        let pairs: Vec<String> = round
            .iter()
            .map(|&x| {
                format!(
                    "{}-{}",
                    s.exchanges[x as usize].a, s.exchanges[x as usize].b
                )
            })
            .collect();
        say!("  round {r}: {}", pairs.join(" "));
    }
    if let Some(out) = p.output {
        let text: String = part.iter().map(|q| format!("{q}\n")).collect();
        std::fs::write(&out, text).map_err(|e| {
            Error::new(
                umesh::ErrorKind::Io,
                format!("cannot write '{}': {e}", out.display()),
            )
        })?;
        say!("wrote {}", out.display());
    }
    if let Some(file) = p.svg {
        let groups = if p.vertices {
            // A triangle takes the part of its first vertex.
            m.triangles().iter().map(|t| part[t[0] as usize]).collect()
        } else {
            part.clone()
        };
        let options = SvgOptions {
            triangle_groups: groups,
            ..Default::default()
        };
        write_svg(&file, &umesh::io::svg::render(&m, &options))?;
    }
    Ok(())
}

/// Runs on more triangles than this show a progress bar.
const LONG_RUN_TRIANGLES: usize = 200_000;

/// A progress bar (0 to 1000) for a long run over `triangles`, or none for a short one.
fn long_run_bar(triangles: usize, what: &str) -> Option<indicatif::ProgressBar> {
    (triangles > LONG_RUN_TRIANGLES).then(|| {
        let b = indicatif::ProgressBar::new(1000);
        b.set_style(
            indicatif::ProgressStyle::with_template(&format!(
                "{what} {{bar:40}} {{percent}}% {{elapsed}}"
            ))
            .expect("a valid template"),
        );
        b
    })
}

fn write_svg(path: &std::path::Path, text: &str) -> Result<(), Error> {
    std::fs::write(path, text).map_err(|e| {
        Error::new(
            umesh::ErrorKind::Io,
            format!("cannot write '{}': {e}", path.display()),
        )
    })?;
    say!("wrote {}", path.display());
    Ok(())
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("umesh: {e}");
            // The exit code is the C API's status value for the same failure.
            ExitCode::from(umesh_status::from(e.kind()) as u8)
        }
    }
}
