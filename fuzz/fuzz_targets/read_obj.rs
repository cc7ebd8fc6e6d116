//! OBJ reader: any bytes give a valid mesh or a parse/limit error, never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;
use umesh::io::{Format, parse};

fuzz_target!(|data: &[u8]| {
    if let Err(e) = parse(data, Format::Obj) {
        assert!(matches!(e.kind(), umesh::ErrorKind::Parse | umesh::ErrorKind::Limit), "{e:?}");
    }
});
