//! The integration tests of `tabor-validation`, one module per file, built as one
//! test binary: one link and one instantiation of the generic solvers
//! for all of them (run one file's with `cargo test --release -p tabor-validation
//! --test suite <module>::`).

mod cli;
mod cli_bad_config;
mod cli_bad_input;
mod cli_bad_macro;
mod cli_infer;
mod cli_laws;
mod cli_map;
mod cli_output;
mod cli_plate;
mod common;
mod curve_landing;
mod fig3;
mod fig4;
mod fig6;
mod fig7;
mod figure_plate;
mod input_corpus;
mod macro_micro;
mod report_browser;
mod reproduce;
mod sweep_threads;
mod validity;
