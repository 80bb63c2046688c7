//! # tabor-validation
//!
//! The `tabor` command line and the reproduction of the paper against the
//! authors' data: [`run`] holds the jobs the CLI calls (also used by the
//! tests), [`reference`] reads the published CSVs, [`plot`] writes SVGs.
#![warn(missing_docs)]

pub mod plot;
pub mod reference;
pub mod run;
