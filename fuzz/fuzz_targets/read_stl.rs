//! The StlBinary reader on arbitrary bytes: a mesh with labels that fit it, or a clean parse or limit
//! error; never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;
use umesh::io::{Format, parse_file};

fuzz_target!(|data: &[u8]| {
    match parse_file(data, Format::StlBinary) {
        Ok(f) => assert!(f.labels.check(&f.mesh).is_ok()),
        Err(e) => assert!(matches!(e.kind(), umesh::ErrorKind::Parse | umesh::ErrorKind::Limit)),
    }
});
