//! CGNS files through libcgns (the mid-level library): one unstructured zone of TRI_3 sections
//! (one per distinct triangle marker, named `Region_<marker>`: triangles are grouped by marker,
//! in their order within a group), BAR_2 sections for the marked edges (one per marker, named
//! `BC_<marker>`, each with a boundary condition on its elements). Reading
//! takes every unstructured zone of the first base, merged; MIXED sections are split by type;
//! other element types are skipped and counted. Vertex markers have no CGNS home and are not
//! written.

use super::labels::{Labels, MeshFile, check_element};
use crate::error::{Error, ErrorKind, Result};
use crate::mesh::{MAX_COUNT, TriMesh};
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::Path;
use std::sync::Mutex;

/// libcgns's index type: `int` in Debian's (legacy, 32-bit) build, `long` in a 64-bit one.
#[cfg(not(cgns_size64))]
type CgSize = i32;
#[cfg(cgns_size64)]
type CgSize = i64;

const MODE_READ: c_int = 0;
const MODE_WRITE: c_int = 1;
const UNSTRUCTURED: c_int = 3;
const REAL_DOUBLE: c_int = 4;
const BAR_2: c_int = 3;
const TRI_3: c_int = 5;
const MIXED: c_int = 20;
const BC_GENERAL: c_int = 8;
const POINT_RANGE: c_int = 4;
const ELEMENT_RANGE: c_int = 6;
const ELEMENT_LIST: c_int = 7;
const POINT_LIST: c_int = 2;
const EDGE_CENTER: c_int = 8;

#[link(name = "cgns")]
unsafe extern "C" {
    fn cg_open(filename: *const c_char, mode: c_int, fn_: *mut c_int) -> c_int;
    fn cg_close(fn_: c_int) -> c_int;
    fn cg_get_error() -> *const c_char;
    fn cg_nbases(fn_: c_int, n: *mut c_int) -> c_int;
    fn cg_base_read(
        fn_: c_int,
        b: c_int,
        name: *mut c_char,
        cell: *mut c_int,
        phys: *mut c_int,
    ) -> c_int;
    fn cg_base_write(
        fn_: c_int,
        name: *const c_char,
        cell: c_int,
        phys: c_int,
        b: *mut c_int,
    ) -> c_int;
    fn cg_nzones(fn_: c_int, b: c_int, n: *mut c_int) -> c_int;
    fn cg_zone_type(fn_: c_int, b: c_int, z: c_int, t: *mut c_int) -> c_int;
    fn cg_zone_read(fn_: c_int, b: c_int, z: c_int, name: *mut c_char, size: *mut CgSize) -> c_int;
    fn cg_zone_write(
        fn_: c_int,
        b: c_int,
        name: *const c_char,
        size: *const CgSize,
        t: c_int,
        z: *mut c_int,
    ) -> c_int;
    fn cg_coord_read(
        fn_: c_int,
        b: c_int,
        z: c_int,
        name: *const c_char,
        t: c_int,
        rmin: *const CgSize,
        rmax: *const CgSize,
        data: *mut c_void,
    ) -> c_int;
    fn cg_coord_write(
        fn_: c_int,
        b: c_int,
        z: c_int,
        t: c_int,
        name: *const c_char,
        data: *const c_void,
        c: *mut c_int,
    ) -> c_int;
    fn cg_nsections(fn_: c_int, b: c_int, z: c_int, n: *mut c_int) -> c_int;
    fn cg_section_read(
        fn_: c_int,
        b: c_int,
        z: c_int,
        s: c_int,
        name: *mut c_char,
        t: *mut c_int,
        start: *mut CgSize,
        end: *mut CgSize,
        nbndry: *mut c_int,
        parent: *mut c_int,
    ) -> c_int;
    fn cg_ElementDataSize(fn_: c_int, b: c_int, z: c_int, s: c_int, size: *mut CgSize) -> c_int;
    fn cg_elements_read(
        fn_: c_int,
        b: c_int,
        z: c_int,
        s: c_int,
        elements: *mut CgSize,
        parent: *mut CgSize,
    ) -> c_int;
    fn cg_poly_elements_read(
        fn_: c_int,
        b: c_int,
        z: c_int,
        s: c_int,
        elements: *mut CgSize,
        offsets: *mut CgSize,
        parent: *mut CgSize,
    ) -> c_int;
    fn cg_section_write(
        fn_: c_int,
        b: c_int,
        z: c_int,
        name: *const c_char,
        t: c_int,
        start: CgSize,
        end: CgSize,
        nbndry: c_int,
        elements: *const CgSize,
        s: *mut c_int,
    ) -> c_int;
    fn cg_npe(t: c_int, npe: *mut c_int) -> c_int;
    fn cg_nbocos(fn_: c_int, b: c_int, z: c_int, n: *mut c_int) -> c_int;
    fn cg_boco_info(
        fn_: c_int,
        b: c_int,
        z: c_int,
        bc: c_int,
        name: *mut c_char,
        bctype: *mut c_int,
        ptset: *mut c_int,
        npnts: *mut CgSize,
        normal_index: *mut c_int,
        normal_size: *mut CgSize,
        normal_type: *mut c_int,
        ndataset: *mut c_int,
    ) -> c_int;
    fn cg_boco_read(
        fn_: c_int,
        b: c_int,
        z: c_int,
        bc: c_int,
        pnts: *mut CgSize,
        normals: *mut c_void,
    ) -> c_int;
    fn cg_boco_write(
        fn_: c_int,
        b: c_int,
        z: c_int,
        name: *const c_char,
        bctype: c_int,
        ptset: c_int,
        npnts: CgSize,
        pnts: *const CgSize,
        bc: *mut c_int,
    ) -> c_int;
    fn cg_boco_gridlocation_write(fn_: c_int, b: c_int, z: c_int, bc: c_int, loc: c_int) -> c_int;
}

