//! The `screwkin` binary: the command line of [`screwkin_experiments::cli`].

fn main() -> std::process::ExitCode {
    std::process::ExitCode::from(screwkin_experiments::cli::run(std::env::args_os()))
}
