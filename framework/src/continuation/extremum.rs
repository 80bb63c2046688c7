//! Location of an output extremum inside a step whose ends bracket it.

use super::arclength::{tangent, Arclength};
use super::branch::{Location, SpecialKind, SpecialPoint};
use super::run::Run;
use crate::linalg::LinearSolver;
use crate::model::Model;
use crate::newton;
use crate::problem::Discretised;

/// One end of a step across which an output's slope changes sign.
pub(super) struct Bracket {
    /// The unknowns there.
    pub u: Vec<f64>,
    /// The unit tangent there.
    pub tau: Vec<f64>,
    /// The output's slope along the tangent.
    pub slope: f64,
}

/// Halvings of a bracketing step when the extended Newton fails from both ends.
const EXTREMUM_HALVINGS: usize = 4;

impl<M: Model + Clone> Run<'_, M> {
    /// Locate the extremum of output `j` inside the step between `ends` (of
    /// arclength `ds`): by Newton on the extended system from the end with
    /// the smaller slope, then from the other; if both fail (a sharp peak
    /// far from both ends), the step is halved by a corrector solve at its
    /// middle and the half that keeps the sign change is tried again.
    pub(super) fn extremum_in(
        &self,
        system: &Discretised<'_, M>,
        solver: &mut LinearSolver,
        (name, j): (&str, usize),
        index: usize,
        ends: [Bracket; 2],
        ds: f64,
    ) -> SpecialPoint {
        let [mut a, mut b] = ends;
        let mut h = ds;
        let mut special = None;
        for _ in 0..=EXTREMUM_HALVINGS {
            let (first, second) = if a.slope.abs() <= b.slope.abs() {
                (&a, &b)
            } else {
                (&b, &a)
            };
            for end in [first, second] {
                let found = self.locate_extremum(name, index, &end.u, &end.tau);
                if matches!(found.location, Location::Converged { .. }) {
                    return found;
                }
                special = Some(found);
            }
            h *= 0.5;
            let direction: Vec<f64> = a
                .tau
                .iter()
                .zip(&self.weights)
                .map(|(t, w)| t * w)
                .collect();
            let corrector = Arclength {
                inner: system,
                anchor: &a.u,
                direction: &direction,
                ds: h,
            };
            let predicted: Vec<f64> = a.u.iter().zip(&a.tau).map(|(x, t)| x + h * t).collect();
            let Ok(report) = newton::solve(&corrector, predicted, &self.options.newton, solver)
            else {
                break;
            };
            let u_mid = report.last_iterate;
            let Ok(tau_mid) = tangent(system, &u_mid, &direction, &self.weights, solver) else {
                break;
            };
            let slope = self.output_slopes(&u_mid, &tau_mid)[j];
            let mid = Bracket {
                u: u_mid,
                tau: tau_mid,
                slope,
            };
            if slope.signum() == a.slope.signum() {
                a = mid;
            } else {
                b = mid;
            }
        }
        special.unwrap_or_else(|| {
            self.special(
                SpecialKind::OutputExtremum {
                    output: name.to_string(),
                },
                index,
                &a.u,
                Err("no location attempted".into()),
            )
        })
    }
}
