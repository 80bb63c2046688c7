//! Where a row or a column of the discrete system comes from, written for
//! people ("equation 1 on interval 3 [0.3, 0.4]", "state 0 at node 50
//! (x = 0.5)").

use std::fmt;

/// Where a row of the discrete system comes from.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum RowLocation {
    /// Equation `equation` of the collocation/difference equations on interval `interval`.
    Interval {
        /// Interval index.
        interval: usize,
        /// Left end of the interval.
        x: f64,
        /// State equation within the interval.
        equation: usize,
    },
    /// Boundary row `index`.
    Boundary {
        /// Row within the boundary conditions.
        index: usize,
    },
    /// A row added by the caller (e.g. the arclength condition).
    Extra {
        /// Index among the extra rows.
        index: usize,
    },
}

impl fmt::Display for RowLocation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Interval {
                interval,
                x,
                equation,
            } => write!(
                f,
                "equation {equation} on interval {interval} (from x = {x})"
            ),
            Self::Boundary { index } => write!(f, "boundary row {index}"),
            Self::Extra { index } => write!(f, "added row {index}"),
        }
    }
}

/// Where a column (unknown) of the discrete system lives.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum ColumnLocation {
    /// State `state` at node `node`.
    Node {
        /// Node index.
        node: usize,
        /// Node position.
        x: f64,
        /// State index.
        state: usize,
    },
    /// A free (or continued) parameter.
    Parameter {
        /// Parameter name.
        name: String,
    },
}

impl fmt::Display for ColumnLocation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Node { node, x, state } => write!(f, "state {state} at node {node} (x = {x})"),
            Self::Parameter { name } => write!(f, "parameter `{name}`"),
        }
    }
}
