//! `tabor`: pull-off forces of elastic membranes on a rigid sphere.
//!
//! With no arguments it runs the built-in graphene example. See the README
//! for the commands; the command line lives in `tabor_validation::cli`.

fn main() -> std::process::ExitCode {
    tabor_validation::cli::main()
}
