//! The command line's jobs: each calls [`tabor_models::app`] and prints or
//! writes what it returns.

pub mod bradley;
pub mod curve;
pub mod decimals;
pub mod example;
pub mod infer;
pub mod infer_batch;
pub mod macro_job;
pub mod map;
pub mod pulloff;
pub mod sweep;
