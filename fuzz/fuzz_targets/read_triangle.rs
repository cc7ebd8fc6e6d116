//! Triangle's .ele reader on arbitrary bytes, against a fixed .node file (the first byte picks
//! where the .ele text splits from a .node text of the fuzzer's own).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let node: &[u8] = b"4 2 0 1\n0 0 0 1\n1 1 0 1\n2 1 1 0\n3 0 1 2\n";
    let (node, ele) = match data.split_first() {
        Some((&k, rest)) if k % 2 == 1 => {
            let at = (k as usize).min(rest.len());
            (&rest[..at], &rest[at..])
        }
        _ => (node, data),
    };
    if let Err(e) = umesh::io::triangle::parse(ele, node, None) {
        assert_eq!(e.kind(), umesh::ErrorKind::Parse);
    }
});