/// libcgns keeps its open files and last error in globals: one call sequence at a time.
static LIBRARY: Mutex<()> = Mutex::new(());

fn cg_message() -> String {
    // SAFETY: libcgns returns a pointer to its static, NUL-terminated message buffer.
    unsafe { CStr::from_ptr(cg_get_error()) }
        .to_string_lossy()
        .into_owned()
}

fn check(status: c_int, what: &str) -> Result<()> {
    if status == 0 {
        Ok(())
    } else {
        Err(Error::parse(format!("{what}: {}", cg_message())))
    }
}

/// Closes the file when dropped, so every early return releases it.
struct File(c_int);

impl Drop for File {
    fn drop(&mut self) {
        // SAFETY: the index came from cg_open and is closed once.
        unsafe { cg_close(self.0) };
    }
}

fn c_path(path: &Path) -> Result<CString> {
    CString::new(path.as_os_str().as_encoded_bytes()).map_err(|_| {
        Error::invalid_argument(format!("'{}': a path with a NUL byte", path.display()))
    })
}

fn name_of(buf: &[c_char; 33]) -> String {
    // SAFETY: libcgns writes a NUL-terminated name of at most 32 characters.
    unsafe { CStr::from_ptr(buf.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

/// The marker a section or boundary condition named `<prefix>_<int>[_k]` carries.
fn marker_in(name: &str, prefix: &str) -> Option<i32> {
    let rest = name.strip_prefix(prefix)?.strip_prefix('_')?;
    rest.split('_').next()?.parse().ok()
}

/// Reads a CGNS file.
pub fn read(path: &Path) -> Result<MeshFile> {
    let _lock = LIBRARY.lock().unwrap_or_else(|e| e.into_inner());
    if !path.exists() {
        return Err(Error::new(
            ErrorKind::Io,
            format!("cannot read '{}': no such file", path.display()),
        ));
    }
    let file_len = std::fs::metadata(path).map(|m| m.len()).unwrap_or(0);
    let cpath = c_path(path)?;
    let mut fh = 0;
    // SAFETY: a NUL-terminated path and a writable int.
    check(
        unsafe { cg_open(cpath.as_ptr(), MODE_READ, &mut fh) },
        "not a CGNS file",
    )?;
    let file = File(fh);
    let f = file.0;
    let mut nbases = 0;
    check(unsafe { cg_nbases(f, &mut nbases) }, "reading the bases")?;
    if nbases < 1 {
        return Err(Error::parse("the file has no CGNS base"));
    }
    let mut name = [0 as c_char; 33];
    let (mut cell_dim, mut phys_dim) = (0, 0);
    check(
        unsafe { cg_base_read(f, 1, name.as_mut_ptr(), &mut cell_dim, &mut phys_dim) },
        "reading base 1",
    )?;
    if cell_dim != 2 || !(2..=3).contains(&phys_dim) {
        return Err(Error::parse(format!(
            "base 1 has cell dimension {cell_dim} and physical dimension {phys_dim}; \
a surface or planar mesh has 2 and 2 or 3"
        )));
    }
    let dim = phys_dim as usize;
    let mut nzones = 0;
    check(unsafe { cg_nzones(f, 1, &mut nzones) }, "reading the zones")?;
    let mut coords: Vec<f64> = Vec::new();
    let mut tris: Vec<[u32; 3]> = Vec::new();
    let mut labels = Labels::default();
    let mut skipped = 0usize;
    for z in 1..=nzones {
        let mut ty = 0;
        check(
            unsafe { cg_zone_type(f, 1, z, &mut ty) },
            "reading a zone type",
        )?;
        if ty != UNSTRUCTURED {
            skipped += 1;
            continue;
        }
        let mut size = [0 as CgSize; 9];
        check(
            unsafe { cg_zone_read(f, 1, z, name.as_mut_ptr(), size.as_mut_ptr()) },
            "reading a zone",
        )?;
        let zone = name_of(&name);
        let nv = usize::try_from(size[0]).unwrap_or(0);
        let base = coords.len() / dim;
        if base + nv > MAX_COUNT {
            return Err(Error::limit(format!("zone '{zone}': too many vertices")));
        }
        // Every stored coordinate takes at least 4 bytes: a zone claiming more vertices than
        // the file can hold is corrupt, and nothing is allocated for it.
        if nv.saturating_mul(4 * dim) as u64 > file_len {
            return Err(Error::parse(format!(
                "zone '{zone}' claims {nv} vertices; the {file_len}-byte file cannot hold them"
            )));
        }
        let mut axes: Vec<Vec<f64>> = Vec::new();
        for axis in ["CoordinateX", "CoordinateY", "CoordinateZ"]
            .iter()
            .take(dim)
        {
            let mut v = vec![0.0f64; nv];
            let (lo, hi) = (1 as CgSize, nv as CgSize);
            let cname = CString::new(*axis).unwrap();
            if nv > 0 {
                check(
                    unsafe {
                        cg_coord_read(
                            f,
                            1,
                            z,
                            cname.as_ptr(),
                            REAL_DOUBLE,
                            &lo,
                            &hi,
                            v.as_mut_ptr().cast(),
                        )
                    },
                    &format!("zone '{zone}': reading {axis}"),
                )?;
            }
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(Error::parse(format!(
                    "zone '{zone}': {axis} of vertex {i} is not finite"
                )));
            }
            axes.push(v);
        }
        for i in 0..nv {
            for a in &axes {
                coords.push(a[i]);
            }
        }
        let zone_info = Zone {
            f,
            z,
            name: &zone,
            base,
            nv,
            file_len,
        };
        read_zone(&zone_info, &mut tris, &mut labels, &mut skipped)?;
    }
    drop(file);
    let mesh = TriMesh::new(dim, coords, tris).map_err(|e| Error::parse(e.message()))?;
    Ok(MeshFile {
        mesh,
        labels,
        skipped_elements: skipped,
    })
}

/// The zone being read: file and zone indices, name, first vertex in the merged mesh, vertex
/// count, and the file's size (the bound on every count it claims).
struct Zone<'a> {
    f: c_int,
    z: c_int,
    name: &'a str,
    base: usize,
    nv: usize,
    file_len: u64,
}

fn read_zone(
    zi: &Zone,
    tris: &mut Vec<[u32; 3]>,
    labels: &mut Labels,
    skipped: &mut usize,
) -> Result<()> {
    let (f, z, zone, base, nv, file_len) = (zi.f, zi.z, zi.name, zi.base, zi.nv, zi.file_len);
    // Boundary conditions: which element numbers each one covers, for BAR_2 sections whose
    // names carry no marker.
    let mut nbocos = 0;
    check(
        unsafe { cg_nbocos(f, 1, z, &mut nbocos) },
        "reading the boundary conditions",
    )?;
    let mut bocos: Vec<(i32, Vec<CgSize>, bool)> = Vec::new();
    for bc in 1..=nbocos {
        let mut name = [0 as c_char; 33];
        let (mut bctype, mut ptset, mut nidx, mut ntype, mut nds) = (0, 0, [0; 3], 0, 0);
        let (mut npnts, mut nsize) = (0 as CgSize, 0 as CgSize);
        check(
            unsafe {
                cg_boco_info(
                    f,
                    1,
                    z,
                    bc,
                    name.as_mut_ptr(),
                    &mut bctype,
                    &mut ptset,
                    &mut npnts,
                    nidx.as_mut_ptr(),
                    &mut nsize,
                    &mut ntype,
                    &mut nds,
                )
            },
            "reading a boundary condition",
        )?;
        let n = usize::try_from(npnts).unwrap_or(0);
        if n as u64 > file_len / 4 + 2 {
            return Err(Error::parse(format!(
                "zone '{zone}': a boundary condition of {n} points"
            )));
        }
        let range = matches!(ptset, ELEMENT_RANGE | POINT_RANGE);
        if !(range || matches!(ptset, ELEMENT_LIST | POINT_LIST)) {
            continue;
        }
        let mut pts = vec![0 as CgSize; n.max(2)];
        check(
            unsafe { cg_boco_read(f, 1, z, bc, pts.as_mut_ptr(), std::ptr::null_mut()) },
            "reading a boundary condition's elements",
        )?;
        let m = marker_in(&name_of(&name), "BC").unwrap_or(bc);
        bocos.push((m, pts, range));
    }
    let boco_of = |e: CgSize| {
        bocos
            .iter()
            .find(|(_, p, range)| {
                if *range {
                    p.len() >= 2 && p[0] <= e && e <= p[1]
                } else {
                    p.contains(&e)
                }
            })
            .map_or(0, |b| b.0)
    };
    let mut nsec = 0;
    check(
        unsafe { cg_nsections(f, 1, z, &mut nsec) },
        "reading the sections",
    )?;
    let mut tri_sections = 0;
    for s in 1..=nsec {
        let mut name = [0 as c_char; 33];
        let (mut ty, mut nb, mut parent) = (0, 0, 0);
        let (mut start, mut end) = (0 as CgSize, 0 as CgSize);
        check(
            unsafe {
                cg_section_read(
                    f,
                    1,
                    z,
                    s,
                    name.as_mut_ptr(),
                    &mut ty,
                    &mut start,
                    &mut end,
                    &mut nb,
                    &mut parent,
                )
            },
            "reading a section",
        )?;
        let sname = name_of(&name);
        let count = usize::try_from(end - start + 1).map_err(|_| {
            Error::parse(format!(
                "zone '{zone}' section '{sname}': element range {start}..{end}"
            ))
        })?;
        let mut data_size = 0 as CgSize;
        check(
            unsafe { cg_ElementDataSize(f, 1, z, s, &mut data_size) },
            "reading a section's size",
        )?;
        let data_size = usize::try_from(data_size).unwrap_or(0);
        if data_size as u64 > file_len / 4 + 1 || count as u64 > file_len + 1 {
            return Err(Error::parse(format!(
                "zone '{zone}' section '{sname}': {data_size} values"
            )));
        }
        let mut conn = vec![0 as CgSize; data_size.max(1)];
        let mut offsets: Vec<CgSize> = Vec::new();
        if ty == MIXED {
            offsets = vec![0 as CgSize; count + 1];
            check(
                unsafe {
                    cg_poly_elements_read(
                        f,
                        1,
                        z,
                        s,
                        conn.as_mut_ptr(),
                        offsets.as_mut_ptr(),
                        std::ptr::null_mut(),
                    )
                },
                "reading a section's elements",
            )?;
        } else {
            check(
                unsafe { cg_elements_read(f, 1, z, s, conn.as_mut_ptr(), std::ptr::null_mut()) },
                "reading a section's elements",
            )?;
        }
        let vertex = |k: CgSize, e: usize| -> Result<u32> {
            if k < 1 || k as usize > nv {
                return Err(Error::parse(format!(
                    "zone '{zone}' section '{sname}' element {e}: node {k} is outside 1..={nv}"
                )));
            }
            Ok((base + k as usize - 1) as u32)
        };
        if ty == TRI_3 || ty == MIXED {
            tri_sections += 1;
        }
        let tri_marker = marker_in(&sname, "Region").unwrap_or(tri_sections);
        let mut npe = 0;
        if ty != MIXED {
            check(unsafe { cg_npe(ty, &mut npe) }, "an element type")?;
        }
        for e in 0..count {
            let (ety, nodes): (c_int, &[CgSize]) = if ty == MIXED {
                let (a, b) = (offsets[e] as usize, offsets[e + 1] as usize);
                if a >= b || b > conn.len() {
                    return Err(Error::parse(format!(
                        "zone '{zone}' section '{sname}': bad offsets at element {e}"
                    )));
                }
                (conn[a] as c_int, &conn[a + 1..b])
            } else {
                let k = npe.max(0) as usize;
                if (e + 1) * k > conn.len() {
                    return Err(Error::parse(format!(
                        "zone '{zone}' section '{sname}': too few nodes for {count} elements"
                    )));
                }
                (ty, &conn[e * k..(e + 1) * k])
            };
            match ety {
                TRI_3 if nodes.len() == 3 => {
                    let t = [
                        vertex(nodes[0], e)?,
                        vertex(nodes[1], e)?,
                        vertex(nodes[2], e)?,
                    ];
                    check_element(t, base + nv, || {
                        format!("zone '{zone}' section '{sname}' element {e}")
                    })?;
                    tris.push(t);
                    labels.triangle_markers.push(tri_marker);
                }
                BAR_2 if nodes.len() == 2 => {
                    let (a, b) = (vertex(nodes[0], e)?, vertex(nodes[1], e)?);
                    if a != b {
                        labels.edges.push([a, b]);
                        let m =
                            marker_in(&sname, "BC").unwrap_or_else(|| boco_of(start + e as CgSize));
                        labels.edge_markers.push(m);
                    }
                }
                _ => *skipped += 1,
            }
        }
    }
    Ok(())
}

/// Writes a CGNS file (a partial file is removed on failure).
pub fn write(mesh: &TriMesh, labels: &Labels, path: &Path) -> Result<()> {
    let r = write_inner(mesh, labels, path);
    if let Err(e) = &r {
        let _ = std::fs::remove_file(path);
        return Err(Error::new(
            ErrorKind::Io,
            format!("cannot write '{}': {}", path.display(), e.message()),
        ));
    }
    r
}

fn write_inner(mesh: &TriMesh, labels: &Labels, path: &Path) -> Result<()> {
    let _lock = LIBRARY.lock().unwrap_or_else(|e| e.into_inner());
    let cpath = c_path(path)?;
    let mut fh = 0;
    check(
        unsafe { cg_open(cpath.as_ptr(), MODE_WRITE, &mut fh) },
        "cg_open",
    )?;
    let file = File(fh);
    let f = file.0;
    let dim = mesh.dim();
    let mut b = 0;
    let bname = CString::new("Base").unwrap();
    check(
        unsafe { cg_base_write(f, bname.as_ptr(), 2, dim as c_int, &mut b) },
        "cg_base_write",
    )?;
    let nv = mesh.num_vertices();
    let nt = mesh.num_triangles();
    let size = [nv as CgSize, nt as CgSize, 0];
    let zname = CString::new("Zone").unwrap();
    let mut z = 0;
    check(
        unsafe { cg_zone_write(f, b, zname.as_ptr(), size.as_ptr(), UNSTRUCTURED, &mut z) },
        "cg_zone_write",
    )?;
    for (k, axis) in ["CoordinateX", "CoordinateY", "CoordinateZ"]
        .iter()
        .take(dim)
        .enumerate()
    {
        let v: Vec<f64> = (0..nv).map(|i| mesh.point(i)[k]).collect();
        let cname = CString::new(*axis).unwrap();
        let mut c = 0;
        check(
            unsafe {
                cg_coord_write(
                    f,
                    b,
                    z,
                    REAL_DOUBLE,
                    cname.as_ptr(),
                    v.as_ptr().cast(),
                    &mut c,
                )
            },
            "cg_coord_write",
        )?;
    }
    // One section per distinct marker, as CGNS models regions and boundary patches; elements
    // keep their order within a section.
    let groups = |markers: &dyn Fn(usize) -> i32, n: usize| {
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by_key(|&i| markers(i));
        let mut g: Vec<(i32, Vec<usize>)> = Vec::new();
        for i in order {
            match g.last_mut() {
                Some(last) if last.0 == markers(i) => last.1.push(i),
                _ => g.push((markers(i), vec![i])),
            }
        }
        g
    };
    // Elements are numbered across sections: triangles first, then the marked edges.
    let mut next = 1 as CgSize;
    let mut section = |name: &CString, ty: c_int, conn: &[CgSize], count: usize| {
        let (first, last) = (next, next + count as CgSize - 1);
        next = last + 1;
        let mut s = 0;
        check(
            unsafe {
                cg_section_write(
                    f,
                    b,
                    z,
                    name.as_ptr(),
                    ty,
                    first,
                    last,
                    0,
                    conn.as_ptr(),
                    &mut s,
                )
            },
            "cg_section_write",
        )
        .map(|_| (first, last))
    };
    let tri_marker = |t: usize| labels.triangle_markers.get(t).copied().unwrap_or(0);
    for (m, members) in groups(&tri_marker, nt) {
        let conn: Vec<CgSize> = members
            .iter()
            .flat_map(|&t| mesh.triangles()[t].map(|v| v as CgSize + 1))
            .collect();
        let name = CString::new(format!("Region_{m}")).unwrap();
        section(&name, TRI_3, &conn, members.len())?;
    }
    let edge_marker = |e: usize| labels.edge_markers[e];
    for (m, members) in groups(&edge_marker, labels.edges.len()) {
        let conn: Vec<CgSize> = members
            .iter()
            .flat_map(|&e| labels.edges[e].map(|v| v as CgSize + 1))
            .collect();
        let name = CString::new(format!("BC_{m}")).unwrap();
        let (first, last) = section(&name, BAR_2, &conn, members.len())?;
        let range = [first, last];
        let mut bc = 0;
        check(
            unsafe {
                cg_boco_write(
                    f,
                    b,
                    z,
                    name.as_ptr(),
                    BC_GENERAL,
                    POINT_RANGE,
                    2,
                    range.as_ptr(),
                    &mut bc,
                )
            },
            "cg_boco_write",
        )?;
        check(
            unsafe { cg_boco_gridlocation_write(f, b, z, bc, EDGE_CENTER) },
            "cg_boco_gridlocation_write",
        )?;
    }
    drop(file);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_with_regions_and_boundary_conditions() {
        let m = TriMesh::new(
            2,
            vec![0., 0., 1., 0., 1., 1., 0., 1.],
            vec![[0, 1, 2], [0, 2, 3]],
        )
        .unwrap();
        let l = Labels {
            triangle_markers: vec![4, 9],
            edges: vec![[0, 1], [1, 2], [2, 3]],
            edge_markers: vec![1, 1, 2],
            ..Labels::default()
        };
        let path = std::env::temp_dir().join(format!("umesh-cgns-{}.cgns", std::process::id()));
        write(&m, &l, &path).unwrap();
        let f = read(&path).unwrap();
        std::fs::remove_file(&path).unwrap();
        assert_eq!(f.mesh, m);
        assert_eq!(f.labels, l);
        let e = read(Path::new("/nonexistent/x.cgns")).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::Io);
    }

    #[test]
    fn truncated_and_foreign_files_are_parse_errors() {
        let m = TriMesh::new(2, vec![0., 0., 1., 0., 0., 1.], vec![[0, 1, 2]]).unwrap();
        let path = std::env::temp_dir().join(format!("umesh-cgns-bad-{}.cgns", std::process::id()));
        write(&m, &Labels::default(), &path).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        for cut in [0, 8, bytes.len() / 4, bytes.len() / 2, bytes.len() - 16] {
            std::fs::write(&path, &bytes[..cut]).unwrap();
            match read(&path) {
                Ok(f) => assert!(f.mesh.num_triangles() <= 1),
                Err(e) => assert_eq!(e.kind(), ErrorKind::Parse, "{e}"),
            }
        }
        std::fs::write(&path, b"solid x\nendsolid x\n").unwrap();
        assert_eq!(read(&path).unwrap_err().kind(), ErrorKind::Parse);
        std::fs::remove_file(&path).unwrap();
    }
}
