//! Modal analysis of any linear model ([`LinearSystem`]), written once: the undamped natural
//! frequencies and mode shapes, and the damped eigenvalues with their natural frequency,
//! damped frequency, damping ratio and complex mode shape. Each model names its modes from
//! their shapes (`crate::quarter_car::modal`, `crate::half_car::modal`).
//!
//! Method (any vibration text, e.g. Meirovitch, *Fundamentals of Vibrations*, §7 and §8):
//!
//! ```text
//! undamped:  det(K − ω² M) = 0, as the symmetric eigenproblem of M^-1/2 K M^-1/2 (M diagonal:
//!            lumped masses and inertias; Jacobi's method); shape φ = M^-1/2 v.
//! damped:    the 2D roots λ of det Q(λ), Q = Mλ² + Cλ + K (the eigenvalues of the state matrix
//!            [[0, I], [−M⁻¹K, −M⁻¹C]]), by the Aberth–Ehrlich iteration on
//!            (det Q)′/det Q = tr(Q⁻¹ Q′) (Jacobi's formula), each polished by Newton's method;
//!            for Im λ > 0: ωn = |λ|, ζ = −Re λ/|λ|, ωd = Im λ;
//!            shape: the null vector of Q(λ) (elimination with complete pivoting).
//! ```

mod eigen;

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use crate::system::linear::LinearSystem;

/// One undamped mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UndampedShape {
    /// Natural frequency ω, rad/s.
    pub omega_rad_s: f64,
    /// The shape: each degree of freedom's amplitude, the largest ±1.
    pub shape: Vec<f64>,
}

/// One oscillating damped mode (the member of a complex pair with Im λ > 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DampedRoot {
    /// The eigenvalue λ, 1/s: (Re, Im).
    pub lambda: (f64, f64),
    /// The complex shape: each degree of freedom's (Re, Im), the largest of modulus 1.
    pub shape: Vec<(f64, f64)>,
}

impl DampedRoot {
    /// ωn = |λ|, rad/s.
    pub fn omega_n_rad_s(&self) -> f64 {
        self.lambda.0.hypot(self.lambda.1)
    }

    /// ζ = −Re λ / |λ|.
    pub fn zeta(&self) -> f64 {
        -self.lambda.0 / self.omega_n_rad_s()
    }
}

/// An oscillating damped mode named by the model (its `mode`, a model's enum of names): what
/// a model's modal analysis reports of a [`DampedRoot`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NamedRoot<N> {
    /// Its name.
    pub mode: N,
    /// ωn, rad/s.
    pub omega_n_rad_s: f64,
    /// ωd, rad/s.
    pub omega_d_rad_s: f64,
    /// ζ.
    pub zeta: f64,
}

impl<N> NamedRoot<N> {
    /// The root `r` named `mode`.
    pub fn of(mode: N, r: &DampedRoot) -> Self {
        Self { mode, omega_n_rad_s: r.omega_n_rad_s(), omega_d_rad_s: r.lambda.1, zeta: r.zeta() }
    }

    /// The damped frequency fd = ωd / 2π, Hz.
    pub fn damped_hz(&self) -> f64 {
        self.omega_d_rad_s / std::f64::consts::TAU
    }
}

/// The modes of a linear model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Modes {
    /// The undamped modes, ascending in frequency.
    pub undamped: Vec<UndampedShape>,
    /// The oscillating damped modes, ascending in damped frequency.
    pub damped: Vec<DampedRoot>,
    /// Real eigenvalues (1/s) of overdamped, non-oscillating motion, ascending.
    pub real_roots_per_s: Vec<f64>,
}

/// Relative size of Im λ below which a root counts as real (overdamped).
const REAL_ROOT_REL_TOL: f64 = 1e-9;

/// M, C and K of a system.
fn mck<const D: usize, const R: usize>(sys: &LinearSystem<D, R>) -> eigen::Mck<'_, D> {
    (&sys.m, &sys.c, &sys.k)
}

/// The undamped modes from M (diagonal, positive: lumped masses and inertias) and K,
/// ascending; none for another M.
pub fn undamped<const D: usize, const R: usize>(sys: &LinearSystem<D, R>) -> Vec<UndampedShape> {
    let diagonal = (0..D).all(|i| sys.m[i][i] > 0.0 && (0..D).all(|j| i == j || sys.m[i][j] == 0.0));
    if !diagonal {
        return Vec::new();
    }
    let s: [f64; D] = core::array::from_fn(|i| 1.0 / sys.m[i][i].sqrt());
    // M^-1/2 K M^-1/2, symmetrised against rounding.
    let a: [[f64; D]; D] =
        core::array::from_fn(|i| core::array::from_fn(|j| 0.5 * (sys.k[i][j] + sys.k[j][i]) * s[i] * s[j]));
    let (vals, vecs) = eigen::jacobi_symmetric(a);
    let mut modes: Vec<UndampedShape> = (0..D)
        .map(|k| {
            let phi: Vec<f64> = (0..D).map(|i| s[i] * vecs[i][k]).collect();
            let big = phi.iter().fold(0.0f64, |b, v| if v.abs() > b.abs() { *v } else { b });
            UndampedShape { omega_rad_s: vals[k].max(0.0).sqrt(), shape: phi.iter().map(|v| v / big).collect() }
        })
        .collect();
    modes.sort_unstable_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s));
    modes
}

