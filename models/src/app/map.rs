//! The map job: F_c over a log grid of two parameters, each row (fixed y)
//! a warm-started sweep along x, rows in parallel.
//!
//! A row is swept from its end of smaller λ (a cold pull-off there is the
//! cheaper one) by [`micro::sweep`](crate::micro::sweep): each point warm
//! from its neighbour, with its own two-mesh error estimate and the checks
//! of a pull-off. Which points of a row start cold depends on the row
//! alone, so the map does not depend on the number of threads or their
//! timing. Rows are dealt to the threads most expensive first (a point
//! costs about `1 + √λ`), so that no thread is left with a slow row at the end.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::channel;

use serde::ser::{SerializeStruct, Serializer};
use tabor_framework::prelude::Scheme;

use super::map_axis::{check_axes, point, GridPoint, MapRange};
use super::structure::on_structure;
use super::{AppError, Cancel, Input, StructureChoice};
use crate::micro::{sweep_with, SweepPoint, DEFAULT_SPACING};
use crate::structure::Structure;
use crate::tabor::{Dimensionless, Regime};
use crate::traction::AnyLaw;

/// What to map: the fixed parameters (dimensionless or SI, the structure,
/// the law), and the two axes. Maps run at the default tolerance; a
/// plate's `D̄` is the same at every point.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MapSpec {
    /// The fixed parameters (the axes' parameters are replaced).
    pub base: Input,
    /// The x axis (along a row).
    pub x: MapRange,
    /// The y axis (one row per value).
    pub y: MapRange,
}

/// One point of a map.
#[derive(Clone, Debug)]
pub struct MapPoint {
    /// x value.
    pub x: f64,
    /// y value.
    pub y: f64,
    /// The point (its input, F_c with its estimate, warm or cold).
    pub point: SweepPoint,
    /// The pull-off force in newtons (SI input).
    pub force_n: Option<f64>,
}

/// One row of a map (fixed y), in the order of the x axis; a point that
/// failed is `Err` with the reason, the row going on cold after it.
#[derive(Clone, Debug)]
pub struct MapRow {
    /// Index of the row on the y axis.
    pub index: usize,
    /// Its points.
    pub points: Vec<Result<MapPoint, AppError>>,
}

/// A map row's point as CSV: `<x>,<y>,F_c,F_c_error,lambda,regime,warm`
/// (and `pull_off_force_N` for SI input).
pub struct MapCsvRow<'a> {
    /// The axes (name the first two columns).
    pub spec: &'a MapSpec,
    /// The point.
    pub point: &'a MapPoint,
}

impl serde::Serialize for MapCsvRow<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let (p, pull) = (self.point, &self.point.point.pull_off);
        let mut row = serializer.serialize_struct("MapCsvRow", 8)?;
        row.serialize_field(self.spec.x.axis.column(), &p.x)?;
        row.serialize_field(self.spec.y.axis.column(), &p.y)?;
        row.serialize_field("F_c", &pull.f_c)?;
        row.serialize_field("F_c_error", &pull.f_c_error)?;
        row.serialize_field("lambda", &p.point.lambda)?;
        row.serialize_field("regime", Regime::of(p.point.lambda).label())?;
        row.serialize_field("warm", &u8::from(p.point.warm))?;
        if self.spec.base.si.is_some() {
            row.serialize_field("pull_off_force_N", &p.force_n.unwrap_or(f64::NAN))?;
        }
        row.end()
    }
}

/// The values of both axes and the grid points, `points[row][column]`.
pub(super) struct Grid {
    xs: Vec<f64>,
    ys: Vec<f64>,
    points: Vec<Vec<GridPoint>>,
}

/// What a map computed.
#[derive(Debug)]
pub struct MapOutcome {
    /// The x values.
    pub xs: Vec<f64>,
    /// The y values.
    pub ys: Vec<f64>,
    /// The combined λ at every grid point, `lambda[row][column]` (known
    /// without a solve: the regime boundaries of the whole grid).
    pub lambda: Vec<Vec<f64>>,
    /// The finished rows in the order of the y axis (with gaps where a
    /// cancelled map did not reach a row).
    pub rows: Vec<MapRow>,
    /// Whether the map was cancelled before every row was done.
    pub cancelled: bool,
}

impl MapOutcome {
    /// The points that failed, row by row: `(x, y, error)`.
    pub fn failures(&self) -> impl Iterator<Item = (f64, f64, &AppError)> + '_ {
        self.rows.iter().flat_map(move |row| {
            row.points.iter().enumerate().filter_map(move |(c, p)| {
                p.as_ref()
                    .err()
                    .map(|e| (self.xs[c], self.ys[row.index], e))
            })
        })
    }
}

impl MapSpec {
    /// Check the axes and every grid point (before any solve).
    ///
    /// # Errors
    /// As `MapSpec::grid`.
    pub fn check(&self) -> Result<(), AppError> {
        self.grid().map(drop)
    }

