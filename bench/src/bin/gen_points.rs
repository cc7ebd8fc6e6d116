//! Writes the benchmark point sets as binary point files into a folder.
fn main() {
    let dir = std::path::PathBuf::from(std::env::args().nth(1).expect("usage: gen_points DIR"));
    std::fs::create_dir_all(&dir).unwrap();
    for name in umesh_bench::points::SETS {
        let path = dir.join(format!("{name}.bin"));
        if !path.exists() {
            umesh_bench::points::write(&path, &umesh_bench::points::generate(name)).unwrap();
        }
    }
}
