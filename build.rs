//! Regenerates `include/umesh.h` from `src/ffi` with cbindgen, and gives the shared library
//! its SONAME.

use std::path::PathBuf;

fn main() {
    let root =
        PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    println!("cargo:rerun-if-changed=src/ffi");
    println!("cargo:rerun-if-changed=cbindgen.toml");
    println!("cargo:rerun-if-changed=build.rs");

    let major = std::env::var("CARGO_PKG_VERSION_MAJOR").expect("cargo sets the version");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libumesh.so.{major}");
    }

    let config =
        cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml is valid");
    // Only src/ffi makes the ABI: parse its module tree alone, so that no Rust-side item
    // leaks into the header.
    let builder = cbindgen::Builder::new()
        .with_config(config)
        .with_src(root.join("src/ffi/mod.rs"));
    let bindings = builder.generate().expect("cbindgen can read src/ffi");
    let header = root.join("include").join("umesh.h");
    // Write only on change, so that a fresh build leaves a current header untouched and the
    // test command can tell a stale committed header by `git diff`.
    let mut text = Vec::new();
    bindings.write(&mut text);
    if std::fs::read(&header).ok().as_deref() != Some(text.as_slice()) {
        std::fs::create_dir_all(header.parent().unwrap()).expect("include/ can be created");
        std::fs::write(&header, &text).expect("include/umesh.h can be written");
    }
}
