//! The integration tests of `tabor-models`, one module per file, built as one
//! test binary: one link and one instantiation of the generic solvers
//! for all of them (run one file's with `cargo test --release -p tabor-models
//! --test suite <module>::`).

mod app;
mod app_plate;
mod bars;
mod estimate;
mod hencky;
mod infer;
mod laws;
mod map;
mod mesh_refinement;
mod micro;
mod plate;
mod plate_geometry;
mod plate_limit;
mod plate_macro;
mod plate_pressure;
mod plate_stretch;
mod plate_stretch_inputs;
mod seeded;
mod si_table;
mod structure;
mod trust;
