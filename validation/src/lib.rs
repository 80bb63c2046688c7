//! # tabor-validation
//!
//! The `tabor` command line and the reproduction of the paper against the
//! authors' data. The jobs themselves are [`tabor_models::app`]'s; here
//! [`cli`] parses, [`config`] and [`naming`] turn flags and TOML keys into
//! the application's inputs (resolved by [`tabor_models::app::given`]), [`jobs`] prints and writes what the jobs
//! return, [`reproduce`] compares with the published CSVs (read by
//! [`reference`]) and [`plot`] writes SVGs.
#![warn(missing_docs)]
// Numerical kernels index several arrays with one loop variable; iterator
// chains would hide the stencil.
#![allow(clippy::needless_range_loop)]

pub mod cli;
pub mod config;
pub mod exit;
pub mod figure;
pub mod infer_csv;
pub mod infer_input;
pub mod interrupt;
pub mod jobs;
pub mod naming;
pub mod output;
pub mod plot;
pub mod reference;
pub mod reproduce;
pub mod units;
