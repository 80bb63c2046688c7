//! Building the macro plate's problem ([`MacroProblem<PlateFvk>`]): the
//! model from the membrane's inputs plus the bending stiffness, and a mesh
//! graded towards both ends of the annulus, where the plate has bending
//! layers of width `ℓ = √(𝒟/N̄)` (at the contact line it carries the
//! curvature jump, at the clamp it brings the slope to zero).

use tabor_framework::error::SetupError;
use tabor_framework::prelude::*;

use super::branch::{MacroInput, MacroProblem};
use super::plate_fvk::{PlateFvk, PlateFvkParameters};
use crate::error::{check_open, check_positive, ModelError, ParameterError};

/// The plate's own inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MacroPlate {
    /// 𝒟 = D/(Et a_*²) > 0.
    pub bending: f64,
    /// Factor `c ∈ [0, 1]` on the in-plane stretching: 1 for the
    /// Föppl–von Kármán plate, 0 for the linear plate (its in-plane state
    /// is then the pretension's alone). Without pretension the in-plane
    /// state is linear in `c`, so `c` scales Et at fixed κ̂, 𝒟 and Γ (the
    /// groups the out-of-plane problem sees): `c → 0` is `Et → 0`.
    pub stretching: f64,
}

/// The mesh of a macro plate problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlateMesh {
    /// Intervals of the uniform part (spacing `1/intervals` in `s`).
    pub intervals: usize,
    /// Largest contact radius the mesh must resolve the contact line's
    /// layer at (the layer is thinnest in `s` there).
    pub a_max: f64,
}

/// Layers are met with spacing `ℓ/4`, growing by this fraction per interval.
const GROWTH: f64 = 0.08;

impl MacroProblem<PlateFvk> {
    /// The plate with inputs `input` and `plate` on `mesh`.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for inputs out of range (`bending` must be
    /// positive and finite, `a_max` inside the clamp).
    pub fn plate(
        input: MacroInput,
        plate: MacroPlate,
        mesh: PlateMesh,
    ) -> Result<Self, ModelError> {
        input.validate()?;
        check_positive("bending", plate.bending)?;
        if !(0.0..=1.0).contains(&plate.stretching) {
            return Err(ParameterError::new("stretching", plate.stretching, "[0, 1]").into());
        }
        let rs_bar = input.rs_bar();
        let rf_bar = rs_bar / input.alpha;
        let a_min = 1e-4 * rs_bar;
        check_open("a_max", mesh.a_max, a_min, rf_bar)?;
        let model = PlateFvk {
            gamma: input.gamma,
            t_pre: input.t_pre,
            pressure: input.pressure,
            nu: input.nu,
            stretching: plate.stretching,
            rs_bar,
            rf_bar,
            start: PlateFvkParameters {
                contact_radius: a_min,
                delta: 0.0,
                adhesion: 1.0,
                bending: plate.bending,
            },
        };
        // The tension scale of (3.21) in these units: pretension, pressure
        // (T_p) and the adhesion's own stretching (δ_*/a_*)² = 1/R̄_s².
        let tension =
            input.t_pre + (input.pressure / input.alpha).powf(2.0 / 3.0) + rs_bar.powi(-2);
        let layer = (plate.bending / tension).sqrt();
        // Widths in s: ds = dR̄/(R̄ ln(R̄_f/A)), thinnest at the largest A
        // for the contact line and at the smallest A for the clamp.
        let first = layer / (mesh.a_max * (rf_bar / mesh.a_max).ln());
        let last = layer / (rf_bar * (rf_bar / a_min).ln());
        let nodes = layered(mesh.intervals.max(8), first / 4.0, last / 4.0);
        let mesh = Mesh::from_nodes(nodes).map_err(SetupError::from)?;
        let mut problem = BvpProblem::new(model, Scheme::Collocation, mesh)?;
        problem.free("delta")?;
        Ok(Self {
            problem,
            input,
            newton: NewtonOptions::default(),
        })
    }
}

/// Nodes on `[0, 1]` with spacing `1/intervals`, refined towards `s = 0` to
/// `first` and towards `s = 1` to `last` (where smaller), growing by
/// [`GROWTH`] per interval away from each end.
fn layered(intervals: usize, first: f64, last: f64) -> Vec<f64> {
    let uniform = 1.0 / intervals as f64;
    let spacing = |s: f64| {
        uniform
            .min(first + GROWTH * s)
            .min(last + GROWTH * (1.0 - s))
    };
    let mut nodes = vec![0.0];
    let mut s = 0.0;
    while s < 1.0 {
        s += spacing(s);
        nodes.push(s);
    }
    // The last step overshoots by less than one spacing: scale it back.
    let end = s;
    nodes.iter_mut().for_each(|x| *x /= end);
    nodes
}
