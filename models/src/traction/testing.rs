//! The consistency check every traction law must pass, public so that a
//! law written outside this crate is checked exactly like the shipped ones.
//!
//! [`law_is_consistent`] tests a law against the normalisation of the
//! [module docs](super) and returns a [`LawReport`] of what it measured, or
//! the first [`LawDefect`] found, with the numbers:
//!
//! * `t = −dU/dG` (a dual-number derivative of the potential) at
//!   [`DERIVATIVE_GAPS`] and at the contact gap;
//! * `t(1) = 0` and `U(1) = 1`;
//! * repulsion below contact: `t(G) < 0` at [`REPULSION_GAPS`];
//! * the contact gap `G*` finite and above 1, with `t(G*) > 0`, and equal to
//!   the first maximum of the traction found numerically (so a closed form
//!   that overrides [`TractionLaw::contact_gap`] is checked against the law);
//! * the work of separation `∫₁^∞ t dG = 1` by quadrature, independently of
//!   `U`, and that this integral converges (see [`law_is_consistent`]).

use num_dual::Dual64;

use super::{numerical_contact_gap, TractionLaw};

/// Gaps where `t = −U'` is checked (the contact gap is added).
pub const DERIVATIVE_GAPS: [f64; 7] = [0.8, 0.9, 1.0, 1.3, 2.0, 5.0, 20.0];
/// Gaps below contact where the traction must be repulsive.
pub const REPULSION_GAPS: [f64; 4] = [0.5, 0.8, 0.9, 0.99];
/// Largest `|t + U'| / (1 + |t|)` accepted.
pub const DERIVATIVE_TOLERANCE: f64 = 1e-11;
/// Largest `|t(1)|` and `|U(1) − 1|` accepted.
pub const AT_CONTACT_TOLERANCE: f64 = 1e-12;
/// Largest `|∫₁^∞ t − 1|` accepted.
pub const WORK_TOLERANCE: f64 = 1e-9;
/// Largest relative difference between `contact_gap()` and the numerical maximum.
pub const CONTACT_GAP_TOLERANCE: f64 = 1e-10;

/// Doublings of the gap the work quadrature spans: `[1, 2³⁰]`.
const DOUBLINGS: i32 = 30;
/// Sub-intervals of each doubling `[2ʲ, 2ʲ⁺¹]`.
const PIECES: usize = 64;
/// Nodes and weights of 8-point Gauss–Legendre on `[−1, 1]` (positive half).
const GAUSS: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// What [`law_is_consistent`] measured on a law that passed.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LawReport {
    /// The law's name.
    pub name: String,
    /// Its contact gap `G*` (the traction maximum).
    pub contact_gap: f64,
    /// Its largest traction `t(G*)`.
    pub max_traction: f64,
    /// Its intrinsic range `γ/σ_max = 1/t(G*)`, in units of z0.
    pub intrinsic_range: f64,
    /// `∫₁^∞ t dG` by quadrature, the extrapolated tail included.
    pub work: f64,
    /// The extrapolated tail beyond `G = 2³⁰` included in `work`.
    pub work_tail: f64,
    /// Largest `|t + U'| / (1 + |t|)` over the gaps checked.
    pub derivative_error: f64,
}

/// The first property a law failed, where, and by how much.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LawDefect {
    /// The traction is not minus the derivative of the potential.
    #[error("t = -U' fails at G = {gap}: t = {traction:e}, -U' = {minus_slope:e}")]
    NotDerivative {
        /// Where.
        gap: f64,
        /// `t(G)`.
        traction: f64,
        /// `−U'(G)` by a dual number.
        minus_slope: f64,
    },
    /// `t(1) ≠ 0`.
    #[error("t(1) = {0:e}, not 0")]
    TractionAtContact(f64),
    /// `U(1) ≠ 1`.
    #[error("U(1) = {0}, not 1")]
    PotentialAtContact(f64),
    /// The traction is not repulsive somewhere below `G = 1`.
    #[error("t({gap}) = {traction:e} is not repulsive (negative) below G = 1")]
    NotRepulsive {
        /// Where.
        gap: f64,
        /// `t(G)`.
        traction: f64,
    },
    /// The contact gap is not a finite gap above 1.
    #[error("contact gap G* = {0} is not finite and above 1")]
    ContactGap(f64),
    /// The contact gap is not where the traction is largest.
    #[error("contact_gap() = {claimed} but the traction's first maximum is at G = {numerical}")]
    ContactGapMismatch {
        /// What the law's `contact_gap` returned.
        claimed: f64,
        /// The numerical first maximum of `t`.
        numerical: f64,
    },
    /// The traction at the contact gap is not attractive.
    #[error("t(G*) = {traction:e} at the contact gap G* = {gap} is not attractive")]
    NotAttractive {
        /// `G*`.
        gap: f64,
        /// `t(G*)`.
        traction: f64,
    },
    /// The work integral does not converge.
    #[error("the work integral diverges: over [G, 2G] it shrinks by a factor {ratio} per doubling at G = {gap:e} (a tail ~ G^-k needs k > 1, a factor below 1)")]
    WorkDiverges {
        /// Start of the last doubling.
        gap: f64,
        /// Contribution of the last doubling over that of the one before.
        ratio: f64,
    },
    /// The work of separation is not one.
    #[error("the work of separation is {work:.12} (tail {tail:e} included), not 1")]
    Work {
        /// `∫₁^∞ t` by quadrature.
        work: f64,
        /// The extrapolated tail included.
        tail: f64,
    },
}

