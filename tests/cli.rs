//! The command-line tool: each subcommand on real files, and errors with the C API's message
//! and the status value as exit code.

use std::path::Path;
use std::process::Command;

fn umesh(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_umesh"))
        .args(args)
        .output()
        .expect("the umesh binary runs")
}

/// Runs a subcommand that must succeed; its standard output.
fn ok(args: &[&str]) -> String {
    let out = umesh(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Runs a subcommand that must be refused as an invalid argument (exit code 1, the value of
/// UMESH_ERR_INVALID_ARGUMENT) with a message holding each of `says`; its standard output.
fn refused(args: &[&str], says: &[&str]) -> Vec<u8> {
    let out = umesh(args);
    assert_eq!(out.status.code(), Some(1), "{args:?}");
    let err = String::from_utf8(out.stderr).unwrap();
    for s in says {
        assert!(err.contains(s), "{args:?}: {err}");
    }
    out.stdout
}

fn data(rel: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/data")
        .join(rel)
        .to_string_lossy()
        .into_owned()
}

#[test]
fn info_convert_delaunay_voronoi() {
    let dir = std::env::temp_dir().join(format!("umesh-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = ok(&["info", &data("meshes/rocker-arm.obj")]);
    assert!(
        text.contains("genus                 1") && text.contains("triangles             20088"),
        "{text}"
    );

    let off = dir.join("rocker.off");
    assert!(
        umesh(&[
            "convert",
            &data("meshes/rocker-arm.obj"),
            off.to_str().unwrap()
        ])
        .status
        .success()
    );
    assert_eq!(umesh::io::read(&off).unwrap().num_triangles(), 20088);

    let mesh = dir.join("dots.obj");
    let svg = dir.join("dots.svg");
    let _ = ok(&[
        "delaunay",
        &data("pslg/dots.node"),
        "-o",
        mesh.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    let m = umesh::io::read(&mesh).unwrap();
    assert_eq!(m.num_vertices(), 100);
    let picture = std::fs::read_to_string(&svg).unwrap();
    assert_eq!(picture.matches("<polygon").count(), m.num_triangles());

    let vsvg = dir.join("voronoi.svg");
    let _ = ok(&[
        "voronoi",
        &data("pslg/spiral.node"),
        "--svg",
        vsvg.to_str().unwrap(),
        "--clip",
        "box",
    ]);
    assert!(std::fs::read_to_string(&vsvg).unwrap().contains("<svg"));

    let msvg = dir.join("a.svg");
    let text = ok(&[
        "mesh",
        &data("pslg/A.poly"),
        "--svg",
        msvg.to_str().unwrap(),
    ]);
    assert!(text.contains("29 constrained edges"));
    assert!(
        std::fs::read_to_string(&msvg)
            .unwrap()
            .matches("<line")
            .count()
            == 29
    );

    let text = ok(&[
        "mesh",
        &data("pslg/A.poly"),
        "--min-angle",
        "30",
        "-o",
        dir.join("a.off").to_str().unwrap(),
    ]);
    assert!(text.contains("refinement complete"), "{text}");
    let hex = data("pslg/double_hex.poly");
    let bounds = ["mesh", &hex, "--min-angle", "30", "--max-area", "0.001"];
    let text = ok(&[&bounds[..], &["--frontal", "--smooth", "2"]].concat());
    assert!(
        text.contains("refinement complete: 0 triangles off the bounds"),
        "{text}"
    );
    let mean = |text: &str| -> f64 {
        let at = text.find("mean smallest angle ").unwrap() + "mean smallest angle ".len();
        text[at..]
            .split_whitespace()
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    let plain = ok(&bounds);
    assert!(mean(&text) > mean(&plain), "{text}\n{plain}");
    let bad = umesh(&["mesh", &data("pslg/A.poly"), "--smooth", "1000"]);
    let e = String::from_utf8_lossy(&bad.stderr);
    assert!(!bad.status.success() && e.contains("--smooth"), "{e}");
    let text = ok(&["demo", "-o", dir.to_str().unwrap()]);
    assert!(
        text.contains("refinement complete: 0 triangles off the bounds"),
        "{text}"
    );
    let vtk = std::fs::read_to_string(dir.join("demo.vtk")).unwrap();
    assert!(vtk.starts_with("# vtk DataFile") && vtk.contains("SCALARS min_angle_deg"));
    assert!(
        std::fs::read_to_string(dir.join("demo.svg"))
            .unwrap()
            .contains("<svg")
    );

    let text = ok(&[
        "airfoil",
        &data("airfoils/naca2412.dat"),
        "--size-near",
        "0.01",
        "--growth",
        "1.25",
    ]);
    assert!(
        text.contains("refinement complete: 0 triangles off the bounds"),
        "{text}"
    );
    assert_eq!(
        umesh(&["airfoil", &data("airfoils/naca2412.dat"), "--growth", "0.5"])
            .status
            .code(),
        Some(1)
    );

    let fsvg = dir.join("farthest.svg");
    let text = ok(&[
        "farthest",
        &data("pslg/dots.node"),
        "--svg",
        fsvg.to_str().unwrap(),
    ]);
    assert!(
        text.contains("farthest-point Delaunay 9 triangles on 11 hull vertices"),
        "{text}"
    );
    assert_eq!(
        std::fs::read_to_string(&fsvg)
            .unwrap()
            .matches("<svg")
            .count(),
        3
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn errors_carry_the_message_and_status() {
    let out = umesh(&["info", "/no/such/mesh.obj"]);
    assert_eq!(out.status.code(), Some(3)); // UMESH_ERR_IO
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("cannot read '/no/such/mesh.obj'"), "{err}");
    let bad = std::env::temp_dir().join(format!("umesh-cli-bad-{}.off", std::process::id()));
    std::fs::write(&bad, "OFF\n3 1 0\n0 0 0\n1 0 0\n").unwrap();
    let out = umesh(&["info", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(4)); // UMESH_ERR_PARSE
    assert!(String::from_utf8(out.stderr).unwrap().contains("line 4"));
    std::fs::remove_file(&bad).unwrap();
}

/// `umesh simplify INPUT OUT STOP...` with the `extra` options after.
fn simplify_args<'a>(
    input: &'a str,
    out: &'a str,
    stop: [&'a str; 2],
    extra: &[&'a str],
) -> Vec<&'a str> {
    let mut args = vec!["simplify", input, out, stop[0], stop[1]];
    args.extend_from_slice(extra);
    args
}

#[test]
fn simplify_takes_its_options_and_names_a_bad_one() {
    let dir = std::env::temp_dir().join(format!("umesh-cli-simplify-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = data("meshes/rocker-arm.obj");
    let out = dir.join("rocker-10.obj");
    let out = out.to_str().unwrap();
    let said = ok(&[
        "simplify",
        &input,
        out,
        "--triangles",
        "2000",
        "--max-normal-deviation",
        "45",
        "--area-weighted",
        "--min-angle",
        "5",
    ]);
    assert!(said.contains("20088 -> "), "{said}");
    let m = umesh::io::read(Path::new(out)).unwrap();
    assert!(m.num_triangles() <= 2000, "{}", m.num_triangles());
    let t = umesh::topology(&m);
    assert_eq!((t.genus, t.num_boundary_loops), (Some(1), 0));
    // Each option changes the result on its own.
    let result = |extra: &[&str]| {
        let path = dir.join("variant.obj");
        ok(&simplify_args(
            &input,
            path.to_str().unwrap(),
            ["--triangles", "2000"],
            extra,
        ));
        std::fs::read(&path).unwrap()
    };
    let plain = result(&[]);
    assert_ne!(plain, result(&["--area-weighted"]));
    assert_ne!(plain, result(&["--max-normal-deviation", "20"]));
    assert_ne!(plain, result(&["--min-angle", "0"]));
    let removal = result(&["--operator", "vertex-removal"]);
    assert_ne!(plain, removal);
    assert_ne!(
        removal,
        result(&[
            "--operator",
            "vertex-removal",
            "--hole-fill",
            "max-min-angle"
        ])
    );
    // A bound of no turn at all is refused, naming the option, before anything is written; so
    // is letting holes close while the boundary is held.
    let out_refused = dir.join("refused.obj");
    let refuse = |extra: &[&str], says: &str| {
        refused(
            &simplify_args(
                &input,
                out_refused.to_str().unwrap(),
                ["--ratio", "0.5"],
                extra,
            ),
            &[says],
        );
        assert!(!out_refused.exists());
    };
    refuse(
        &["--max-normal-deviation", "0"],
        "max_normal_deviation_deg is 0",
    );
    // A target the checks cannot reach is said to be missed: a tetrahedron keeps its four
    // triangles (any collapse would flatten it), under each operator.
    let tet = dir.join("tet.off");
    std::fs::write(
        &tet,
        "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
    )
    .unwrap();
    for (operator, says) in [
        ("edge", "by 0 collapses"),
        ("half-edge", "by 0 collapses"),
        ("vertex-removal", "by 0 removals"),
    ] {
        let said = ok(&simplify_args(
            tet.to_str().unwrap(),
            out_refused.to_str().unwrap(),
            ["--triangles", "1"],
            &["--operator", operator],
        ));
        assert!(said.contains("4 -> 4 triangles"), "{said}");
        assert!(said.contains(says), "{said}");
        assert!(said.contains("quadric error"), "{said}");
        assert!(said.contains("short of the target 1"), "{said}");
    }
    std::fs::remove_file(&out_refused).unwrap();
    refuse(&["--feature-angle", "200"], "feature_angle_deg is 200");
    refuse(&["--feature-angle", "NaN"], "feature_angle_deg is NaN");
    refuse(&["--close-holes", "--keep-boundary"], "close_holes");
    refuse(&["--hole-fill", "max-min-angle"], "hole_fill");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Flags that would shape nothing asked for are refused, naming what they need, not ignored.
#[test]
fn flags_that_would_go_unused_are_refused() {
    let poly = data("pslg/A.poly");
    for (args, says) in [
        (
            vec!["delaunay", &data("pslg/dots.node"), "--labels"],
            "--svg",
        ),
        (vec!["mesh", &poly, "--frontal"], "frontal"),
        (vec!["mesh", &poly, "--smooth", "2"], "smoothing_passes"),
        (vec!["mesh", &poly, "--max-steiner", "5"], "max_steiner"),
        (
            vec!["mesh", &poly, "--no-boundary-steiner"],
            "no_boundary_steiner",
        ),
    ] {
        refused(&args, &[says]);
    }
    // With a bound to refine to, the same flags work.
    let said = ok(&[
        "mesh",
        &poly,
        "--min-angle",
        "25",
        "--frontal",
        "--smooth",
        "2",
    ]);
    assert!(said.contains("refinement complete"), "{said}");
}

/// `umesh optimize` smooths for the rounds asked; rounds without a smoothing are refused,
/// not ignored.
#[test]
fn optimize_counts_rounds_only_with_a_smoothing() {
    let dir = std::env::temp_dir().join(format!("umesh-cli-optimize-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = data("meshes/cow.obj");
    let out = dir.join("smooth.obj");
    let out = out.to_str().unwrap();
    let said = ok(&[
        "optimize",
        &input,
        out,
        "--smooth",
        "taubin",
        "--iterations",
        "3",
    ]);
    assert!(said.contains("swaps"), "{said}");
    let (m0, m1) = (
        umesh::io::read(&input).unwrap(),
        umesh::io::read(out).unwrap(),
    );
    assert_eq!(m1.num_vertices(), m0.num_vertices());
    assert_ne!(m1.coords(), m0.coords());
    let unused = dir.join("unused.obj");
    refused(
        &[
            "optimize",
            &input,
            unused.to_str().unwrap(),
            "--iterations",
            "3",
        ],
        &["--iterations", "--smooth"],
    );
    assert!(!unused.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A mesh file that cannot be written (an unknown extension, a format umesh only reads) is
/// refused before the work that would fill it, and nothing is written.
#[test]
fn outputs_are_checked_before_the_work() {
    let dir = std::env::temp_dir().join(format!("umesh-cli-outputs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = data("meshes/cow.obj");
    let poly = data("pslg/A.poly");
    for (name, says) in [
        ("out.xyz", "unknown mesh file extension 'xyz'"),
        ("out.wrl", "does not write them"),
    ] {
        let out = dir.join(name);
        let out = out.to_str().unwrap();
        for args in [
            vec!["simplify", &input, out, "--ratio", "0.5"],
            vec!["optimize", &input, out],
            vec!["remesh", &input, out, "--length", "0.05"],
            vec!["convert", &input, out],
            vec!["repair", &input, out],
            vec!["reorder", &input, out],
            vec!["mesh", &poly, "-o", out, "--min-angle", "30"],
        ] {
            let said = refused(&args, &[says]);
            assert!(said.is_empty(), "{args:?} did its work first");
            assert!(!Path::new(out).exists());
        }
    }
    // An explicit format takes the place of the extension.
    let out = dir.join("out.xyz");
    ok(&["convert", &input, out.to_str().unwrap(), "--format", "off"]);
    assert!(umesh::io::read_format(&out, umesh::io::Format::Off).is_ok());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A large mesh's simplification shares its setup out over threads; `UMESH_NUM_THREADS` sets
/// how many, and the result is the same file on one thread as on three: the bunny (above the
/// 50 000 triangles from which the work is shared out) to a tenth.
#[test]
fn simplify_writes_the_same_mesh_on_any_number_of_threads() {
    let dir = std::env::temp_dir().join(format!("umesh-cli-threads-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = data("meshes/stanford-bunny.obj");
    assert!(umesh::io::read(&input).unwrap().num_triangles() >= 50_000);
    let on = |threads: &str| {
        let path = dir.join(format!("bunny-{threads}.obj"));
        let out = Command::new(env!("CARGO_BIN_EXE_umesh"))
            .args(simplify_args(
                &input,
                path.to_str().unwrap(),
                ["--ratio", "0.1"],
                &[],
            ))
            .env("UMESH_NUM_THREADS", threads)
            .output()
            .expect("the umesh binary runs");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::read(&path).unwrap()
    };
    let one = on("1");
    assert!(!one.is_empty());
    assert!(
        one == on("3"),
        "one thread and three wrote different meshes"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
