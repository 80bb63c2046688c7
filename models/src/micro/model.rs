//! The Greenwood-type model (paper eqs 4.8–4.13) as a [`Model`]: a
//! [`Structure`] (the membrane by default) loaded by pressure and a
//! traction law `L` on `0 ≤ R ≤ 𝓡_f`, laid out on the disc or cut at the
//! contact line ([`Geometry`]).
//!
//! The gap `G = R²/2 − V` is a difference of O(1) numbers even where the
//! structure and the sphere are far above the clamp (a pressure bulge of
//! 10⁶ z0), since state 0 is the height `V = W − Δ` below the apex.
//! Parameters: see [`MicroParameters`]. Integrals: the force
//! `𝓕 = 2∫ t(G) R dR` (4.13, in units of πγR_s) and the adhesion energy
//! `2∫ U(G) R dR` (in units of πγa_*², Fig 5d).

use tabor_framework::{Model, Parameter, Scalar};

use super::parameters::{index, MicroParameters};
use super::side::side;
use super::split;
use crate::structure::{Edge, Field, Membrane, Structure};
use crate::traction::TractionLaw;

/// How the radius is laid out on the computational interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Geometry {
    /// `0 ≤ R ≤ 𝓡_f` directly, the structure's states.
    Disc,
    /// Cut at the contact line `R = a` and both sides mapped onto `[0, 1]`,
    /// the structure's states inside then outside (see [`super::split`]).
    Split,
}

/// The micro model with traction law `L` and structure `S`.
#[derive(Clone, Debug)]
pub struct Micro<L, S = Membrane> {
    /// The traction law.
    pub law: L,
    /// The structure.
    pub structure: S,
    /// Clamp radius 𝓡_f.
    pub rf: f64,
    /// Starting values of the shared parameters.
    pub start: MicroParameters,
    /// Starting values of the structure's own parameters (its
    /// [`Structure::parameters`] order).
    pub own: Vec<f64>,
    /// Layout of the radius.
    pub geometry: Geometry,
    /// Stretch of the split geometry's outer map (see [`split::outer_stretch`]; 0: cubic).
    pub outer_stretch: f64,
    /// States of the structure on one side (its names counted once: the
    /// equations ask for it at every node).
    side: usize,
}

impl<L: TractionLaw, S: Structure> Micro<L, S> {
    /// A model on `geometry` with the structure's own parameters at their
    /// defaults.
    pub fn new(
        law: L,
        structure: S,
        rf: f64,
        start: MicroParameters,
        geometry: Geometry,
        outer_stretch: f64,
    ) -> Self {
        let own = structure.parameters().iter().map(|p| p.value).collect();
        let side = structure.state_names().len();
        Self {
            law,
            structure,
            rf,
            start,
            own,
            geometry,
            outer_stretch,
            side,
        }
    }

    /// States of the structure on one side.
    fn side_states(&self) -> usize {
        self.side
    }

    /// The same model starting from parameter values `values` (in the
    /// model's order, as a problem or solution holds them).
    pub fn starting_at(mut self, values: &[f64]) -> Self {
        self.start = MicroParameters::from_values(values);
        let own = self.own.len();
        self.own
            .copy_from_slice(&values[index::SHARED..index::SHARED + own]);
        self
    }

    /// The structure's `(R, W)` of a solution at its mesh nodes, in
    /// increasing `R` (both sides of the split geometry joined at the
    /// contact line).
    pub fn profile(&self, solution: &tabor_framework::problem::Solution) -> Vec<(f64, f64)> {
        let x = solution.mesh.nodes();
        let m = solution.values.len() / x.len();
        let params = MicroParameters::of(solution);
        // W = V + Δ.
        let w = |i: usize, j: usize| solution.values[i * m + j] + params.delta;
        match self.geometry {
            Geometry::Disc => x.iter().enumerate().map(|(i, &r)| (r, w(i, 0))).collect(),
            Geometry::Split => {
                let a = params.contact;
                let outer_v = self.side_states();
                let inside = x
                    .iter()
                    .enumerate()
                    .map(|(i, &xi)| (split::inner(xi, a).0, w(i, 0)));
                let outside = x.iter().enumerate().rev().skip(1).map(|(i, &xi)| {
                    (
                        split::outer(xi, a, self.rf, self.outer_stretch).0,
                        w(i, outer_v),
                    )
                });
                inside.chain(outside).collect()
            }
        }
    }

    /// The clamp's view of the parameters `p`.
    fn edge<'a, D: Scalar>(&self, p: &'a [D]) -> Edge<'a, D> {
        Edge {
            radius: self.rf,
            delta: p[index::DELTA],
            nu: p[index::NU],
            tension: p[index::PRETENSION] + p[index::HOMOTOPY].exp() - 1.0,
            own: &p[index::SHARED..],
        }
    }

    /// Vertical load the clamp carries in `solution` (see
    /// [`Structure::clamp_load`]).
    pub fn clamp_load(&self, solution: &tabor_framework::problem::Solution) -> f64 {
        let m = solution.states;
        let s = self.side_states();
        let nodes = solution.mesh.nodes().len();
        let at_clamp = match self.geometry {
            Geometry::Disc => &solution.values[(nodes - 1) * m..(nodes - 1) * m + s],
            Geometry::Split => &solution.values[s..2 * s],
        };
        self.structure
            .clamp_load(at_clamp, &self.edge(&solution.params))
    }
}

