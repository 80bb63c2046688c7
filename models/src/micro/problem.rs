//! A micro-model problem: the membrane BVP built from dimensionless or
//! five-parameter input, on the geometry and mesh that suit its λ, with the
//! pressure bulge it starts from.

use tabor_framework::prelude::*;

use super::bulge::{solve_bulge, BulgeState};
use super::mesh::{edge_layer, micro_mesh};
use super::model::{Geometry, Micro};
use super::parameters::MicroParameters;
use super::split::{clamp_width, outer_stretch, split_mesh};
use crate::error::{check_non_negative, check_positive, ModelError};
use crate::structure::{Membrane, Structure};
use crate::tabor::{check_nu, combined_lambda, Dimensionless};
use crate::traction::TractionLaw;

/// Displacement below contact at which retraction starts (`H = −0.2`).
pub const START_OFFSET: f64 = 0.8;

/// Combined λ from which the contact line of an unpressurised membrane is
/// tracked by the split geometry. Below it (the Bradley-like regime) the
/// disc's fixed mesh serves. From it on the two agree in F_c within their
/// error estimates (a few 1e-8 at λ_E = 0.1 … 10, see the tests), and the
/// split geometry, which never crosses a node, takes a half to a quarter of
/// the time.
pub const SPLIT_LAMBDA: f64 = 0.1;

/// Combined λ from which every run uses the split geometry. Below it two
/// kinds stay on the disc: membranes under pressure, whose bulge can be far
/// more curved than the sphere (the split start then fails, e.g. at
/// λ_E = 1000, λ_p = 1), and whole branches
/// ([`MicroProblem::for_whole_branch`]), since the split geometry ends
/// where the contact closes while the disc goes on along the detached branch.
pub const FULL_SPLIT_LAMBDA: f64 = 10.0;

/// A micro-model problem ready for retraction runs.
#[derive(Clone, Debug)]
pub struct MicroProblem<L: TractionLaw, S: Structure = Membrane> {
    /// The BVP (parameters as in [`MicroParameters`]).
    pub problem: BvpProblem<Micro<L, S>>,
    /// The combined Tabor parameter λ (4.18).
    pub lambda: f64,
    /// Newton options for every solve.
    pub newton: NewtonOptions,
    /// The pressure bulge (`None` without pressure).
    pub bulge: Option<BulgeState>,
    /// Fine spacing the mesh was built from.
    pub spacing: f64,
    /// Relative tolerance on F_c: the mesh is refined (spacing halved, up
    /// to [`refinements_for`] it times) until the error estimate meets it.
    pub tolerance: f64,
}

/// Default relative tolerance on F_c.
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// Halvings of the spacing a pull-off may take to meet the default
/// tolerance (or to start where the base mesh fails).
pub const MAX_REFINEMENTS: usize = 3;

/// Halvings a pull-off may take to meet `tolerance`: [`MAX_REFINEMENTS`]
/// down to [`DEFAULT_TOLERANCE`], and one more per factor 16 below it, the
/// gain of one halving for the order-4 Lobatto scheme (higher orders meet
/// the tolerance in fewer). At 1e-10 the default case (λ_E = 1, 𝓡_f = 100)
/// needs four: 1.8e-10 after three. At most eight more (256 times the
/// nodes), whatever the tolerance (a zero one included).
pub fn refinements_for(tolerance: f64) -> usize {
    let tighter = (DEFAULT_TOLERANCE / tolerance).log2() / 4.0;
    MAX_REFINEMENTS + tighter.ceil().clamp(0.0, 8.0) as usize
}

impl<L: TractionLaw> MicroProblem<L> {
    /// The rescaled problem of Appendix B for the membrane.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for inputs out of range.
    pub fn rescaled(
        law: L,
        d: &Dimensionless,
        spacing: f64,
        scheme: Scheme,
    ) -> Result<Self, ModelError> {
        Self::rescaled_with(law, Membrane, d, spacing, scheme)
    }

