//! The continuous algebraic Riccati equation with a cross term, for the LQR:
//!
//! ```text
//! minimise ∫ (xᵀQx + 2xᵀNu + uᵀRu) dt  subject to  ẋ = Ax + Bu
//! AᵀP + PA − (PB + N) R⁻¹ (BᵀP + Nᵀ) + Q = 0,     u = −Kx,  K = R⁻¹(BᵀP + Nᵀ)
//! ```
//!
//! How it is solved: the cross term is folded in (Ã = A − BR⁻¹Nᵀ, Q̃ = Q − NR⁻¹Nᵀ, the usual
//! change of control), then the stable invariant subspace of the Hamiltonian
//! H = [[Ã, −BR⁻¹Bᵀ], [−Q̃, −Ãᵀ]] is found by the matrix sign function (Newton's iteration
//! Z ← (Z/c + c·Z⁻¹)/2 with determinant scaling c = |det Z|^(1/2n); Roberts 1971, Byers 1987):
//! the stabilising P solves [W₁₂; W₂₂ + I] P = −[W₁₁ + I; W₂₁] for W = sign(H) (least squares).
//! Newton–Kleinman steps (Kleinman 1968: a Lyapunov equation each, solved as its Kronecker
//! form) then polish P while its residual falls. The result carries the relative residual, and the closed
//! loop A − BK is checked to be stable; a Hamiltonian with eigenvalues on the imaginary axis
//! (an undamped mode the cost cannot see) has no stabilising solution and is reported as such.

use nalgebra::DMatrix;

/// A solution of the Riccati equation.
#[derive(Debug, Clone, PartialEq)]
pub struct CareSolution {
    /// The stabilising solution P (symmetric, positive semi-definite).
    pub p: DMatrix<f64>,
    /// The optimal gain K = R⁻¹(BᵀP + Nᵀ) (u = −Kx).
    pub k: DMatrix<f64>,
    /// ‖AᵀP + PA − (PB + N)R⁻¹(BᵀP + Nᵀ) + Q‖ / max(‖Q‖, ‖AᵀP‖) (Frobenius norms).
    pub relative_residual: f64,
    /// The largest real part of the closed loop's eigenvalues (negative: stable), 1/s.
    pub closed_loop_abscissa: f64,
}

/// Most sign-function iterations (it converges quadratically: some 10–20 in practice).
const MAX_SIGN_ITERATIONS: usize = 100;

/// Why there is no solution.
#[derive(Debug, Clone, PartialEq)]
pub struct CareFailure(pub String);

/// The sign function of a matrix with no eigenvalue on the imaginary axis.
fn matrix_sign(h: &DMatrix<f64>) -> Result<DMatrix<f64>, CareFailure> {
    let n = h.nrows();
    let mut z = h.clone();
    for _ in 0..MAX_SIGN_ITERATIONS {
        let lu = z.clone().lu();
        let det = lu.determinant();
        let inv = lu.try_inverse().ok_or_else(|| {
            CareFailure("the Hamiltonian has an eigenvalue on the imaginary axis (singular iterate)".into())
        })?;
        let c = if det.is_finite() && det != 0.0 { det.abs().powf(1.0 / n as f64) } else { 1.0 };
        let next = (&z / c + &inv * c) * 0.5;
        let change = (&next - &z).norm();
        let size = next.norm();
        z = next;
        if !change.is_finite() {
            break;
        }
        if change <= 1e-13 * size {
            return Ok(z);
        }
    }
    Err(CareFailure(
        "the matrix sign iteration did not converge: the Hamiltonian has eigenvalues on or near the imaginary axis"
            .into(),
    ))
}