/// Newton's method on det Q(λ): λ ← λ − 1/tr(Q⁻¹Q′).
fn polish<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, mut lam: Complex<f64>) -> Complex<f64> {
    for _ in 0..8 {
        let step = eigen::log_derivative(mck(sys), lam).inv();
        if !step.re.is_finite() || !step.im.is_finite() {
            break;
        }
        lam -= step;
        if step.norm() <= 1e-15 * lam.norm() {
            break;
        }
    }
    lam
}

/// The null vector of Q(λ) at an eigenvalue λ, its largest component 1: Gaussian elimination
/// with complete pivoting leaves the last pivot at rounding level; with the last unknown (in
/// pivot order) 1, the first D − 1 rows give the others by back substitution.
fn null_vector<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, lam: Complex<f64>) -> Vec<(f64, f64)> {
    let (mut q, _) = eigen::q_of(mck(sys), lam);
    let mut cols: [usize; D] = core::array::from_fn(|i| i);
    for k in 0..D.saturating_sub(1) {
        // The largest remaining entry as the pivot.
        let (mut pr, mut pc) = (k, k);
        for (i, row) in q.iter().enumerate().skip(k) {
            for (j, v) in row.iter().enumerate().skip(k) {
                if v.norm_sqr() > q[pr][pc].norm_sqr() {
                    (pr, pc) = (i, j);
                }
            }
        }
        q.swap(k, pr);
        for row in q.iter_mut() {
            row.swap(k, pc);
        }
        cols.swap(k, pc);
        let inv = q[k][k].inv();
        for i in k + 1..D {
            let f = q[i][k] * inv;
            for j in k..D {
                let v = q[k][j];
                q[i][j] -= f * v;
            }
        }
    }
    let mut x = [Complex::new(0.0, 0.0); D];
    if D > 0 {
        x[D - 1] = Complex::new(1.0, 0.0);
    }
    for k in (0..D.saturating_sub(1)).rev() {
        let mut sum = Complex::new(0.0, 0.0);
        for j in k + 1..D {
            sum += q[k][j] * x[j];
        }
        x[k] = -sum / q[k][k];
    }
    // Back to the degrees of freedom's order, the largest component 1.
    let mut v = [Complex::new(0.0, 0.0); D];
    for (k, &c) in cols.iter().enumerate() {
        v[c] = x[k];
    }
    let lead = v.iter().copied().fold(Complex::new(0.0, 0.0), |b, z| if z.norm() > b.norm() { z } else { b });
    v.iter().map(|z| z / lead).map(|z| (z.re, z.im)).collect()
}

/// The damped modes and the real (overdamped) roots: the 2D roots of det Q(λ) by the
/// Aberth–Ehrlich iteration started near ±iω of the undamped modes, each polished by Newton.
pub fn damped<const D: usize, const R: usize>(sys: &LinearSystem<D, R>) -> (Vec<DampedRoot>, Vec<f64>) {
    damped_from(sys, &undamped(sys))
}

/// [`damped`], started from the undamped modes `undamped`.
fn damped_from<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    undamped: &[UndampedShape],
) -> (Vec<DampedRoot>, Vec<f64>) {
    if undamped.len() != D {
        return (Vec::new(), Vec::new());
    }
    // Each pair starts a little into the left half-plane, the two members off each other's
    // conjugate (a symmetric pair could not split into two real roots).
    let starts: Vec<Complex<f64>> = undamped
        .iter()
        .enumerate()
        .flat_map(|(k, m)| {
            let w = if m.omega_rad_s > 0.0 { m.omega_rad_s } else { 1.0 } * (1.0 + 0.01 * k as f64);
            [Complex::from_polar(w, 1.6), Complex::from_polar(1.02 * w, -1.61)]
        })
        .collect();
    let mut pairs = Vec::new();
    let mut reals = Vec::new();
    for r in eigen::aberth(mck(sys), &starts) {
        let lam = polish(sys, r);
        if lam.im.abs() <= REAL_ROOT_REL_TOL * lam.norm().max(1e-300) {
            reals.push(lam.re);
        } else if lam.im > 0.0 {
            pairs.push(lam);
        }
    }
    reals.sort_unstable_by(f64::total_cmp);
    pairs.sort_unstable_by(|a, b| a.im.total_cmp(&b.im));
    let roots =
        pairs.into_iter().map(|lam| DampedRoot { lambda: (lam.re, lam.im), shape: null_vector(sys, lam) }).collect();
    (roots, reals)
}

/// The undamped and damped modal analyses.
pub fn modes<const D: usize, const R: usize>(sys: &LinearSystem<D, R>) -> Modes {
    let undamped = undamped(sys);
    let (damped, real_roots_per_s) = damped_from(sys, &undamped);
    Modes { undamped, damped, real_roots_per_s }
}