/// Check `law` against every property in the module docs.
///
/// The work integral is taken by 8-point Gauss–Legendre on 64 pieces of
/// each doubling `[2ʲ, 2ʲ⁺¹]` up to `G = 2³⁰`. A tail `~ G⁻ᵏ` contributes
/// to successive doublings in the ratio `r = 2^{1−k}`: the integral
/// converges if the last two contributions shrink (`r < 1`), and its rest
/// beyond `2³⁰` is the geometric series `c r/(1 − r)` of the last
/// contribution `c`.
///
/// # Errors
/// The first [`LawDefect`] found.
pub fn law_is_consistent<L: TractionLaw>(law: &L) -> Result<LawReport, LawDefect> {
    let contact_gap = law.contact_gap();
    if !contact_gap.is_finite() || contact_gap <= 1.0 {
        return Err(LawDefect::ContactGap(contact_gap));
    }
    let mut derivative_error: f64 = 0.0;
    for gap in DERIVATIVE_GAPS.into_iter().chain([contact_gap]) {
        let traction = law.traction(gap);
        let minus_slope = -law.potential(Dual64::from_re(gap).derivative()).eps;
        let error = (traction - minus_slope).abs() / (1.0 + traction.abs());
        if error.is_nan() || error > DERIVATIVE_TOLERANCE {
            return Err(LawDefect::NotDerivative {
                gap,
                traction,
                minus_slope,
            });
        }
        derivative_error = derivative_error.max(error);
    }
    let at_one = law.traction(1.0_f64);
    if at_one.is_nan() || at_one.abs() > AT_CONTACT_TOLERANCE {
        return Err(LawDefect::TractionAtContact(at_one));
    }
    let u_one = law.potential(1.0_f64);
    if u_one.is_nan() || (u_one - 1.0).abs() > AT_CONTACT_TOLERANCE {
        return Err(LawDefect::PotentialAtContact(u_one));
    }
    for gap in REPULSION_GAPS {
        let traction = law.traction(gap);
        if traction.is_nan() || traction >= 0.0 {
            return Err(LawDefect::NotRepulsive { gap, traction });
        }
    }
    let numerical = numerical_contact_gap(law);
    if numerical.is_nan() || (contact_gap - numerical).abs() > CONTACT_GAP_TOLERANCE * contact_gap {
        return Err(LawDefect::ContactGapMismatch {
            claimed: contact_gap,
            numerical,
        });
    }
    let max_traction = law.traction(contact_gap);
    if max_traction.is_nan() || max_traction <= 0.0 {
        return Err(LawDefect::NotAttractive {
            gap: contact_gap,
            traction: max_traction,
        });
    }
    let (work, work_tail) = work_of_separation(law)?;
    if work.is_nan() || (work - 1.0).abs() > WORK_TOLERANCE {
        return Err(LawDefect::Work {
            work,
            tail: work_tail,
        });
    }
    Ok(LawReport {
        name: law.name(),
        contact_gap,
        max_traction,
        intrinsic_range: law.intrinsic_range(),
        work,
        work_tail,
        derivative_error,
    })
}

/// `∫₁^∞ t dG` and the extrapolated tail it includes (see [`law_is_consistent`]).
fn work_of_separation<L: TractionLaw>(law: &L) -> Result<(f64, f64), LawDefect> {
    let doubling = |j: i32| {
        let (from, to) = (2f64.powi(j), 2f64.powi(j + 1));
        let width = (to - from) / PIECES as f64;
        (0..PIECES)
            .map(|i| {
                let mid = from + (i as f64 + 0.5) * width;
                let half = 0.5 * width;
                GAUSS
                    .iter()
                    .map(|&(x, w)| {
                        w * (law.traction(mid - half * x) + law.traction(mid + half * x))
                    })
                    .sum::<f64>()
                    * half
            })
            .sum::<f64>()
    };
    let contributions: Vec<f64> = (0..DOUBLINGS).map(doubling).collect();
    let (last, before) = (
        contributions[contributions.len() - 1],
        contributions[contributions.len() - 2],
    );
    let tail = if last == 0.0 {
        0.0
    } else {
        let ratio = last / before;
        if ratio.is_nan() || ratio.abs() >= 1.0 {
            return Err(LawDefect::WorkDiverges {
                gap: 2f64.powi(DOUBLINGS - 1),
                ratio,
            });
        }
        last * ratio / (1.0 - ratio)
    };
    Ok((contributions.iter().sum::<f64>() + tail, tail))
}
