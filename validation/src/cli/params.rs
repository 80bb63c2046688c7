//! The input groups that several commands flatten into their flags: the
//! micro model's input (dimensionless or SI, with bending and the law), the
//! macro model's groups and the inverse problem's knowns.

use clap::Args;
use tabor_models::app::given::{RawInput, RawMacro};
use tabor_models::app::infer::Field;
use tabor_models::app::Unknown;

use crate::infer_input::RawInfer;

/// Dimensionless (`--lambda-e … --rf-bar …`) or SI (`--et … --gamma … --rs … --rf … --z0 …`)
/// input of the micro model, and its traction law.
///
/// Every number accepts a leading `-` (`-1`, `-inf`), so that a bad value
/// reaches the range check and its message instead of being read as a flag.
#[derive(Args, Clone)]
pub struct Params {
    /// λ_E (4.15), dimensionless input.
    #[arg(long, allow_hyphen_values = true)]
    lambda_e: Option<f64>,
    /// λ_T (4.16); omitted: no pretension.
    #[arg(long, allow_hyphen_values = true)]
    lambda_t: Option<f64>,
    /// λ_p (4.17); omitted: no pressure.
    #[arg(long, allow_hyphen_values = true)]
    lambda_p: Option<f64>,
    /// 𝓡_f = R_f/√(z0 R_s).
    #[arg(long, allow_hyphen_values = true)]
    rf_bar: Option<f64>,
    #[command(flatten)]
    si: Si,
    /// LJ equilibrium spacing z0, m.
    #[arg(long, allow_hyphen_values = true)]
    z0: Option<f64>,
    /// Traction law: lj-3-9 (default), lj:N,M (Lennard-Jones N-M), morse:RANGE, rydberg:RANGE or table:FILE.csv (columns G,t or g_m,traction_Pa).
    #[arg(long)]
    law: Option<String>,
    #[command(flatten)]
    bending: Bending,
}

/// A plate's bending (at most one of these; none: the membrane).
#[derive(Args, Clone, Copy)]
struct Bending {
    /// Plate: bending stiffness D, N·m (SI input; graphene 2.24e-19 = 1.4 eV).
    #[arg(long, allow_hyphen_values = true)]
    bending_stiffness: Option<f64>,
    /// Plate: thickness t, m, with --young (D = E t³/12(1-ν²), Et = E t).
    #[arg(long, allow_hyphen_values = true)]
    thickness: Option<f64>,
    /// Plate: Young's modulus E, Pa, with --thickness.
    #[arg(long, allow_hyphen_values = true)]
    young: Option<f64>,
    /// Plate: rescaled bending stiffness D̄ = D/(Et z0²).
    #[arg(long, allow_hyphen_values = true)]
    d_bar: Option<f64>,
    /// Plate: bending Tabor parameter λ_D = γR_s²/D (D̄ = λ_E²/λ_D).
    #[arg(long, allow_hyphen_values = true)]
    lambda_d: Option<f64>,
}

/// The SI quantities every model takes (all but z0).
#[derive(Args, Clone, Copy)]
struct Si {
    /// In-plane stiffness Et, N/m.
    #[arg(long, allow_hyphen_values = true)]
    et: Option<f64>,
    /// Adhesion energy γ, J/m².
    #[arg(long, allow_hyphen_values = true)]
    gamma: Option<f64>,
    /// Sphere radius R_s, m.
    #[arg(long, allow_hyphen_values = true)]
    rs: Option<f64>,
    /// Membrane (hole) radius R_f, m.
    #[arg(long, allow_hyphen_values = true)]
    rf: Option<f64>,
    /// Pretension T_pre, N/m (SI input; omitted: none).
    #[arg(long, allow_hyphen_values = true)]
    t_pre: Option<f64>,
    /// Pressure p, Pa (SI input; omitted: none).
    #[arg(long, allow_hyphen_values = true)]
    p: Option<f64>,
    /// Poisson ratio (default 0.165, graphene).
    #[arg(long, allow_hyphen_values = true)]
    nu: Option<f64>,
}

impl Params {
    /// The parameters as given.
    pub fn raw(&self) -> RawInput {
        let si = self.si;
        RawInput {
            lambda_e: self.lambda_e,
            lambda_t: self.lambda_t,
            lambda_p: self.lambda_p,
            rf_bar: self.rf_bar,
            et: si.et,
            gamma: si.gamma,
            rs: si.rs,
            rf: si.rf,
            z0: self.z0,
            t_pre: si.t_pre,
            p: si.p,
            nu: si.nu,
            law: self.law.clone(),
            bending_stiffness: self.bending.bending_stiffness,
            thickness: self.bending.thickness,
            young: self.bending.young,
            d_bar: self.bending.d_bar,
            lambda_d: self.bending.lambda_d,
        }
    }
}