    /// The five-parameter problem (4.7)–(4.13) for the membrane: Γ, 𝓡_s,
    /// 𝓡_f, P, 𝒯_pre.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for inputs out of range.
    #[allow(clippy::too_many_arguments)]
    pub fn five_parameter(
        law: L,
        gamma: f64,
        rs_bar: f64,
        rf_bar: f64,
        pressure: f64,
        t_pre: f64,
        nu: f64,
        spacing: f64,
        scheme: Scheme,
    ) -> Result<Self, ModelError> {
        check_positive("gamma", gamma)?;
        check_positive("rs_bar", rs_bar)?;
        check_positive("rf_bar", rf_bar)?;
        check_non_negative("pressure", pressure)?;
        check_non_negative("t_pre", t_pre)?;
        check_nu(nu)?;
        let rs2 = rs_bar * rs_bar;
        let lambda_e = gamma.sqrt() * rs2;
        let lambda_t = gamma * rs2 / t_pre;
        let lambda_p = gamma * rs_bar.powf(8.0 / 3.0) / (pressure * rf_bar).powf(2.0 / 3.0);
        let start = MicroParameters {
            adhesion: gamma * rs2,
            pretension: t_pre,
            pressure,
            delta: START_OFFSET,
            nu,
            compatibility: 1.0 / rs2,
            ..Default::default()
        };
        let lambda = combined_lambda(lambda_e, lambda_t, lambda_p);
        Self::build(law, Membrane, rf_bar, start, lambda, spacing, scheme)
    }
}

impl<L: TractionLaw, S: Structure> MicroProblem<L, S> {
    /// The rescaled problem of Appendix B for `structure`, on the mesh of
    /// fine spacing `spacing`. The error estimate was checked against the
    /// true error at [`DEFAULT_SPACING`](super::DEFAULT_SPACING) and below; on coarser meshes the
    /// base and halved meshes may not yet converge at their order (spacing
    /// 0.1: 1 of 40 sampled cases, an LJ 4-10 law at λ_E = 100, λ_T = 0.3,
    /// 𝓡_f = 200, under-reported 3.6 times; docs/plates.md).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for inputs out of range.
    pub fn rescaled_with(
        law: L,
        structure: S,
        d: &Dimensionless,
        spacing: f64,
        scheme: Scheme,
    ) -> Result<Self, ModelError> {
        d.validate()?;
        structure.validate()?;
        check_positive("spacing", spacing)?;
        let start = MicroParameters {
            adhesion: d.lambda_e * d.lambda_e,
            pretension: d.t_psi(),
            pressure: d.p_psi(),
            delta: START_OFFSET,
            nu: d.nu,
            compatibility: 1.0,
            ..Default::default()
        };
        Self::build(law, structure, d.rf_bar, start, d.lambda(), spacing, scheme)
    }

    fn build(
        law: L,
        structure: S,
        rf: f64,
        start: MicroParameters,
        lambda: f64,
        spacing: f64,
        scheme: Scheme,
    ) -> Result<Self, ModelError> {
        let split_from = if start.pressure == 0.0 {
            SPLIT_LAMBDA
        } else {
            FULL_SPLIT_LAMBDA
        };
        let geometry = if lambda >= split_from {
            Geometry::Split
        } else {
            Geometry::Disc
        };
        let model = Micro::new(
            law,
            structure,
            rf,
            start,
            geometry,
            outer_stretch(rf, lambda),
        );
        let bulge = solve_bulge(&model, lambda, &NewtonOptions::default())?;
        Self::assemble(model, lambda, spacing, scheme, bulge)
    }

