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

    cgns_index_size();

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

/// With the `cgns` feature, tells the code whether libcgns indexes with 64-bit integers (its
/// `cgsize_t`), from the installed `cgnstypes.h` (directory CGNS_INCLUDE_DIR, default
/// /usr/include).
fn cgns_index_size() {
    println!("cargo::rustc-check-cfg=cfg(cgns_size64)");
    println!("cargo:rerun-if-env-changed=CGNS_INCLUDE_DIR");
    if std::env::var_os("CARGO_FEATURE_CGNS").is_none() {
        return;
    }
    let dir = std::env::var("CGNS_INCLUDE_DIR").unwrap_or_else(|_| "/usr/include".into());
    let header = PathBuf::from(dir).join("cgnstypes.h");
    let text = std::fs::read_to_string(&header).unwrap_or_else(|e| {
        panic!(
            "the cgns feature needs libcgns's headers ({}: {e}); install libcgns-dev",
            header.display()
        )
    });
    let defined = |name: &str| {
        text.lines().any(|l| {
            let t: Vec<&str> = l.split_whitespace().collect();
            t.len() >= 3 && t[0] == "#define" && t[1] == name && t[2] == "1"
        })
    };
    if !defined("CG_BUILD_LEGACY") && defined("CG_BUILD_64BIT") {
        println!("cargo:rustc-cfg=cgns_size64");
    }
}