impl<L: TractionLaw, S: Structure> Model for Micro<L, S> {
    fn states(&self) -> usize {
        match self.geometry {
            Geometry::Disc => self.side_states(),
            Geometry::Split => 2 * self.side_states(),
        }
    }

    fn domain(&self) -> (f64, f64) {
        match self.geometry {
            Geometry::Disc => (0.0, self.rf),
            Geometry::Split => (0.0, 1.0),
        }
    }

    fn parameters(&self) -> Vec<Parameter> {
        let own = self.structure.parameters().into_iter().zip(&self.own);
        MicroParameters::NAMES
            .iter()
            .zip(self.start.values())
            .map(|(n, v)| Parameter::new(*n, v))
            .chain(own.map(|(p, &v)| Parameter::new(p.name, v)))
            .collect()
    }

    fn rhs<D: Scalar>(&self, x: f64, y: &[D], p: &[D], dy: &mut [D]) {
        let mut q = [D::from(0.0); 2];
        self.rhs_and_integrand(x, y, p, dy, &mut q);
    }

    /// Both sides of the split geometry are mapped onto `[0, 1]`: their
    /// derivatives scale with `dR/dξ`, and the force integrand is the inner
    /// side's minus the outer's (the outer one runs from the clamp inwards).
    fn rhs_and_integrand<D: Scalar>(&self, x: f64, y: &[D], p: &[D], dy: &mut [D], q: &mut [D]) {
        let (law, structure) = (&self.law, &self.structure);
        match self.geometry {
            Geometry::Disc => side(law, structure, x, x == 0.0, y, p, dy, q),
            Geometry::Split => {
                let s = self.side_states();
                let a = p[index::CONTACT];
                let (mut qi, mut qo) = ([D::from(0.0); 2], [D::from(0.0); 2]);
                let (dy_in, dy_out) = dy.split_at_mut(s);
                let (r, dr) = split::inner(x, a);
                side(law, structure, r, x == 0.0, &y[..s], p, dy_in, &mut qi);
                let (r, dr_out) = split::outer(x, a, self.rf, self.outer_stretch);
                side(law, structure, r, false, &y[s..], p, dy_out, &mut qo);
                dy_in.iter_mut().for_each(|d| *d *= dr);
                dy_out.iter_mut().for_each(|d| *d *= dr_out);
                for j in 0..2 {
                    q[j] = qi[j] * dr - qo[j] * dr_out;
                }
            }
        }
    }

    /// Centre rows, then clamp rows (on the split geometry both at `ξ = 0`),
    /// then on the split geometry continuity of every state at the cut.
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], res: &mut [D]) {
        let s = self.side_states();
        let c = self.structure.centre_rows();
        let (centre, clamp) = match self.geometry {
            Geometry::Disc => (ya, yb),
            Geometry::Split => (ya, &ya[s..]),
        };
        let field = Field {
            compatibility: p[index::COMPATIBILITY],
            own: &p[index::SHARED..],
        };
        self.structure.centre(centre, &field, &mut res[..c]);
        self.structure.edge(clamp, &self.edge(p), &mut res[c..s]);
        if self.geometry == Geometry::Split {
            for j in 0..s {
                res[s + j] = yb[j] - yb[s + j];
            }
        }
    }

    fn state_names(&self) -> Vec<String> {
        let names = self.structure.state_names();
        match self.geometry {
            Geometry::Disc => names,
            Geometry::Split => names
                .iter()
                .map(|n| format!("{n}_in"))
                .chain(names.iter().map(|n| format!("{n}_out")))
                .collect(),
        }
    }

    fn integrals(&self) -> usize {
        2
    }

    fn integrand<D: Scalar>(&self, x: f64, y: &[D], p: &[D], q: &mut [D]) {
        let mut dy = vec![D::from(0.0); self.states()];
        self.rhs_and_integrand(x, y, p, &mut dy, q);
    }

    fn outputs(&self) -> Vec<String> {
        let mut names = vec!["force", "adhesion_energy", "w_center", "gap_center"];
        if self.geometry == Geometry::Split {
            names.extend(["contact_radius", "contact_gap"]);
        }
        names.into_iter().map(String::from).collect()
    }

    fn output<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], integrals: &[D], o: &mut [D]) {
        o[0] = integrals[0];
        o[1] = integrals[1];
        o[2] = ya[0] + p[index::DELTA];
        o[3] = -ya[0];
        if self.geometry == Geometry::Split {
            let a = p[index::CONTACT];
            o[4] = a;
            o[5] = a * a * 0.5 - yb[0];
        }
    }
}