    fn assemble(
        model: Micro<L, S>,
        lambda: f64,
        spacing: f64,
        scheme: Scheme,
        bulge: Option<BulgeState>,
    ) -> Result<Self, ModelError> {
        let curvature = bulge.as_ref().map_or(0.0, |b| b.curvature);
        let layer = edge_layer(&model);
        let mesh = match model.geometry {
            Geometry::Disc => micro_mesh(model.rf, lambda, spacing, curvature, layer),
            Geometry::Split => {
                let layer = layer.map(|w| clamp_width(w, model.rf, model.outer_stretch));
                split_mesh(lambda, spacing, model.outer_stretch, layer)
            }
        }
        .map_err(tabor_framework::error::SetupError::from)?;
        let split = model.geometry == Geometry::Split;
        let contact_gap = model.law.contact_gap();
        let mut problem = BvpProblem::new(model, scheme, mesh)?;
        let newton = NewtonOptions::default();
        if split {
            problem.prescribe("contact_gap", contact_gap)?;
            problem.free("contact")?;
        }
        let mut bulge = bulge;
        if let (Some(b), false) = (bulge.as_mut(), split) {
            // The apex on this very mesh, so that Δ = W_c + 1 is contact on it.
            b.apex = b.apex_on(&problem, &newton)?;
        }
        Ok(Self {
            problem,
            lambda,
            newton,
            bulge,
            spacing,
            tolerance: DEFAULT_TOLERANCE,
        })
    }

    /// The same problem in another [`Geometry`] with fine spacing `spacing`
    /// (the default choice: see [`SPLIT_LAMBDA`] and [`FULL_SPLIT_LAMBDA`]).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for a bad spacing.
    pub fn with_geometry(&self, geometry: Geometry, spacing: f64) -> Result<Self, ModelError> {
        check_positive("spacing", spacing)?;
        let mut model = self
            .problem
            .model()
            .inner
            .clone()
            .starting_at(self.problem.parameter_values());
        model.geometry = geometry;
        let mut moved = Self::assemble(
            model,
            self.lambda,
            spacing,
            self.problem.scheme,
            self.bulge.clone(),
        )?;
        moved.tolerance = self.tolerance;
        Ok(moved)
    }

    /// This problem laid out to follow a whole branch past pull-off (fine
    /// spacing `spacing` if the layout changes): the disc below
    /// λ = [`FULL_SPLIT_LAMBDA`], else as it is.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for a bad spacing.
    pub fn for_whole_branch(&self, spacing: f64) -> Result<Self, ModelError> {
        if self.geometry() == Geometry::Split && self.lambda < FULL_SPLIT_LAMBDA {
            self.with_geometry(Geometry::Disc, spacing)
        } else {
            Ok(self.clone())
        }
    }

    /// Apex height `W_c` of the membrane bulged by pressure alone (adhesion
    /// off); 0 without pressure.
    pub fn bulge_height(&self) -> f64 {
        self.bulge.as_ref().map_or(0.0, |b| b.apex)
    }

    /// Position of output `name` among the model's outputs (and so in
    /// every branch point and solution of it).
    ///
    /// # Errors
    /// [`ModelError::Setup`] naming the outputs there are.
    pub fn output_index(&self, name: &str) -> Result<usize, ModelError> {
        let names = self.problem.model().outputs();
        names.iter().position(|n| n == name).ok_or_else(|| {
            tabor_framework::error::SetupError::UnknownOutput {
                name: name.to_string(),
                known: names.join(", "),
            }
            .into()
        })
    }

    /// The layout in use.
    pub fn geometry(&self) -> Geometry {
        self.problem.model().inner.geometry
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_factor_16_below_the_default_tolerance_allows_one_more_halving() {
        assert_eq!(refinements_for(1e-2), MAX_REFINEMENTS);
        assert_eq!(refinements_for(DEFAULT_TOLERANCE), MAX_REFINEMENTS);
        assert_eq!(
            refinements_for(DEFAULT_TOLERANCE / 16.0),
            MAX_REFINEMENTS + 1
        );
        assert_eq!(
            refinements_for(DEFAULT_TOLERANCE / 17.0),
            MAX_REFINEMENTS + 2
        );
        assert_eq!(refinements_for(1e-10), MAX_REFINEMENTS + 4);
        assert_eq!(refinements_for(0.0), MAX_REFINEMENTS + 8);
        assert_eq!(refinements_for(f64::INFINITY), MAX_REFINEMENTS);
    }
}
