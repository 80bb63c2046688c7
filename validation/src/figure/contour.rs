//! Level lines of a field on a rectangular grid by marching squares, as
//! segments in grid coordinates (column, row); cells with a missing
//! (non-finite) corner give none.

/// A segment of a level line, from one cell edge to another, in grid
/// coordinates (fractional column, fractional row).
pub type Segment = ((f64, f64), (f64, f64));

/// The segments of the level `level` of `field[row][column]`.
pub fn level_segments(field: &[Vec<f64>], level: f64) -> Vec<Segment> {
    let mut out = Vec::new();
    for r in 0..field.len().saturating_sub(1) {
        for c in 0..field[r].len().saturating_sub(1) {
            // Corners counter-clockwise from (c, r).
            let corners = [
                ((c as f64, r as f64), field[r][c]),
                ((c as f64 + 1.0, r as f64), field[r][c + 1]),
                ((c as f64 + 1.0, r as f64 + 1.0), field[r + 1][c + 1]),
                ((c as f64, r as f64 + 1.0), field[r + 1][c]),
            ];
            if corners.iter().any(|(_, v)| !v.is_finite()) {
                continue;
            }
            // Where the level crosses each of the four edges.
            let crossings: Vec<(f64, f64)> = (0..4)
                .filter_map(|e| {
                    let ((p, a), (q, b)) = (corners[e], corners[(e + 1) % 4]);
                    let crosses = (a < level) != (b < level);
                    crosses.then(|| {
                        let t = (level - a) / (b - a);
                        (p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1))
                    })
                })
                .collect();
            match crossings.len() {
                2 => out.push((crossings[0], crossings[1])),
                // A saddle: pair the crossings by the centre's side.
                4 => {
                    let centre = corners.iter().map(|(_, v)| v).sum::<f64>() / 4.0;
                    let first_below = corners[0].1 < level;
                    if (centre < level) == first_below {
                        out.push((crossings[0], crossings[1]));
                        out.push((crossings[2], crossings[3]));
                    } else {
                        out.push((crossings[1], crossings[2]));
                        out.push((crossings[3], crossings[0]));
                    }
                }
                _ => {}
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The level lines of the plane `f = column + row` are the lines
    /// `column + row = level`.
    #[test]
    fn a_plane_has_straight_level_lines() {
        let field: Vec<Vec<f64>> = (0..5)
            .map(|r| (0..6).map(|c| (c + r) as f64).collect())
            .collect();
        let segments = level_segments(&field, 3.5);
        assert!(!segments.is_empty());
        for (a, b) in segments {
            assert!((a.0 + a.1 - 3.5).abs() < 1e-12 && (b.0 + b.1 - 3.5).abs() < 1e-12);
        }
    }

    #[test]
    fn missing_values_give_no_segments() {
        let field = vec![vec![0.0, f64::NAN], vec![1.0, 2.0]];
        assert!(level_segments(&field, 0.5).is_empty());
    }
}
