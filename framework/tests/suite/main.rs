//! The integration tests of `tabor-framework`, one module per file, built as one
//! test binary: one link and one instantiation of the generic solvers
//! for all of them (run one file's with `cargo test --release -p tabor-framework
//! --test suite <module>::`).

mod adaptive;
mod branch_switching;
mod bratu_fold;
mod bratu_solve;
mod controlled;
mod convergence_order;
mod cusp;
mod domain;
mod events;
mod fold_location;
mod fold_not_branch_point;
mod gauss_orders;
mod jacobian_vs_fd;
mod linear_paths;
mod mesh_adaptation;
mod messages;
mod names;
mod natural;
mod singular_term;
mod unknown_parameter;
