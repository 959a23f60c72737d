//! The dynamic stiffness's solution: Gaussian elimination with partial pivoting, once per
//! right-hand side ([`solve`]) or factored once for several ([`Factored`]: the inputs of each
//! delay group, a response and its slope); Cramer's rule for a 2 × 2 system.

use nalgebra::Complex;

/// Solves A z = b for a small complex system by Gaussian elimination with partial pivoting
/// (A is the dynamic stiffness: never singular at a damped model's real frequencies; an exactly
/// singular pivot, an undamped resonance hit exactly, gives non-finite values).
pub fn solve<const D: usize>(a: [[Complex<f64>; D]; D], b: [Complex<f64>; D]) -> [Complex<f64>; D] {
    Factored::new(a).solve(b)
}

/// Cramer's rule for a 2 × 2 system, one reciprocal of the determinant (the quarter car's every
/// frequency).
fn cramer<const D: usize>(a: &[[Complex<f64>; D]; D], b: &[Complex<f64>; D]) -> [Complex<f64>; D] {
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    let inv = det.conj() * (1.0 / det.norm_sqr());
    let mut z = [Complex::new(0.0, 0.0); D];
    z[0] = (b[0] * a[1][1] - b[1] * a[0][1]) * inv;
    z[1] = (a[0][0] * b[1] - a[1][0] * b[0]) * inv;
    z
}

/// A dynamic stiffness factored once for several right-hand sides (the inputs of each delay
/// group, a response and its slope): Gaussian elimination with partial pivoting, the
/// multipliers kept and applied to each right-hand side in their order; the back-substitution
/// multiplies by the pivots' reciprocals.
pub(super) struct Factored<const D: usize> {
    /// The eliminated matrix: U on and above the diagonal, the multipliers below.
    lu: [[Complex<f64>; D]; D],
    /// The row swapped into each column's place.
    pivot: [usize; D],
    /// The pivots' reciprocals.
    inverse: [Complex<f64>; D],
    /// The matrix itself (a 2 × 2 system is solved by Cramer's rule, as [`solve`] does).
    a: [[Complex<f64>; D]; D],
}

impl<const D: usize> Factored<D> {
    pub(super) fn new(a: [[Complex<f64>; D]; D]) -> Self {
        let mut lu = a;
        let mut pivot = [0; D];
        let mut inverse = [Complex::new(0.0, 0.0); D];
        if D != 2 {
            for col in 0..D {
                let mut p = col;
                for row in col + 1..D {
                    if lu[row][col].norm_sqr() > lu[p][col].norm_sqr() {
                        p = row;
                    }
                }
                // The rows' unreduced parts only: the multipliers of earlier columns stay
                // where they were made, as `Factored::solve` applies them in their order.
                for k in col..D {
                    let v = lu[col][k];
                    lu[col][k] = lu[p][k];
                    lu[p][k] = v;
                }
                pivot[col] = p;
                let inv = lu[col][col].inv();
                inverse[col] = inv;
                for row in col + 1..D {
                    let f = lu[row][col] * inv;
                    lu[row][col] = f;
                    if f.re == 0.0 && f.im == 0.0 {
                        continue;
                    }
                    for k in col + 1..D {
                        let v = lu[col][k];
                        lu[row][k] -= f * v;
                    }
                }
            }
        }
        Factored { lu, pivot, inverse, a }
    }

    pub(super) fn solve(&self, mut b: [Complex<f64>; D]) -> [Complex<f64>; D] {
        if D == 2 {
            return cramer(&self.a, &b);
        }
        for col in 0..D {
            b.swap(col, self.pivot[col]);
            for row in col + 1..D {
                let f = self.lu[row][col];
                if f.re == 0.0 && f.im == 0.0 {
                    continue;
                }
                let v = b[col];
                b[row] -= f * v;
            }
        }
        let mut z = [Complex::new(0.0, 0.0); D];
        for row in (0..D).rev() {
            let mut sum = b[row];
            for k in row + 1..D {
                sum -= self.lu[row][k] * z[k];
            }
            z[row] = sum * self.inverse[row];
        }
        z
    }
}

/// A complex D × D matrix.
pub(super) type Matrix<const D: usize> = [[Complex<f64>; D]; D];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_solver_agrees_with_an_lu_decomposition() {
        // A 4 × 4 complex system with a zero on the diagonal (pivoting needed) against
        // nalgebra's LU.
        let a = [
            [Complex::new(0.0, 0.0), Complex::new(2.0, 1.0), Complex::new(-1.0, 0.5), Complex::new(0.3, 0.0)],
            [Complex::new(4.0, -1.0), Complex::new(1.0, 0.0), Complex::new(0.0, 2.0), Complex::new(-2.0, 0.0)],
            [Complex::new(1.0, 1.0), Complex::new(-3.0, 0.0), Complex::new(5.0, 0.0), Complex::new(0.0, -1.0)],
            [Complex::new(0.5, 0.0), Complex::new(0.0, 0.0), Complex::new(1.0, -2.0), Complex::new(3.0, 3.0)],
        ];
        let b = [Complex::new(1.0, 0.0), Complex::new(0.0, 1.0), Complex::new(-2.0, 0.0), Complex::new(0.5, 0.5)];
        let z = solve(a, b);
        let m = nalgebra::Matrix4::from_fn(|i, j| a[i][j]);
        let want = m.lu().solve(&nalgebra::Vector4::from_column_slice(&b)).expect("regular");
        for i in 0..4 {
            assert!((z[i] - want[i]).norm() < 1e-13 * want.norm(), "{i}: {} vs {}", z[i], want[i]);
        }
    }

    #[test]
    fn a_factored_stiffness_solves_as_the_elimination_does() {
        // Pivoting at every column (the zero on the diagonal, rows swapped later): each
        // right-hand side of one factorisation against nalgebra's LU (a first version that
        // swapped the stored multipliers with the rows failed this).
        let a = [
            [Complex::new(0.0, 0.0), Complex::new(2.0, 1.0), Complex::new(-1.0, 0.5), Complex::new(0.3, 0.0)],
            [Complex::new(1.0, -1.0), Complex::new(1.0, 0.0), Complex::new(0.0, 2.0), Complex::new(-2.0, 0.0)],
            [Complex::new(1.0, 1.0), Complex::new(-3.0, 0.0), Complex::new(0.1, 0.0), Complex::new(0.0, -1.0)],
            [Complex::new(4.5, 0.0), Complex::new(0.0, 7.0), Complex::new(1.0, -2.0), Complex::new(3.0, 3.0)],
        ];
        let f = Factored::new(a);
        for b in [
            [Complex::new(1.0, 0.0), Complex::new(0.0, 1.0), Complex::new(-2.0, 0.0), Complex::new(0.5, 0.5)],
            [Complex::new(0.0, 0.0), Complex::new(3.0, -1.0), Complex::new(0.0, 0.0), Complex::new(-1.0, 0.0)],
        ] {
            let (z, m) = (f.solve(b), nalgebra::Matrix4::from_fn(|i, j| a[i][j]));
            let want = m.lu().solve(&nalgebra::Vector4::from_column_slice(&b)).expect("regular");
            for i in 0..4 {
                assert!((z[i] - want[i]).norm() < 1e-13 * want.norm(), "{i}: {} vs {}", z[i], want[i]);
            }
        }
        assert!(f.pivot.iter().enumerate().filter(|(i, p)| *i != **p).count() >= 2, "{:?}", f.pivot);
    }
}
