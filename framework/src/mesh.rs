//! [`Mesh`]: the nodes `a = x_0 < x_1 < … < x_N = b` of a discretisation.
//!
//! Uniform, graded (nodes clustered towards a point by a smooth map) and
//! refined meshes; refinement splits the intervals an error estimate flags,
//! as scipy's `modify_mesh` does.

use crate::error::MeshError;

/// Strictly increasing mesh nodes.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Mesh {
    nodes: Vec<f64>,
}

impl Mesh {
    /// A mesh from explicit nodes.
    ///
    /// # Errors
    /// [`MeshError`] if there are fewer than two nodes, or a node is not
    /// finite, or the nodes are not strictly increasing.
    pub fn from_nodes(nodes: Vec<f64>) -> Result<Self, MeshError> {
        if nodes.len() < 2 {
            return Err(MeshError::TooFewNodes { nodes: nodes.len() });
        }
        for (i, &x) in nodes.iter().enumerate() {
            if !x.is_finite() {
                return Err(MeshError::NonFinite { index: i });
            }
            if i > 0 && x <= nodes[i - 1] {
                return Err(MeshError::NotIncreasing { index: i, x });
            }
        }
        Ok(Self { nodes })
    }

    /// `intervals` equal intervals on `[a, b]`.
    ///
    /// # Errors
    /// [`MeshError`] if `intervals == 0` or `[a, b]` is empty or not finite.
    pub fn uniform(a: f64, b: f64, intervals: usize) -> Result<Self, MeshError> {
        Self::mapped(a, b, intervals, |s| s)
    }

    /// `intervals` intervals on `[a, b]` whose nodes are the images of a
    /// uniform grid on `[0, 1]` under an increasing map `s ↦ t(s)` with
    /// `t(0) = 0`, `t(1) = 1`.
    ///
    /// # Errors
    /// As [`Mesh::from_nodes`], and if `intervals == 0`.
    pub fn mapped(
        a: f64,
        b: f64,
        intervals: usize,
        map: impl Fn(f64) -> f64,
    ) -> Result<Self, MeshError> {
        if intervals == 0 {
            return Err(MeshError::TooFewNodes { nodes: 1 });
        }
        let nodes = (0..=intervals)
            .map(|i| {
                let s = i as f64 / intervals as f64;
                a + (b - a) * map(s)
            })
            .collect();
        Self::from_nodes(nodes)
    }

    /// A mesh graded towards `focus` (a point of `[a, b]`): the spacing at
    /// `focus` is about `ratio` times the uniform spacing (`0 < ratio ≤ 1`),
    /// growing smoothly away from it. Used where a solution has a layer at a
    /// known place (a contact line, a free end).
    ///
    /// # Errors
    /// [`MeshError::Grading`] if `ratio` is not in `(0, 1]` or `focus` lies
    /// outside `[a, b]`; otherwise as [`Mesh::mapped`].
    pub fn graded(
        a: f64,
        b: f64,
        intervals: usize,
        focus: f64,
        ratio: f64,
    ) -> Result<Self, MeshError> {
        if !(ratio > 0.0 && ratio <= 1.0 && focus >= a && focus <= b) {
            return Err(MeshError::Grading { focus, ratio });
        }
        // Density ρ(t) = ratio + (1 − ratio)·tanh-like bump away from focus,
        // equidistributed numerically on a fine auxiliary grid.
        let c = (focus - a) / (b - a);
        let width = 0.05_f64.max(ratio.sqrt() * 0.2);
        let density = |t: f64| {
            let d = (t - c) / width;
            1.0 / (ratio + (1.0 - ratio) * (d * d / (1.0 + d * d)))
        };
        let fine = 64 * intervals.max(16);
        let mut cumulative = Vec::with_capacity(fine + 1);
        cumulative.push(0.0);
        for i in 0..fine {
            let t = (i as f64 + 0.5) / fine as f64;
            let last = cumulative[i];
            cumulative.push(last + density(t) / fine as f64);
        }
        let total = cumulative[fine];
        let invert = |s: f64| {
            let target = s * total;
            let k = cumulative.partition_point(|&v| v < target).clamp(1, fine);
            let (c0, c1) = (cumulative[k - 1], cumulative[k]);
            ((k - 1) as f64 + (target - c0) / (c1 - c0)) / fine as f64
        };
        Self::mapped(a, b, intervals, invert)
    }

    /// The nodes.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// Number of intervals `N`.
    pub fn intervals(&self) -> usize {
        self.nodes.len() - 1
    }

    /// The end points `(a, b)`.
    pub fn domain(&self) -> (f64, f64) {
        (self.nodes[0], self.nodes[self.nodes.len() - 1])
    }

    /// A new mesh in which interval `i` is split into `pieces[i]` equal parts
    /// (`0` or `1` leaves it alone).
    pub fn split(&self, pieces: &[usize]) -> Self {
        let mut nodes = Vec::with_capacity(self.nodes.len() * 2);
        for i in 0..self.intervals() {
            let (xa, xb) = (self.nodes[i], self.nodes[i + 1]);
            let k = pieces.get(i).copied().unwrap_or(1).max(1);
            for j in 0..k {
                nodes.push(xa + (xb - xa) * j as f64 / k as f64);
            }
        }
        nodes.push(self.nodes[self.nodes.len() - 1]);
        Self { nodes }
    }

    /// A mesh of `intervals` intervals on the same domain that
    /// equidistributes the piecewise-constant `density` (one positive value
    /// per interval of `self`): each new interval holds the same share of
    /// `∫ρ dx`, so that new intervals are short where `ρ` is large.
    pub fn equidistributed(&self, density: &[f64], intervals: usize) -> Self {
        let x = &self.nodes;
        let n = self.intervals();
        let mut cumulative = vec![0.0; n + 1];
        for i in 0..n {
            cumulative[i + 1] = cumulative[i] + density[i] * (x[i + 1] - x[i]);
        }
        let total = cumulative[n];
        let mut nodes = Vec::with_capacity(intervals + 1);
        nodes.push(x[0]);
        for k in 1..intervals {
            let target = total * k as f64 / intervals as f64;
            let i = cumulative.partition_point(|&c| c < target).clamp(1, n) - 1;
            let t = (target - cumulative[i]) / (cumulative[i + 1] - cumulative[i]);
            nodes.push(x[i] + t.clamp(0.0, 1.0) * (x[i + 1] - x[i]));
        }
        nodes.push(x[n]);
        nodes.dedup();
        Self { nodes }
    }

    /// Every interval halved: the second mesh of a two-mesh error estimate.
    pub fn halved(&self) -> Self {
        self.split(&vec![2; self.intervals()])
    }

    /// Index `i` of the interval `[x_i, x_{i+1}]` that contains `x` (clamped).
    pub fn locate(&self, x: f64) -> usize {
        let k = self.nodes.partition_point(|&v| v <= x);
        k.clamp(1, self.intervals()) - 1
    }
}
