//! # tabor-validation
//!
//! The `tabor` command line and the reproduction of the paper against the
//! authors' data: [`run`] holds the jobs the CLI calls (also used by the
//! tests), [`crate::reference`] reads the published CSVs, [`plot`] writes SVGs.
#![warn(missing_docs)]
// Numerical kernels index several arrays with one loop variable; iterator
// chains would hide the stencil.
#![allow(clippy::needless_range_loop)]

pub mod config;
pub mod curve;
pub mod exit;
pub mod input;
pub mod interrupt;
pub mod output;
pub mod plot;
pub mod print;
pub mod reference;
pub mod reproduce;
pub mod run;
pub mod sweep;
mod sweep_threads;
pub mod validity;
