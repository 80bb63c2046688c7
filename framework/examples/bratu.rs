//! Bratu continuation round its fold.
//!
//! `cargo run --release -p tabor-framework --example bratu [-- --json] [-- --intervals N]`
//! prints the located fold; `--json` prints one JSON object with
//! `fold_lambda`, `steps` and `seconds`.

use std::time::Instant;

use tabor_framework::continuation::StepControl;
use tabor_framework::observe::OnPoint;
use tabor_framework::prelude::*;
use tabor_framework::testing::{Bratu, BRATU_FOLD};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let json = args.iter().any(|a| a == "--json");
    let intervals = args
        .iter()
        .position(|a| a == "--intervals")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(1000);
    let started = Instant::now();
    let mesh = Mesh::uniform(0.0, 1.0, intervals).expect("intervals must be positive");
    let mut problem = BvpProblem::new(Bratu, Scheme::Collocation, mesh).expect("valid problem");
    problem.set("lambda", 0.0).expect("lambda exists");
    let start = match problem.solve(
        &Guess::Function(&|_| vec![0.0, 0.0]),
        &NewtonOptions::default(),
    ) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    };
    let options = ContinuationOptions {
        step: StepControl {
            initial: 0.1,
            max: 2.0,
            ..Default::default()
        },
        ..Default::default()
    };
    let mut observer = OnPoint(|_: &BranchPoint, s: &Solution| {
        let mid = s.mesh.locate(0.5);
        if s.values[mid * s.states] > 10.0 {
            Flow::Stop
        } else {
            Flow::Continue
        }
    });
    let branch = match Palc.run(&problem, &start, "lambda", &options, &mut observer) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    };
    let seconds = started.elapsed().as_secs_f64();
    let fold = branch
        .specials_of(&SpecialKind::Fold)
        .next()
        .map(|f| f.parameter);
    if json {
        println!(
            "{}",
            serde_json::json!({
                "fold_lambda": fold,
                "exact_fold_lambda": BRATU_FOLD,
                "steps": branch.points.len(),
                "intervals": intervals,
                "seconds": seconds,
            })
        );
    } else {
        match fold {
            Some(f) => println!(
                "fold at lambda = {f:.15} (exact {BRATU_FOLD}), {} steps in {seconds:.3} s",
                branch.points.len()
            ),
            None => println!("no fold found in {} steps", branch.points.len()),
        }
    }
}
