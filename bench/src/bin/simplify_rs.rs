//! The simplification benchmark's Rust side.
//!
//! `simplify_rs run TOOL[,TOOL...] MESH RATIO REPS OUT`: simplifies MESH (OBJ) to RATIO of its
//! triangles with each TOOL (umesh: default options, whose shape guard lets no collapse make a
//! triangle's smallest angle fall below 5 degrees; umesh-noshape: without the shape guard;
//! umesh-features: creases above 40 degrees kept; umesh-area: triangles' planes weighted by
//! their areas; meshopt), REPS runs each with the
//! tools taking turns, prints `TOOL SECONDS` (the median in-process time) for each and writes
//! its result to OUT (OBJ) with `%` replaced by the tool's name.
//! `simplify_rs big-bunny BUNNY OUT`: writes bunny-loop2 (the bunny without unreferenced
//! vertices, Loop-subdivided twice) to OUT.
//! `simplify_rs measure TOOL MESH RESULT SECONDS`: prints `TOOL MESH RATIO TRIANGLES SECONDS
//! HAUSDORFF% RMS% MIN_ANGLE INVERTED TOPOLOGY SLIVERS`, the errors sampled both ways relative
//! to the input's bounding-box diagonal, the smallest angle in degrees, the triangles facing
//! against the input triangle nearest their centroid, whether genus, boundary loops and
//! components are kept ("kept" or "changed"), and the triangles with an angle under 5 degrees
//! where the input has none (no input triangle with one within the triangle's longest edge).
//! Every tool's result is measured by this one program.
use umesh::TriMesh;
use umesh_bench::points::median;
use umesh_bench::surface::{Surface, compare, topology_kept};

fn run(tool: &str, m: &TriMesh, ratio: f64) -> TriMesh {
    let target = (ratio * m.num_triangles() as f64).ceil() as usize;
    match tool {
        "umesh"
        | "umesh-features"
        | "umesh-noshape"
        | "umesh-area"
        | "umesh-single"
        | "umesh-distance"
        | "umesh-half"
        | "umesh-removal"
        | "umesh-removal-angle" => {
            let o = umesh::simplify::SimplifyOptions {
                target_triangles: target,
                feature_angle_deg: if tool == "umesh-features" { 40.0 } else { 0.0 },
                // Without the shape guard, which by default lets no collapse make a
                // triangle's smallest angle fall below 5 degrees unless it was smaller already.
                min_angle_deg: if tool == "umesh-noshape" {
                    0.0
                } else {
                    umesh::simplify::SimplifyOptions::default().min_angle_deg
                },
                area_weighted: tool == "umesh-area",
                // One queue all the way, rather than two halves side by side up to near the
                // target (the default from 8192 triangles).
                single_queue: tool == "umesh-single",
                criterion: if tool == "umesh-distance" {
                    umesh::simplify::Criterion::Distance
                } else {
                    umesh::simplify::Criterion::Quadric
                },
                operator: match tool {
                    "umesh-half" => umesh::simplify::Operator::HalfEdgeCollapse,
                    "umesh-removal" | "umesh-removal-angle" => {
                        umesh::simplify::Operator::VertexRemoval
                    }
                    _ => umesh::simplify::Operator::EdgeCollapse,
                },
                hole_fill: if tool == "umesh-removal-angle" {
                    umesh::simplify::HoleFill::MaxMinAngle
                } else {
                    umesh::simplify::HoleFill::LeastError
                },
                ..Default::default()
            };
            umesh::simplify::simplify(m, &o).unwrap().mesh
        }
        "meshopt" => {
            let pos: Vec<f32> = m.coords().iter().map(|&c| c as f32).collect();
            let bytes: Vec<u8> = pos.iter().flat_map(|f| f.to_ne_bytes()).collect();
            let adapter = meshopt::VertexDataAdapter::new(&bytes, 12, 0).unwrap();
            let idx: Vec<u32> = m.triangles().iter().flatten().copied().collect();
            let out = meshopt::simplify::simplify(
                &idx,
                &adapter,
                3 * target,
                1.0,
                meshopt::SimplifyOptions::None,
                None,
            );
            let tris: Vec<[u32; 3]> = out.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
            // Drop the vertices no triangle uses, as the other tools do.
            umesh_bench::loop_subdivision::drop_unreferenced(
                &TriMesh::new(3, m.coords().to_vec(), tris).unwrap(),
            )
        }
        t => panic!("unknown tool {t}"),
    }
}

const USAGE: &str = "usage: simplify_rs run TOOL[,TOOL...] MESH RATIO REPS OUT-with-% \
    | simplify_rs measure TOOL INPUT RESULT SECONDS | simplify_rs big-bunny BUNNY OUT";

fn main() {
    let a = umesh_bench::cli::command_args(USAGE, &[("run", 7), ("measure", 6), ("big-bunny", 4)]);
    match a[1].as_str() {
        "run" => {
            // The tools take turns, run by run, so that a slow spell of the machine falls on
            // all of them rather than on whichever ran then.
            let tools: Vec<&str> = a[2].split(',').collect();
            let m = umesh::io::read(&a[3]).unwrap();
            let ratio: f64 = a[4].parse().unwrap();
            let reps: usize = a[5].parse().unwrap();
            let mut times = vec![Vec::new(); tools.len()];
            let mut outs = vec![None; tools.len()];
            for _ in 0..reps {
                for (i, tool) in tools.iter().enumerate() {
                    let t = std::time::Instant::now();
                    outs[i] = Some(run(tool, &m, ratio));
                    times[i].push(t.elapsed().as_secs_f64());
                }
            }
            for ((tool, out), times) in tools.iter().zip(outs).zip(times) {
                umesh::io::write(&out.unwrap(), a[6].replace('%', tool)).unwrap();
                println!("{tool} {:.6}", median(times));
            }
        }
        "big-bunny" => {
            // bunny-loop2: the bunny without unreferenced vertices, Loop-subdivided twice.
            let m = umesh::io::read(&a[2]).unwrap();
            let m = umesh_bench::loop_subdivision::drop_unreferenced(&m);
            let m = umesh_bench::loop_subdivision::subdivide(
                &umesh_bench::loop_subdivision::subdivide(&m),
            );
            umesh::io::write(&m, &a[3]).unwrap();
            eprintln!(
                "{}: {} vertices, {} triangles",
                a[3],
                m.num_vertices(),
                m.num_triangles()
            );
        }
        "measure" => {
            let input = umesh::io::read(&a[3]).unwrap();
            let result = umesh::io::read(&a[4]).unwrap();
            let seconds: f64 = a[5].parse().unwrap();
            let (si, sr) = (Surface::new(&input), Surface::new(&result));
            let c = compare(&si, &sr);
            let kept = topology_kept(&input, &result);
            let name = std::path::Path::new(&a[3])
                .file_stem()
                .unwrap()
                .to_string_lossy()
                .into_owned();
            println!(
                "{} {name} {:.3} {} {seconds:.6} {:.4} {:.5} {:.2} {} {} {}",
                a[2],
                result.num_triangles() as f64 / input.num_triangles() as f64,
                result.num_triangles(),
                100.0 * c.hausdorff,
                100.0 * c.rms,
                sr.min_angle_deg(),
                si.inverted(&sr),
                if kept { "kept" } else { "changed" },
                si.new_slivers(&sr, 5.0)
            );
        }
        c => panic!("unknown command {c}"),
    }
}
