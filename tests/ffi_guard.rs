//! Every `extern "C"` function runs its whole body inside the panic guard, and the header
//! declares exactly the functions `src/ffi` defines.

use std::path::Path;

/// (name, first statement of the body) of every `extern "C" fn` in one source file.
fn entry_points(source: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = source;
    while let Some(at) = rest.find("extern \"C\" fn ") {
        let after = &rest[at + "extern \"C\" fn ".len()..];
        let name: String = after
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        let open = after.find('{').expect("a function body");
        let body = after[open + 1..].trim_start();
        let first: String = body.chars().take_while(|&c| c != '(').collect();
        out.push((name, first.trim().to_string()));
        rest = &after[open..];
    }
    out
}

#[test]
fn every_entry_point_goes_through_the_guard() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/ffi");
    let header =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("include/umesh.h"))
            .unwrap();
    let mut names = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let source = std::fs::read_to_string(&path).unwrap();
        for (name, first) in entry_points(&source) {
            assert!(
                name.starts_with("umesh_"),
                "{}: {name} lacks the umesh_ prefix",
                path.display()
            );
            // A comment line may come first; the body proper must be the guard call.
            let ok = first == "ffi_guard" || first == "ffi_guard_value" || {
                let body_start = source.find(&format!("fn {name}(")).unwrap();
                let body = &source[body_start..];
                let open = body.find('{').unwrap();
                body[open + 1..]
                    .lines()
                    .map(str::trim)
                    .find(|l| !l.is_empty() && !l.starts_with("//"))
                    .is_some_and(|l| {
                        l.starts_with("ffi_guard(") || l.starts_with("ffi_guard_value(")
                    })
            };
            assert!(
                ok,
                "{}: {name} does not start with ffi_guard: {first}",
                path.display()
            );
            assert!(
                source.contains(&format!(
                    "#[unsafe(no_mangle)]\npub unsafe extern \"C\" fn {name}("
                )) || source.contains(&format!(
                    "#[unsafe(no_mangle)]\npub extern \"C\" fn {name}("
                )),
                "{name} is not exported with #[unsafe(no_mangle)] pub"
            );
            assert!(
                header.contains(&format!(" {name}(")) || header.contains(&format!("*{name}(")),
                "{name} is missing from include/umesh.h"
            );
            names.push(name);
        }
    }
    assert!(names.len() >= 15, "found only {names:?}");
    // And nothing in the header that src/ffi does not define.
    for decl in header.match_indices("umesh_").map(|(i, _)| &header[i..]) {
        let name: String = decl
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if decl[name.len()..].starts_with('(') {
            assert!(
                names.contains(&name),
                "the header declares {name}, which src/ffi does not define"
            );
        }
    }
}
