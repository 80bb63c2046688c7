//! Checks the linearised uncertainty of `tabor infer` by sampling: for
//! three cases, the inputs are drawn 1000 times from independent normal
//! distributions with their σ, each sample inverted (warm-started from the
//! nominal root), and the sample standard deviation of γ compared with the
//! propagated `gamma_sigma`. Prints one line per case with the ratio.
//!
//! `cargo run --release -p tabor-validation --example infer_sampling [SAMPLES]`

use tabor_models::app::infer::{solve, Field, Forward, Guess, Target, Unknown};
use tabor_models::app::{infer, InferSpec, INFER_TOLERANCE};
use tabor_models::tabor::SiInput;
use tabor_models::traction::LawSpec;

/// A xorshift64* generator with Box–Muller normals (no dependency).
struct Normal(u64);

impl Normal {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    fn sample(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}

/// The three cases: a Yu et al. group-1-like sheet (λ ≈ 0.23), the
/// graphene example (λ = 10), a group-5-like sheet under a large tip (λ ≈ 4).
fn cases() -> Vec<(&'static str, InferSpec)> {
    let zero = SiInput {
        et: 0.0,
        gamma: 0.0,
        rs: 0.0,
        rf: 0.0,
        z0: 0.0,
        t_pre: 0.0,
        p: 0.0,
        nu: 0.0,
    };
    let spec = |force: (f64, f64), known: SiInput, sigma: SiInput| InferSpec {
        force: force.0,
        force_sigma: force.1,
        known,
        sigma,
        unknown: Unknown::Gamma,
        law: LawSpec::default(),
        tolerance: INFER_TOLERANCE,
        bending_stiffness: None,
    };
    let yu1 = SiInput {
        et: 680.0,
        gamma: 1.0,
        rs: 37.8e-9,
        rf: 1769e-9,
        z0: 1e-9,
        t_pre: 3.66,
        p: 0.0,
        nu: 0.165,
    };
    let graphene = SiInput {
        et: 340.0,
        rs: 400e-9,
        rf: 2e-6,
        t_pre: 0.0,
        ..yu1
    };
    let yu5 = SiInput {
        et: 1360.0,
        rs: 928e-9,
        rf: 1800e-9,
        t_pre: 5.0,
        ..yu1
    };
    vec![
        (
            "Yu group 1 (2L, R_s = 37.8 nm)",
            spec(
                (9.8e-9, 0.3e-9),
                yu1,
                SiInput {
                    et: 34.0,
                    rs: 2e-9,
                    t_pre: 0.5,
                    ..zero
                },
            ),
        ),
        (
            "graphene example (lambda_E = 10)",
            spec(
                (279.6e-9, 8e-9),
                graphene,
                SiInput {
                    et: 20.0,
                    z0: 0.05e-9,
                    ..zero
                },
            ),
        ),
        (
            "Yu group 5 (4L, R_s = 928 nm)",
            spec(
                (140e-9, 4e-9),
                yu5,
                SiInput {
                    rs: 46e-9,
                    t_pre: 1.0,
                    z0: 0.05e-9,
                    ..zero
                },
            ),
        ),
    ]
}

fn main() {
    let samples: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let mut normal = Normal(0x9E37_79B9_7F4A_7C15);
    for (name, spec) in cases() {
        let started = std::time::Instant::now();
        let report = infer(&spec).expect("nominal inversion");
        let mut forward = Forward::new(&spec.law, spec.tolerance).unwrap();
        let guess = Guess {
            x: report.value.ln(),
            slope: 1.0,
        };
        let mut values = Vec::with_capacity(samples);
        let mut failed = 0;
        for _ in 0..samples {
            let mut known = spec.known;
            for f in Field::ALL {
                let s = f.get(&spec.sigma);
                if s > 0.0 && f != Field::Gamma {
                    known = f.with(&known, f.get(&known) + s * normal.sample());
                }
            }
            let force = spec.force + spec.force_sigma * normal.sample();
            let target = Target {
                unknown: Unknown::Gamma,
                known: &known,
                force,
            };
            match solve(&mut forward, &target, Some(guess), spec.tolerance) {
                Ok(s) => values.push(s.value),
                Err(_) => failed += 1,
            }
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let sd = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        println!(
            "{name}: gamma = {:.6} J/m2, linearised sigma = {:.4e}, sampled sd = {:.4e} \
             (ratio {:.3}; sample mean {:.6}; {} samples, {failed} failed, {} pull-offs, {:.1} s)",
            report.value,
            report.value_sigma,
            sd,
            sd / report.value_sigma,
            mean,
            values.len(),
            forward.evaluations,
            started.elapsed().as_secs_f64()
        );
    }
}
