//! Reproduction of the paper's figures against the authors' data: per figure,
//! every curve as CSV, SVG panels, and rows of a deviation report.
//!
//! Implemented so far: Fig 3 (the macro model). The other figures are open
//! work (see the issues); their fast subsets run as tests.

pub mod fig3;
mod report;

pub use report::{write_report, Row};
