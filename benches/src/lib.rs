//! Shared pieces of the benchmarks: the floor they are measured against.
#![warn(missing_docs)]

/// Solve a block-tridiagonal system `A_i x_{i−1} + B_i x_i + C_i x_{i+1} = d_i`
/// with `m × m` blocks by the block Thomas algorithm without pivoting: the
/// cheapest direct solve of a 1-D stencil of that size, used as the floor
/// for one Newton step. Blocks are row-major; `a[0]` and `c[n−1]` are unused.
pub fn block_thomas(m: usize, a: &[f64], b: &mut [f64], c: &mut [f64], d: &mut [f64]) {
    let n = d.len() / m;
    let mm = m * m;
    let mut work = vec![0.0; mm];
    let mut rhs = vec![0.0; m];
    for i in 0..n {
        if i > 0 {
            // B_i -= A_i C'_{i-1};  d_i -= A_i d'_{i-1}
            for r in 0..m {
                for k in 0..m {
                    let aik = a[i * mm + r * m + k];
                    for col in 0..m {
                        b[i * mm + r * m + col] -= aik * c[(i - 1) * mm + k * m + col];
                    }
                    d[i * m + r] -= aik * d[(i - 1) * m + k];
                }
            }
        }
        // Solve B_i [C'_i d'_i] = [C_i d_i] by Gauss–Jordan without pivoting.
        work.copy_from_slice(&b[i * mm..(i + 1) * mm]);
        rhs.copy_from_slice(&d[i * m..(i + 1) * m]);
        let cb = &mut c[i * mm..(i + 1) * mm];
        for p in 0..m {
            let inv = 1.0 / work[p * m + p];
            for col in 0..m {
                work[p * m + col] *= inv;
                cb[p * m + col] *= inv;
            }
            rhs[p] *= inv;
            for r in 0..m {
                if r != p {
                    let f = work[r * m + p];
                    for col in 0..m {
                        work[r * m + col] -= f * work[p * m + col];
                        cb[r * m + col] -= f * cb[p * m + col];
                    }
                    rhs[r] -= f * rhs[p];
                }
            }
        }
        d[i * m..(i + 1) * m].copy_from_slice(&rhs);
    }
    for i in (0..n.saturating_sub(1)).rev() {
        for r in 0..m {
            let mut s = 0.0;
            for k in 0..m {
                s += c[i * mm + r * m + k] * d[(i + 1) * m + k];
            }
            d[i * m + r] -= s;
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn solves_a_diagonally_dominant_system() {
        let (m, n) = (2, 5);
        let a = vec![0.5; n * m * m];
        let mut b: Vec<f64> = (0..n).flat_map(|_| [4.0, 1.0, 1.0, 4.0]).collect();
        let mut c = vec![0.5; n * m * m];
        let x_true: Vec<f64> = (0..n * m).map(|i| i as f64 + 1.0).collect();
        let mut d = vec![0.0; n * m];
        for i in 0..n {
            for r in 0..m {
                let mut s = 0.0;
                for k in 0..m {
                    s += b[i * 4 + r * m + k] * x_true[i * m + k];
                    if i > 0 {
                        s += a[i * 4 + r * m + k] * x_true[(i - 1) * m + k];
                    }
                    if i + 1 < n {
                        s += c[i * 4 + r * m + k] * x_true[(i + 1) * m + k];
                    }
                }
                d[i * m + r] = s;
            }
        }
        super::block_thomas(m, &a, &mut b, &mut c, &mut d);
        for (x, t) in d.iter().zip(&x_true) {
            assert!((x - t).abs() < 1e-10, "{x} vs {t}");
        }
    }
}