/// Dimensionless (`--gamma-bar … --alpha …`) or SI (`--et … --gamma … --rs … --rf …`)
/// input of the macro model.
#[derive(Args, Clone, Copy)]
pub struct MacroParams {
    /// Γ = γ/Et, dimensionless input.
    #[arg(long, allow_hyphen_values = true)]
    gamma_bar: Option<f64>,
    /// 𝒯_pre = T_pre/Et; omitted: no pretension.
    #[arg(long, allow_hyphen_values = true)]
    t_pre_bar: Option<f64>,
    /// P = p R_s/Et; omitted: no pressure.
    #[arg(long, allow_hyphen_values = true)]
    p_bar: Option<f64>,
    /// α = R_s/R_f.
    #[arg(long, allow_hyphen_values = true)]
    alpha: Option<f64>,
    #[command(flatten)]
    si: Si,
}

impl MacroParams {
    /// The parameters as given.
    pub fn raw(&self) -> RawMacro {
        let si = self.si;
        RawMacro {
            gamma_bar: self.gamma_bar,
            t_pre_bar: self.t_pre_bar,
            p_bar: self.p_bar,
            alpha: self.alpha,
            et: si.et,
            gamma: si.gamma,
            rs: si.rs,
            rf: si.rf,
            t_pre: si.t_pre,
            p: si.p,
            nu: si.nu,
        }
    }
}

/// The measured force and the known inputs of `tabor infer`: numbers in SI
/// units or with a unit, each optionally with an uncertainty
/// (`--et "340 ± 20"`, `"340+-20 N/m"`, `"340 ± 5%"`).
#[derive(Args, Clone)]
pub struct InferParams {
    /// Measured pull-off force, tensile magnitude (N, or with a unit: "279.6 nN").
    #[arg(long, allow_hyphen_values = true)]
    force: Option<String>,
    /// In-plane stiffness Et (N/m).
    #[arg(long, allow_hyphen_values = true)]
    et: Option<String>,
    /// Adhesion energy γ (J/m²), when Et or T_pre is the unknown.
    #[arg(long, allow_hyphen_values = true)]
    gamma: Option<String>,
    /// Sphere radius R_s (m).
    #[arg(long, allow_hyphen_values = true)]
    rs: Option<String>,
    /// Membrane (hole) radius R_f (m).
    #[arg(long, allow_hyphen_values = true)]
    rf: Option<String>,
    /// LJ equilibrium spacing z0 (m).
    #[arg(long, allow_hyphen_values = true)]
    z0: Option<String>,
    /// Pretension T_pre (N/m; omitted: none).
    #[arg(long, allow_hyphen_values = true)]
    t_pre: Option<String>,
    /// Pressure p (Pa; omitted: none).
    #[arg(long, allow_hyphen_values = true)]
    p: Option<String>,
    /// Poisson ratio (default 0.165).
    #[arg(long, allow_hyphen_values = true)]
    nu: Option<String>,
    /// Traction law: lj-3-9 (default), lj:N,M or morse:RANGE.
    #[arg(long)]
    law: Option<String>,
    /// A plate's bending stiffness D (N·m, or with a unit: "1.4 eV"; exact); omitted: the membrane.
    #[arg(long, allow_hyphen_values = true)]
    bending_stiffness: Option<String>,
}

impl InferParams {
    /// The inputs as given.
    pub fn raw(&self, unknown: Option<Unknown>, tol: Option<f64>) -> RawInfer {
        let values = [
            (Field::Et, &self.et),
            (Field::Gamma, &self.gamma),
            (Field::Rs, &self.rs),
            (Field::Rf, &self.rf),
            (Field::Z0, &self.z0),
            (Field::TPre, &self.t_pre),
            (Field::P, &self.p),
            (Field::Nu, &self.nu),
        ]
        .into_iter()
        .filter_map(|(f, v)| v.clone().map(|v| (f, v)))
        .collect();
        RawInfer {
            force: self.force.clone(),
            values,
            unknown,
            law: self.law.clone(),
            tol,
            unit_optional: true,
            bending_stiffness: self.bending_stiffness.clone(),
        }
    }
}
