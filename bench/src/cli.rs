//! The command lines of the benchmark programs.

/// The program's arguments, where the first names one of `commands` (a command and the
/// number of arguments it takes, the program's name and its own included); otherwise `usage`
/// is printed and the program exits with status 2.
pub fn command_args(usage: &str, commands: &[(&str, usize)]) -> Vec<String> {
    let a: Vec<String> = std::env::args().collect();
    let wanted = a
        .get(1)
        .and_then(|c| commands.iter().find(|(name, _)| name == c))
        .map(|&(_, n)| n);
    if wanted != Some(a.len()) {
        eprintln!("{usage}");
        std::process::exit(2);
    }
    a
}
