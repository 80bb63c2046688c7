use tabor_framework::continuation::MeshAdaptation;
use tabor_framework::prelude::*;
use tabor_framework::testing::{BallBratu, Bratu};

fn run<M: Model + Clone>(model: M, mesh: Mesh, umax: f64, out: &str) {
    let mut problem = BvpProblem::new(model, Scheme::Collocation, mesh).unwrap();
    problem.set("lambda", 0.0).unwrap();
    let start = problem
        .solve(
            &Guess::Function(&|_| vec![0.0, 0.0]),
            &NewtonOptions::default(),
        )
        .unwrap();
    let options = ContinuationOptions {
        step: StepControl {
            initial: 0.1,
            max: 1.0,
            ..Default::default()
        },
        max_steps: 5000,
        bounds: Bounds {
            outputs: vec![(out.into(), -1.0, umax)],
            ..Default::default()
        },
        mesh: MeshAdaptation::off(),
        ..Default::default()
    };
    let b = Palc
        .run(&problem, &start, "lambda", &options, &mut ())
        .unwrap();
    eprintln!(
        "{} nodes: {} steps, folds {:?}",
        problem.mesh.nodes().len(),
        b.points.len(),
        b.specials.iter().map(|s| s.parameter).collect::<Vec<_>>()
    );
}

#[test]
fn norm_steps() {
    run(
        BallBratu,
        Mesh::uniform(0.0, 1.0, 400).unwrap(),
        10.0,
        "u_centre",
    );
    run(
        BallBratu,
        Mesh::graded(0.0, 1.0, 400, 0.0, 0.01).unwrap(),
        10.0,
        "u_centre",
    );
    run(
        Bratu,
        Mesh::uniform(0.0, 1.0, 200).unwrap(),
        20.0,
        "slope_a",
    );
    run(
        Bratu,
        Mesh::graded(0.0, 1.0, 200, 0.0, 0.01).unwrap(),
        20.0,
        "slope_a",
    );
}
