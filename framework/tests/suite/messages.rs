//! Failures are typed and their messages written for people: they say
//! where (row, state, x) and what to do, and hold no `Debug` output.

use tabor_framework::error::{
    ColumnLocation, LinearSolveError, NewtonFailure, NonFiniteResidual, RowLocation,
};
use tabor_framework::prelude::*;
use tabor_framework::testing::{check_jacobian, Bratu};

/// `y₀' = y₁`, `y₁' = −2y₁/x − y₀` (no limit at `x = 0`), with `written`
/// of its `declared` boundary rows written, or two copies of the same row.
struct Rows {
    declared: usize,
    written: usize,
    duplicate: bool,
}

impl Model for Rows {
    fn states(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        Vec::new()
    }
    fn boundary_conditions(&self) -> usize {
        self.declared
    }
    fn rhs<D: Scalar>(&self, x: f64, y: &[D], _p: &[D], dy: &mut [D]) {
        dy[0] = y[1];
        dy[1] = -y[1] * (2.0 / x) - y[0];
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        let rows = [ya[1], yb[0] - 1.0];
        for (i, out) in r.iter_mut().enumerate().take(self.written) {
            *out = if self.duplicate { rows[1] } else { rows[i] };
        }
    }
}

fn failure(model: Rows, scheme: Scheme) -> (NewtonFailure, String) {
    let mesh = Mesh::uniform(0.0, 1.0, 50).unwrap();
    let problem = BvpProblem::new(model, scheme, mesh).unwrap();
    let guess = |_: f64| vec![1.0, 0.0];
    let err = problem
        .solve(&Guess::Function(&guess), &NewtonOptions::default())
        .unwrap_err();
    let message = err.to_string();
    let SolveError::Newton(newton) = err else {
        panic!("not a Newton failure: {message}");
    };
    (newton.report().failure.clone().unwrap(), message)
}

/// No `Debug` rendering of an enum, option or struct.
fn reads_as_prose(message: &str) {
    for debug in ["{", "Some(", "None", "Node", "Interval"] {
        assert!(!message.contains(debug), "`{debug}` in: {message}");
    }
}

#[test]
fn a_non_finite_start_names_row_state_and_x_and_suggests_the_limit() {
    let rows = Rows {
        declared: 2,
        written: 2,
        duplicate: false,
    };
    let (failure, message) = failure(rows, Scheme::Collocation);
    let NewtonFailure::NonFiniteStart(NonFiniteResidual { row, state, x, .. }) = failure else {
        panic!("{message}");
    };
    assert_eq!(
        row,
        RowLocation::Interval {
            interval: 0,
            x: 0.0,
            equation: 1
        }
    );
    assert_eq!(state.as_deref(), Some("y1"));
    assert_eq!(x, Some(0.0));
    assert!(message.contains("state `y1`"), "{message}");
    assert!(message.contains("not finite at x = 0"), "{message}");
    assert!(message.contains("regular limit"), "{message}");
    reads_as_prose(&message);
}

#[test]
fn too_few_boundary_rows_says_how_many_are_needed() {
    let rows = Rows {
        declared: 1,
        written: 1,
        duplicate: false,
    };
    let problem = BvpProblem::new(
        rows,
        Scheme::Collocation,
        Mesh::uniform(0.0, 1.0, 8).unwrap(),
    )
    .unwrap();
    let message = problem.check().unwrap_err().to_string();
    assert_eq!(
        message,
        "2 states and 0 free parameters need 2 boundary rows; the model declares 1"
    );
}

#[test]
fn a_boundary_row_never_written_is_named() {
    // The box scheme needs no limit at x = 0, so Newton gets to the Jacobian.
    let rows = Rows {
        declared: 2,
        written: 1,
        duplicate: false,
    };
    let (failure, message) = failure(rows, Scheme::FiniteDifference);
    assert_eq!(
        failure,
        NewtonFailure::DegenerateRow {
            row: RowLocation::Boundary { index: 1 },
            non_finite: false
        }
    );
    assert!(message.contains("boundary row 1"), "{message}");
    assert!(message.contains("identically zero"), "{message}");
    reads_as_prose(&message);
}

#[test]
fn a_singular_jacobian_keeps_its_typed_location() {
    let rows = Rows {
        declared: 2,
        written: 2,
        duplicate: true,
    };
    let (failure, message) = failure(rows, Scheme::FiniteDifference);
    let NewtonFailure::Linear(LinearSolveError::Singular { location }) = failure else {
        panic!("{message}");
    };
    assert!(
        matches!(location, ColumnLocation::Node { .. }),
        "{location:?}"
    );
    assert!(
        message.contains(&format!("zero pivot at {location}")),
        "{message}"
    );
    reads_as_prose(&message);
}

#[test]
fn locations_read_as_prose() {
    let node = ColumnLocation::Node {
        node: 50,
        x: 0.5,
        state: 1,
    };
    let singular = LinearSolveError::Singular { location: node };
    assert_eq!(
        singular.to_string(),
        "singular Jacobian: zero pivot at state 1 at node 50 (x = 0.5)"
    );
    let row = RowLocation::Interval {
        interval: 3,
        x: 0.25,
        equation: 0,
    };
    assert_eq!(row.to_string(), "equation 0 on interval 3 (from x = 0.25)");
}

#[test]
fn the_jacobian_check_has_no_false_mismatch_at_zero_unknowns() {
    // Bratu at the flat start u = 0: with a step proportional to |u| the
    // check reported rounding (1e-7) as a mismatch.
    let mesh = Mesh::uniform(0.0, 1.0, 20).unwrap();
    let mut problem = BvpProblem::new(Bratu, Scheme::Collocation, mesh).unwrap();
    problem.set("lambda", 1.0).unwrap();
    let system = problem.discretised(&[]);
    let u = vec![0.0; system.columns()];
    let error = check_jacobian(&system, &u);
    assert!(error < 1e-9, "{error:e}");
}