    /// The grid points, `grid[row][column]`.
    ///
    /// # Errors
    /// [`AppError`] for axes that do not fit the input, a bad range, or a
    /// grid point out of range (named after the axis parameter).
    pub(super) fn grid(&self) -> Result<Grid, AppError> {
        check_axes(&self.base, self.x.axis, self.y.axis)?;
        let xs = self.x.values("x")?;
        let ys = self.y.values("y")?;
        let points = ys
            .iter()
            .map(|&y| {
                xs.iter()
                    .map(|&x| point(&self.base, (self.x.axis, x), (self.y.axis, y)))
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Grid { xs, ys, points })
    }
}

/// Map `spec` on `jobs` threads. `progress` is called (from the worker
/// threads) after each point. Once `cancel` is raised, every thread stops
/// after its current point; the finished rows are returned.
///
/// # Errors
/// [`AppError`] for bad input (before any solve); failures of points are
/// in their rows.
pub fn map(
    spec: &MapSpec,
    jobs: usize,
    cancel: &Cancel,
    progress: &(dyn Fn() + Sync),
) -> Result<MapOutcome, AppError> {
    on_structure!(spec.base.structure, |s| map_on(
        spec, &s, jobs, cancel, progress
    ))
}

/// [`map`] on `structure`, the one `spec` names: the points' λ are its
/// combined λ ([`StructureChoice::lambda`]).
fn map_on<S: Structure>(
    spec: &MapSpec,
    structure: &S,
    jobs: usize,
    cancel: &Cancel,
    progress: &(dyn Fn() + Sync),
) -> Result<MapOutcome, AppError> {
    let choice: StructureChoice = spec.base.structure;
    let Grid {
        xs,
        ys,
        points: grid,
    } = spec.grid()?;
    let law = spec.base.law.build()?;
    let lambda: Vec<Vec<f64>> = grid
        .iter()
        .map(|row| row.iter().map(|g| choice.lambda(&g.input)).collect())
        .collect();
    let cost = |r: &Vec<f64>| r.iter().map(|l| 1.0 + l.sqrt()).sum::<f64>();
    let mut order: Vec<usize> = (0..grid.len()).collect();
    order.sort_by(|&a, &b| cost(&lambda[b]).total_cmp(&cost(&lambda[a])));
    let next = AtomicUsize::new(0);
    let (tx, rx) = channel::<MapRow>();
    let mut rows: Vec<MapRow> = Vec::with_capacity(grid.len());
    std::thread::scope(|scope| {
        for _ in 0..jobs.clamp(1, grid.len()) {
            let tx = tx.clone();
            let (next, order, grid, xs, ys, law) = (&next, &order, &grid, &xs, &ys, &law);
            scope.spawn(move || {
                while !cancel.is_cancelled() {
                    let Some(&index) = order.get(next.fetch_add(1, Ordering::SeqCst)) else {
                        break;
                    };
                    let row = map_row(
                        (law, structure),
                        (index, &grid[index]),
                        (xs, ys[index]),
                        cancel,
                        progress,
                    );
                    if let Some(row) = row {
                        if tx.send(row).is_err() {
                            break;
                        }
                    }
                }
            });
        }
        drop(tx);
        rows.extend(rx);
    });
    rows.sort_by_key(|r| r.index);
    for p in rows.iter_mut().flat_map(|r| r.points.iter_mut()).flatten() {
        p.point.lambda = choice.lambda(&p.point.input);
    }
    let cancelled = rows.len() < grid.len();
    Ok(MapOutcome {
        xs,
        ys,
        lambda,
        rows,
        cancelled,
    })
}

/// One row on `structure`, swept from its end of smaller λ; `None` if
/// cancelled before it was finished.
fn map_row<S: Structure>(
    (law, structure): (&AnyLaw, &S),
    (index, inputs): (usize, &[GridPoint]),
    (xs, y): (&[f64], f64),
    cancel: &Cancel,
    progress: &(dyn Fn() + Sync),
) -> Option<MapRow> {
    let n = inputs.len();
    let reversed = inputs[n - 1].input.lambda() < inputs[0].input.lambda();
    let at = |k: usize| if reversed { n - 1 - k } else { k };
    let ordered: Vec<Dimensionless> = (0..n).map(|k| inputs[at(k)].input).collect();
    let mut points: Vec<Option<Result<MapPoint, AppError>>> = vec![None; n];
    let mut start = 0;
    while start < n {
        let mut k = start;
        let result = sweep_with(
            law,
            structure,
            &ordered[start..],
            DEFAULT_SPACING,
            Scheme::Collocation,
            |p| {
                let j = at(k);
                let force_n = inputs[j].force_unit.map(|unit| p.pull_off.f_c * unit);
                points[j] = Some(Ok(MapPoint {
                    x: xs[j],
                    y,
                    point: p.clone(),
                    force_n,
                }));
                k += 1;
                progress();
                !cancel.is_cancelled()
            },
        );
        if cancel.is_cancelled() && k < n {
            return None;
        }
        match result {
            // A failed point is recorded, and the row goes on cold after it.
            Err(e) => {
                points[at(k)] = Some(Err(AppError::from(e)));
                progress();
                start = k + 1;
            }
            Ok(_) => start = n,
        }
    }
    Some(MapRow {
        index,
        points: points
            .into_iter()
            .map(|p| p.unwrap_or_else(|| Err(AppError::Solver("not computed".into()))))
            .collect(),
    })
}
