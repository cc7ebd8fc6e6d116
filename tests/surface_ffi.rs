//! The surface C API: formats by value, markers, welding, repair, quality, connectivity and
//! duals, with their bad inputs; and CGNS output accepted by cgnscheck.

use std::ffi::CString;
use std::ptr::{null, null_mut};
use umesh::ffi::connectivity::*;
use umesh::ffi::io::umesh_mesh_read;
use umesh::ffi::mesh::{
    umesh_mesh_free, umesh_mesh_new, umesh_mesh_num_triangles, umesh_mesh_num_vertices,
};
use umesh::ffi::status::umesh_status::*;
use umesh::ffi::surface::*;
use umesh::ffi::umesh_mesh;

fn square() -> *mut umesh_mesh {
    // Two triangles of a soup: six vertices, two pairs at equal positions.
    let xy = [0., 0., 1., 0., 0., 1., 1., 0., 1., 1., 0., 1.];
    let t = [0, 1, 2, 3, 4, 5];
    let mut m = null_mut();
    assert_eq!(
        unsafe { umesh_mesh_new(2, xy.as_ptr(), 6, t.as_ptr(), 2, &mut m) },
        UMESH_OK
    );
    m
}

#[test]
fn weld_repair_quality_and_bad_arguments() {
    let m = square();
    let mk = [5, 6];
    assert_eq!(
        unsafe { umesh_mesh_set_triangle_markers(m, mk.as_ptr(), 2) },
        UMESH_OK
    );
    assert_eq!(
        unsafe { umesh_mesh_set_triangle_markers(m, mk.as_ptr(), 1) },
        UMESH_ERR_INVALID_ARGUMENT
    );
    let mut r = umesh_weld_report::default();
    assert_eq!(
        unsafe { umesh_mesh_weld(m, f64::NAN, 1, &mut r) },
        UMESH_ERR_INVALID_ARGUMENT
    );
    assert_eq!(
        unsafe { umesh_mesh_num_vertices(m) },
        6,
        "unchanged on failure"
    );
    assert_eq!(
        unsafe { umesh_mesh_weld(null_mut(), 0.0, 1, &mut r) },
        UMESH_ERR_INVALID_ARGUMENT
    );
    assert_eq!(unsafe { umesh_mesh_weld(m, 0.0, 1, &mut r) }, UMESH_OK);
    assert_eq!(
        (r.merged_vertices, unsafe { umesh_mesh_num_vertices(m) }),
        (2, 4)
    );
    let tm = unsafe { std::slice::from_raw_parts(umesh_mesh_triangle_markers(m), 2) };
    assert_eq!(tm, &[5, 6]);
    let mut q = umesh_quality::default();
    let mut per = [0.0; 10];
    assert_eq!(
        unsafe { umesh_mesh_quality(m, &mut q, per.as_mut_ptr()) },
        UMESH_OK
    );
    assert!((q.min_angle - 45.0).abs() < 1e-12 && (per[4] - 0.5).abs() < 1e-15);
    assert_eq!(
        unsafe { umesh_mesh_quality(m, null_mut(), null_mut()) },
        UMESH_ERR_INVALID_ARGUMENT
    );
    let mut o = umesh_repair_options_default();
    o.min_component_triangles = -1;
    let mut rr = umesh_repair_report::default();
    assert_eq!(
        unsafe { umesh_mesh_repair(m, &o, &mut rr) },
        UMESH_ERR_INVALID_ARGUMENT
    );
    assert_eq!(unsafe { umesh_mesh_repair(m, null(), &mut rr) }, UMESH_OK);
    assert_eq!(unsafe { umesh_mesh_num_triangles(m) }, 2);

    // Connectivity: rings, loops, neighbours.
    let mut c = null_mut();
    assert_eq!(unsafe { umesh_mesh_connectivity(m, &mut c) }, UMESH_OK);
    let (mut vs, mut ts) = ([0i32; 4], [0i32; 4]);
    let (mut n, mut b) = (0, 0);
    assert_eq!(
        unsafe {
            umesh_connectivity_vertex_ring(
                c,
                1,
                vs.as_mut_ptr(),
                ts.as_mut_ptr(),
                4,
                &mut n,
                &mut b,
            )
        },
        UMESH_OK
    );
    assert_eq!((n, b), (2, 1));
    assert_eq!(
        unsafe {
            umesh_connectivity_vertex_ring(
                c,
                1,
                vs.as_mut_ptr(),
                ts.as_mut_ptr(),
                2,
                &mut n,
                &mut b,
            )
        },
        UMESH_ERR_BUFFER_TOO_SMALL
    );
    assert_eq!(
        unsafe {
            umesh_connectivity_vertex_ring(
                c,
                9,
                vs.as_mut_ptr(),
                ts.as_mut_ptr(),
                4,
                &mut n,
                &mut b,
            )
        },
        UMESH_ERR_INVALID_ARGUMENT
    );
    let mut loops = null_mut();
    assert_eq!(
        unsafe { umesh_connectivity_boundary_loops(c, &mut loops) },
        UMESH_OK
    );
    assert_eq!(unsafe { umesh_lists_count(loops) }, 1);
    let off = unsafe { std::slice::from_raw_parts(umesh_lists_offsets(loops), 2) };
    assert_eq!(off, &[0, 4]);
    unsafe { umesh_lists_free(loops) };
    let nb = unsafe { std::slice::from_raw_parts(umesh_connectivity_neighbors(c), 6) };
    assert_eq!(nb.iter().filter(|&&x| x >= 0).count(), 2);
    unsafe { umesh_connectivity_free(c) };

    // Edges and duals.
    let mut e = null_mut();
    assert_eq!(unsafe { umesh_mesh_edges(m, &mut e) }, UMESH_OK);
    assert_eq!(unsafe { umesh_edges_count(e) }, 5);
    unsafe { umesh_edges_free(e) };
    let mut d = null_mut();
    assert_eq!(
        unsafe { umesh_mesh_dual(m, 7, &mut d) },
        UMESH_ERR_INVALID_ARGUMENT
    );
    assert!(d.is_null());
    assert_eq!(
        unsafe { umesh_mesh_dual(m, UMESH_DUAL_MEDIAN, &mut d) },
        UMESH_OK
    );
    let mut areas = null();
    assert_eq!(
        unsafe {
            umesh_dual_view(
                d,
                null_mut(),
                &mut areas,
                null_mut(),
                null_mut(),
                null_mut(),
                null_mut(),
                null_mut(),
            )
        },
        UMESH_OK
    );
    let a = unsafe { std::slice::from_raw_parts(areas, 4) };
    assert!((a.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    unsafe { umesh_dual_free(d) };
    let mut vt = null_mut();
    assert_eq!(unsafe { umesh_mesh_vertex_triangles(m, &mut vt) }, UMESH_OK);
    assert_eq!(unsafe { umesh_lists_count(vt) }, 4);
    unsafe { umesh_lists_free(vt) };

    // Formats by value.
    let path = std::env::temp_dir().join(format!("umesh-ffi-{}.msh", std::process::id()));
    let cpath = CString::new(path.to_str().unwrap()).unwrap();
    assert_eq!(
        unsafe { umesh_mesh_write_format(m, cpath.as_ptr(), 99) },
        UMESH_ERR_INVALID_ARGUMENT
    );
    assert_eq!(
        unsafe { umesh_mesh_write_format(m, cpath.as_ptr(), UMESH_FORMAT_VRML) },
        UMESH_ERR_INVALID_ARGUMENT
    );
    assert_eq!(
        unsafe { umesh_mesh_write_format(m, cpath.as_ptr(), UMESH_FORMAT_MSH22_BINARY) },
        UMESH_OK
    );
    let mut back = null_mut();
    assert_eq!(
        unsafe { umesh_mesh_read(cpath.as_ptr(), &mut back) },
        UMESH_OK
    );
    let tm = unsafe { std::slice::from_raw_parts(umesh_mesh_triangle_markers(back), 2) };
    assert_eq!(tm, &[5, 6]);
    unsafe { umesh_mesh_free(back) };
    std::fs::write(&path, b"$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n").unwrap();
    let mut bad = null_mut();
    assert_eq!(
        unsafe { umesh_mesh_read_format(cpath.as_ptr(), UMESH_FORMAT_MSH22_ASCII, &mut bad) },
        UMESH_ERR_PARSE
    );
    assert!(bad.is_null());
    std::fs::remove_file(&path).unwrap();
    unsafe { umesh_mesh_free(m) };
}

/// A non-manifold mesh is refused where half-edges are needed, and repair makes it usable.
#[test]
fn non_manifold_needs_repair() {
    let xyz = [0., 0., 0., 1., 0., 0., 0., 1., 0., 0., -1., 0., 0., 0., 1.];
    let t = [0, 1, 2, 1, 0, 3, 0, 1, 4];
    let mut m = null_mut();
    assert_eq!(
        unsafe { umesh_mesh_new(3, xyz.as_ptr(), 5, t.as_ptr(), 3, &mut m) },
        UMESH_OK
    );
    let mut c = null_mut();
    assert_eq!(
        unsafe { umesh_mesh_connectivity(m, &mut c) },
        UMESH_ERR_TOPOLOGY
    );
    assert!(c.is_null());
    let mut rr = umesh_repair_report::default();
    assert_eq!(unsafe { umesh_mesh_repair(m, null(), &mut rr) }, UMESH_OK);
    assert_eq!(rr.cut_edges, 1);
    assert_eq!(unsafe { umesh_mesh_connectivity(m, &mut c) }, UMESH_OK);
    unsafe { umesh_connectivity_free(c) };
    unsafe { umesh_mesh_free(m) };
}

#[cfg(feature = "cgns")]
#[test]
fn cgnscheck_accepts_our_files() {
    let Ok(_) = std::process::Command::new("cgnscheck").arg("-h").output() else {
        panic!("cgnscheck (Debian's cgns-convert) is needed with the cgns feature");
    };
    let pslg = umesh::refine::demo::plate_with_holes();
    let cdt = umesh::refine::cdt::triangulate_pslg(&pslg, &Default::default()).unwrap();
    let m = &cdt.mesh;
    let n = cdt.constrained_edges.len();
    let labels = umesh::io::Labels {
        triangle_markers: (0..m.num_triangles()).map(|t| (t % 2) as i32 + 1).collect(),
        edges: cdt.constrained_edges.clone(),
        edge_markers: (0..n as i32).map(|k| k % 3 + 1).collect(),
        vertex_markers: Vec::new(),
    };
    let path = std::env::temp_dir().join(format!("umesh-check-{}.cgns", std::process::id()));
    umesh::io::write_file(m, &labels, &path, umesh::io::Format::Cgns).unwrap();
    let out = std::process::Command::new("cgnscheck")
        .arg(&path)
        .output()
        .unwrap();
    let text =
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    std::fs::remove_file(&path).unwrap();
    assert!(out.status.success(), "{text}");
    assert!(!text.contains("ERROR"), "{text}");
}
