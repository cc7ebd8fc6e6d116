//! `umesh_mesh_new`'s validation through the C ABI: arbitrary dimensions, counts, coordinates
//! (NaN and infinities included) and indices give a mesh or a clean status, never a crash.
#![no_main]
use libfuzzer_sys::fuzz_target;
use umesh::ffi::mesh::{umesh_mesh_free, umesh_mesh_new, umesh_mesh_num_triangles};
use umesh::ffi::umesh_status;

fuzz_target!(|data: &[u8]| {
    if data.len() < 3 {
        return;
    }
    let dim = data[0] as i32 % 5;
    let nv = data[1] as usize % 16;
    let nt = data[2] as usize % 16;
    let rest = &data[3..];
    let coords: Vec<f64> = rest
        .chunks_exact(8)
        .take(nv * dim.max(0) as usize)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    let tail = &rest[coords.len() * 8..];
    let tris: Vec<i32> = tail.iter().take(nt * 3).map(|&b| b as i8 as i32).collect();
    let (nv_arg, nt_arg) = if dim > 0 && coords.len() == nv * dim as usize && tris.len() == nt * 3 {
        (nv as i32, nt as i32)
    } else {
        // Not enough bytes for the arrays: claim no more than they hold.
        ((coords.len() / dim.max(1) as usize) as i32, (tris.len() / 3) as i32)
    };
    let mut out = std::ptr::null_mut();
    let s = unsafe { umesh_mesh_new(dim, coords.as_ptr(), nv_arg, tris.as_ptr(), nt_arg, &mut out) };
    if s == umesh_status::UMESH_OK {
        assert!(!out.is_null());
        assert_eq!(unsafe { umesh_mesh_num_triangles(out) }, nt_arg);
        unsafe { umesh_mesh_free(out) };
    } else {
        assert!(out.is_null());
        assert_ne!(s, umesh_status::UMESH_ERR_INTERNAL);
    }
});
