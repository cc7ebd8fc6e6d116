//! Writes the meshing benchmark's domains as `.poly` files into a folder.
fn main() {
    let dir = std::path::PathBuf::from(std::env::args().nth(1).expect("usage: gen_pslg DIR"));
    std::fs::create_dir_all(&dir).unwrap();
    for name in umesh_bench::pslgs::SETS {
        let path = dir.join(format!("{name}.poly"));
        if !path.exists() {
            umesh_bench::pslgs::write_poly(&path, &umesh_bench::pslgs::generate(name)).unwrap();
        }
    }
}
