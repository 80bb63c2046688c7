//! Dense output: a solution between its nodes by the interpolant of the
//! scheme that computed it.
//!
//! * Lobatto IIIA (and the box scheme): the C¹ cubic Hermite interpolant
//!   through the nodal values and slopes `f(x_i, y_i)` — the Lobatto
//!   scheme's own collocation polynomial, fourth order. Where a nodal slope
//!   is not finite (a singular term at `x = 0` without its limit, allowed
//!   for the box scheme) that interval falls back to linear interpolation.
//! * Gauss–Legendre with `s` points: the collocation polynomial of degree
//!   `s` in each interval, `u(x_a + t h) = y_a + h Σ_l K_l ∫₀ᵗ L_l`, from the
//!   stage slopes `K_l`; order `s + 1` between the nodes.

use super::collocation::hermite;
use super::gauss::Tableau;
use crate::mesh::Mesh;
use crate::model::Model;

/// How a solution is evaluated between its nodes (see the module docs).
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) enum Interpolant {
    /// Piecewise linear.
    #[default]
    Linear,
    /// Cubic Hermite with these nodal slopes (node-major).
    Hermite(Vec<f64>),
    /// The Gauss collocation polynomial: `points` and the stage slopes
    /// (interval-major, `points × m` each).
    Collocation { points: usize, slopes: Vec<f64> },
}

/// A solution's nodes and values, the data an interpolant completes.
pub(crate) struct Nodal<'a> {
    pub mesh: &'a Mesh,
    pub values: &'a [f64],
    pub states: usize,
}

impl Interpolant {
    /// The Hermite interpolant of nodal values, slopes from `model`.
    pub fn hermite<M: Model>(model: &M, nodal: &Nodal, params: &[f64]) -> Self {
        let m = nodal.states;
        let mut slopes = vec![0.0; nodal.values.len()];
        for (i, &x) in nodal.mesh.nodes().iter().enumerate() {
            let range = i * m..(i + 1) * m;
            model.rhs(x, &nodal.values[range.clone()], params, &mut slopes[range]);
        }
        Self::Hermite(slopes)
    }

    /// Value `y` and derivative `dy` of all states at `x` (clamped to the mesh).
    pub fn evaluate(&self, nodal: &Nodal, x: f64, y: &mut [f64], dy: &mut [f64]) {
        let m = nodal.states;
        let i = nodal.mesh.locate(x);
        let nodes = nodal.mesh.nodes();
        let h = nodes[i + 1] - nodes[i];
        let t = ((x - nodes[i]) / h).clamp(0.0, 1.0);
        let (ya, yb) = (
            &nodal.values[i * m..(i + 1) * m],
            &nodal.values[(i + 1) * m..(i + 2) * m],
        );
        match self {
            Self::Hermite(slopes) => {
                let (fa, fb) = (
                    &slopes[i * m..(i + 1) * m],
                    &slopes[(i + 1) * m..(i + 2) * m],
                );
                if fa.iter().chain(fb).all(|v| v.is_finite()) {
                    return hermite(ya, yb, fa, fb, h, t, y, dy);
                }
            }
            Self::Collocation { points, slopes } => {
                let tableau = Tableau::of(*points);
                let k = &slopes[i * points * m..(i + 1) * points * m];
                let (mut basis, mut integrals) = (vec![0.0; *points], vec![0.0; *points]);
                tableau.basis(t, &mut basis);
                tableau.integrals(t, &mut integrals);
                for q in 0..m {
                    y[q] = ya[q];
                    dy[q] = 0.0;
                    for l in 0..*points {
                        y[q] += h * integrals[l] * k[l * m + q];
                        dy[q] += basis[l] * k[l * m + q];
                    }
                }
                return;
            }
            Self::Linear => {}
        }
        for q in 0..m {
            y[q] = (1.0 - t) * ya[q] + t * yb[q];
            dy[q] = (yb[q] - ya[q]) / h;
        }
    }
}