/// Solves AᵀX + XA + C = 0 (the Lyapunov equation) through its Kronecker form
/// (I ⊗ Aᵀ + Aᵀ ⊗ I) vec X = −vec C.
pub fn lyapunov(a: &DMatrix<f64>, c: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let at = a.transpose();
    let id = DMatrix::<f64>::identity(n, n);
    let big = id.kronecker(&at) + at.kronecker(&id);
    let rhs = -DMatrix::from_column_slice(n * n, 1, c.as_slice());
    let x = big.lu().solve(&rhs)?;
    let x = DMatrix::from_column_slice(n, n, x.as_slice());
    Some((&x + x.transpose()) * 0.5)
}

/// The largest real part of the eigenvalues of `a`.
pub fn spectral_abscissa(a: &DMatrix<f64>) -> f64 {
    a.complex_eigenvalues().iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max)
}

/// Most Newton–Kleinman steps after the sign function.
const KLEINMAN_STEPS: usize = 30;

/// The Riccati equation's relative residual at P.
fn residual(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r_inv: &DMatrix<f64>,
    n_cross: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> f64 {
    let pb_n = p * b + n_cross;
    let res = a.transpose() * p + p * a - &pb_n * r_inv * pb_n.transpose() + q;
    let scale = q.norm().max((a.transpose() * p).norm()).max(f64::MIN_POSITIVE);
    res.norm() / scale
}

/// Solves the Riccati equation for (A, B, Q, R, N); `R` must be positive definite.
pub fn solve(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    n_cross: &DMatrix<f64>,
) -> Result<CareSolution, CareFailure> {
    let n = a.nrows();
    let r_inv = r.clone().try_inverse().ok_or_else(|| CareFailure("R is singular".into()))?;
    let a_t = a - b * &r_inv * n_cross.transpose();
    let q_t = q - n_cross * &r_inv * n_cross.transpose();
    let g = b * &r_inv * b.transpose();
    let mut h = DMatrix::<f64>::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(&a_t);
    h.view_mut((0, n), (n, n)).copy_from(&(-&g));
    h.view_mut((n, 0), (n, n)).copy_from(&(-&q_t));
    h.view_mut((n, n), (n, n)).copy_from(&(-a_t.transpose()));
    let w = matrix_sign(&h)?;
    let id = DMatrix::<f64>::identity(n, n);
    let mut lhs = DMatrix::<f64>::zeros(2 * n, n);
    lhs.view_mut((0, 0), (n, n)).copy_from(&w.view((0, n), (n, n)));
    lhs.view_mut((n, 0), (n, n)).copy_from(&(w.view((n, n), (n, n)) + &id));
    let mut rhs = DMatrix::<f64>::zeros(2 * n, n);
    rhs.view_mut((0, 0), (n, n)).copy_from(&(w.view((0, 0), (n, n)) + &id));
    rhs.view_mut((n, 0), (n, n)).copy_from(&w.view((n, 0), (n, n)));
    let p = lhs.svd(true, true).solve(&(-rhs), 1e-14).map_err(|e| CareFailure(e.to_string()))?;
    let mut p = (&p + p.transpose()) * 0.5;
    // Newton–Kleinman: K = R⁻¹BᵀP, (Ã − BK)ᵀP' + P'(Ã − BK) + Q̃ + KᵀRK = 0, while the
    // residual falls (quadratically near the solution; slower where the Hamiltonian is badly
    // conditioned, as for a force that costs nothing).
    let mut res = residual(a, b, q, &r_inv, n_cross, &p);
    for _ in 0..KLEINMAN_STEPS {
        let k = &r_inv * b.transpose() * &p;
        let a_cl = &a_t - b * &k;
        if spectral_abscissa(&a_cl) >= 0.0 {
            break;
        }
        let Some(next) = lyapunov(&a_cl, &(&q_t + k.transpose() * r * &k)).filter(|x| x.iter().all(|v| v.is_finite()))
        else {
            break;
        };
        let next_res = residual(a, b, q, &r_inv, n_cross, &next);
        if next_res.is_nan() || next_res >= res {
            break;
        }
        (p, res) = (next, next_res);
        if res < 1e-15 {
            break;
        }
    }
    let k = &r_inv * (b.transpose() * &p + n_cross.transpose());
    let closed_loop_abscissa = spectral_abscissa(&(a - b * &k));
    if closed_loop_abscissa.is_nan() || closed_loop_abscissa >= 0.0 {
        return Err(CareFailure(format!(
            "the closed loop is not stable (largest real part of its eigenvalues {closed_loop_abscissa:e} 1/s)"
        )));
    }
    Ok(CareSolution { p, k, relative_residual: res, closed_loop_abscissa })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_double_integrator_by_hand() {
        // ẍ = u, Q = I, R = 1: P = [[√3, 1], [1, √3]], K = [1, √3] (solved by hand: the
        // Riccati equation's three scalar equations 1 − p12² = 0, p11 − p12·p22 = 0,
        // 2p12 + 1 − p22² = 0, with P positive definite).
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
        let s =
            solve(&a, &b, &DMatrix::identity(2, 2), &DMatrix::identity(1, 1), &DMatrix::zeros(2, 1)).expect("solvable");
        let r3 = 3f64.sqrt();
        for (got, want) in s.p.iter().zip([r3, 1.0, 1.0, r3]) {
            assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        }
        assert!((s.k[(0, 0)] - 1.0).abs() < 1e-12 && (s.k[(0, 1)] - r3).abs() < 1e-12, "{}", s.k);
        assert!(s.relative_residual < 1e-13, "{}", s.relative_residual);
        // The closed loop's poles −(√3 ± i)/2.
        assert!((s.closed_loop_abscissa + r3 / 2.0).abs() < 1e-12);
    }

    #[test]
    fn a_scalar_problem_with_a_cross_term_by_hand() {
        // ẋ = a x + b u, cost q x² + 2 n x u + r u²: the Riccati equation
        // 2ap − (pb + n)²/r + q = 0 has the stabilising root
        // p = (r(a − bn/r) + √(r²(a − bn/r)² + b²(qr − n²)))/b².
        let (a, b, q, r, n): (f64, f64, f64, f64, f64) = (0.7, 2.0, 3.0, 0.5, 0.4);
        let at = a - b * n / r;
        let p_hand = (r * at + (r * r * at * at + b * b * (q * r - n * n)).sqrt()) / (b * b);
        let k_hand = (b * p_hand + n) / r;
        let m = |v: f64| DMatrix::from_element(1, 1, v);
        let s = solve(&m(a), &m(b), &m(q), &m(r), &m(n)).expect("solvable");
        assert!((s.p[(0, 0)] - p_hand).abs() < 1e-12 * p_hand, "{} vs {p_hand}", s.p[(0, 0)]);
        assert!((s.k[(0, 0)] - k_hand).abs() < 1e-12 * k_hand);
        assert!((s.closed_loop_abscissa - (a - b * k_hand)).abs() < 1e-12);
    }

    #[test]
    fn an_unobservable_undamped_mode_has_no_stabilising_solution() {
        // An undamped oscillator the control cannot reach (B = 0 on it) and the cost does not see.
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -4.0, 0.0]);
        let b = DMatrix::zeros(2, 1);
        let e = solve(&a, &b, &DMatrix::zeros(2, 2), &DMatrix::identity(1, 1), &DMatrix::zeros(2, 1));
        assert!(e.is_err());
    }

    #[test]
    fn the_lyapunov_solve_is_the_equation() {
        let a = DMatrix::from_row_slice(3, 3, &[-1.0, 2.0, 0.0, -0.5, -3.0, 1.0, 0.0, 0.3, -2.0]);
        let c = DMatrix::from_row_slice(3, 3, &[2.0, 0.1, 0.0, 0.1, 1.0, 0.2, 0.0, 0.2, 3.0]);
        let x = lyapunov(&a, &c).expect("stable A");
        let res = a.transpose() * &x + &x * &a + &c;
        assert!(res.norm() < 1e-13 * c.norm(), "{res}");
    }
}
