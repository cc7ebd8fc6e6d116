//! The `umesh` command-line tool.

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;
use umesh::ffi::umesh_status;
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
    /// Print a mesh's counts and topology.
    Info {
        /// A mesh file (.off, .obj).
        file: PathBuf,
    },
    /// Convert a mesh file to another format (chosen by the output's extension).
    Convert {
        /// The input mesh file.
        input: PathBuf,
        /// The output mesh file.
        output: PathBuf,
    },
}

fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

fn print_info(path: &std::path::Path, m: &TriMesh, t: &Topology) {
    println!("file                  {}", path.display());
    println!("dimension             {}", m.dim());
    println!(
        "vertices              {} ({} isolated)",
        t.num_vertices, t.num_isolated_vertices
    );
    println!("edges                 {}", t.num_edges);
    println!("triangles             {}", t.num_triangles);
    println!("boundary edges        {}", t.num_boundary_edges);
    println!("boundary loops        {}", t.num_boundary_loops);
    println!("non-manifold edges    {}", t.num_nonmanifold_edges);
    println!("non-manifold vertices {}", t.num_nonmanifold_vertices);
    println!("components            {}", t.num_components);
    println!("euler characteristic  {}", t.euler_characteristic);
    match t.genus {
        Some(g) => println!("genus                 {g}"),
        None => println!("genus                 undefined (non-manifold edge or non-orientable)"),
    }
    println!("manifold              {}", yes(t.is_manifold));
    println!("orientable            {}", yes(t.is_orientable));
    println!("consistently oriented {}", yes(t.is_consistently_oriented));
    println!("closed                {}", yes(t.is_closed));
    if m.num_vertices() > 0 {
        let d = m.dim();
        let (mut lo, mut hi) = (vec![f64::INFINITY; d], vec![f64::NEG_INFINITY; d]);
        for p in m.coords().chunks_exact(d) {
            for a in 0..d {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        println!("bounding box          {lo:?} .. {hi:?}");
    }
}

fn run(cli: Cli) -> Result<(), Error> {
    match cli.command {
        Command::Info { file } => {
            let m = umesh::io::read(&file)?;
            print_info(&file, &m, &umesh::topology(&m));
        }
        Command::Convert { input, output } => {
            let m = umesh::io::read(&input)?;
            umesh::io::write(&m, &output)?;
            println!(
                "wrote {} ({} vertices, {} triangles)",
                output.display(),
                m.num_vertices(),
                m.num_triangles()
            );
        }
    }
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
