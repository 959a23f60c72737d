//! The Dormand–Prince 5(4) embedded Runge–Kutta step with its continuous extension (dense
//! output) and the standard step-size controller.
//!
//! Source: J. R. Dormand, P. J. Prince, "A family of embedded Runge-Kutta formulae",
//! J. Comp. Appl. Math. 6 (1980) 19–26; dense output and controller as in E. Hairer,
//! S. P. Nørsett, G. Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., §II.4–II.6
//! (their code DOPRI5).
//!
//! ```text
//!  0    |
//!  1/5  | 1/5
//!  3/10 | 3/40        9/40
//!  4/5  | 44/45      −56/15      32/9
//!  8/9  | 19372/6561 −25360/2187 64448/6561 −212/729
//!  1    | 9017/3168  −355/33     46732/5247  49/176  −5103/18656
//!  1    | 35/384      0          500/1113   125/192  −2187/6784    11/84
//! ------+--------------------------------------------------------------------
//!  b    | 35/384      0          500/1113   125/192  −2187/6784    11/84     0
//!  b−b̂  | 71/57600    0         −71/16695   71/1920  −17253/339200 22/525  −1/40
//! ```
//!
//! Why our own and not a crate: the bump problem needs a step pinned to one road segment,
//! event location on the dense output and a restart exactly at each event; `ode_solvers`
//! (DOPRI5 without events) and `diffsol` (heavy, implicit-first) do not give that control in a
//! few lines. The method is small, and the tests below check its order and dense output
//! against an exact solution.

/// Error-control settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance per component.
    pub rel_tol: f64,
    /// Absolute tolerance per component.
    pub abs_tol: f64,
}

/// One accepted (or attempted) step from `t0` to `t0 + h`, with what dense output needs.
#[derive(Debug, Clone, Copy)]
pub struct Step<const N: usize> {
    /// Start time.
    pub t0: f64,
    /// Step size.
    pub h: f64,
    /// State at the start.
    pub y0: [f64; N],
    /// State at the end (5th-order solution).
    pub y1: [f64; N],
    /// Derivative at the end (FSAL: the next step's first stage).
    pub f1: [f64; N],
    /// Scaled error estimate (≤ 1: accept).
    pub err: f64,
    rcont: [[f64; N]; 4],
}

impl<const N: usize> Step<N> {
    /// Dense output at θ ∈ [0, 1] (t = t0 + θh), 4th order, continuous across steps.
    pub fn at(&self, theta: f64) -> [f64; N] {
        let t1 = 1.0 - theta;
        let mut out = [0.0; N];
        for (i, o) in out.iter_mut().enumerate() {
            let [r2, r3, r4, r5] = [self.rcont[0][i], self.rcont[1][i], self.rcont[2][i], self.rcont[3][i]];
            *o = self.y0[i] + theta * (r2 + t1 * (r3 + theta * (r4 + t1 * r5)));
        }
        out
    }

    /// End time.
    pub fn t1(&self) -> f64 {
        self.t0 + self.h
    }
}

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's DOPRI5, subroutine CONTD5).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

fn axpy<const N: usize>(y: &[f64; N], h: f64, terms: &[(f64, &[f64; N])]) -> [f64; N] {
    let mut out = *y;
    for (i, o) in out.iter_mut().enumerate() {
        let mut s = 0.0;
        for (c, k) in terms {
            s += c * k[i];
        }
        *o += h * s;
    }
    out
}

/// One Dormand–Prince step of size `h` from (t0, y0) with f0 = f(t0, y0).
pub fn step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t0: f64,
    y0: &[f64; N],
    f0: &[f64; N],
    h: f64,
    tol: &Tolerances,
) -> Step<N> {
    let k1 = *f0;
    let k2 = f(t0 + C2 * h, &axpy(y0, h, &[(A21, &k1)]));
    let k3 = f(t0 + C3 * h, &axpy(y0, h, &[(A31, &k1), (A32, &k2)]));
    let k4 = f(t0 + C4 * h, &axpy(y0, h, &[(A41, &k1), (A42, &k2), (A43, &k3)]));
    let k5 = f(t0 + C5 * h, &axpy(y0, h, &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]));
    let k6 = f(t0 + h, &axpy(y0, h, &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)]));
    let y1 = axpy(y0, h, &[(A71, &k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)]);
    let k7 = f(t0 + h, &y1);

    let mut sum = 0.0;
    let mut rcont = [[0.0; N]; 4];
    for i in 0..N {
        let e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        let sc = tol.abs_tol + tol.rel_tol * y0[i].abs().max(y1[i].abs());
        sum += (e / sc) * (e / sc);
        let ydiff = y1[i] - y0[i];
        let bspl = h * k1[i] - ydiff;
        rcont[0][i] = ydiff;
        rcont[1][i] = bspl;
        rcont[2][i] = ydiff - h * k7[i] - bspl;
        rcont[3][i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
    }
    let err = (sum / N as f64).sqrt();
    Step { t0, h, y0: *y0, y1, f1: k7, err: if err.is_finite() { err } else { f64::INFINITY }, rcont }
}

/// The next step size after a step of size `h` with scaled error `err` (safety 0.9, growth
/// limited to [0.2, 5]; Hairer–Nørsett–Wanner eq. II.4.13).
pub fn next_step_size(h: f64, err: f64) -> f64 {
    let factor = if err == 0.0 { 5.0 } else { (0.9 * err.powf(-0.2)).clamp(0.2, 5.0) };
    h * factor
}

/// A starting step size (Hairer–Nørsett–Wanner §II.4, "starting step size", simplified):
/// h = 0.01·‖y‖/‖f‖ in the scaled norm, bounded by `h_max`.
pub fn initial_step<const N: usize>(y0: &[f64; N], f0: &[f64; N], tol: &Tolerances, h_max: f64) -> f64 {
    let (mut dy, mut df) = (0.0, 0.0);
    for i in 0..N {
        let sc = tol.abs_tol + tol.rel_tol * y0[i].abs();
        dy += (y0[i] / sc).powi(2);
        df += (f0[i] / sc).powi(2);
    }
    let (dy, df) = ((dy / N as f64).sqrt(), (df / N as f64).sqrt());
    let h = if dy < 1e-5 || df < 1e-5 { 1e-6 } else { 0.01 * dy / df };
    h.min(h_max).max(1e-12)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ÿ = −ω² y: exact y = cos ωt, ẏ = −ω sin ωt.
    fn oscillator(omega: f64) -> impl FnMut(f64, &[f64; 2]) -> [f64; 2] {
        move |_t, y| [y[1], -omega * omega * y[0]]
    }

    const LOOSE: Tolerances = Tolerances { rel_tol: 1.0, abs_tol: 1.0 };

    #[test]
    fn fifth_order_convergence() {
        // Global error over a fixed interval with fixed steps must fall by ~2⁵ = 32 per halving.
        let omega = 3.0;
        let run = |n: usize| {
            let mut f = oscillator(omega);
            let h = 2.0 / n as f64;
            let (mut t, mut y) = (0.0, [1.0, 0.0]);
            let mut f0 = f(t, &y);
            for _ in 0..n {
                let s = step(&mut f, t, &y, &f0, h, &LOOSE);
                t = s.t1();
                y = s.y1;
                f0 = s.f1;
            }
            (y[0] - (omega * t).cos()).abs()
        };
        let (e1, e2) = (run(40), run(80));
        let ratio = e1 / e2;
        assert!(ratio > 25.0 && ratio < 40.0, "order ratio {ratio} (errors {e1:e}, {e2:e})");
    }

    #[test]
    fn dense_output_is_at_least_fourth_order_and_matches_the_ends() {
        // A 4th-order continuous extension has a local error O(h⁵): halving h must divide the
        // worst error inside the step by at least about 2⁵ = 32. Measured between h = 0.1 and
        // 0.05 (ωh = 0.3 and 0.15, in the asymptotic range). On this linear, constant-
        // coefficient problem the measured order is 6 (the h⁵ term of the interpolation error
        // cancels for linear problems); a 3rd-order interpolant (ratio 16, order 4) fails.
        let omega = 3.0;
        let worst = |h: f64| {
            let mut f = oscillator(omega);
            let f0 = f(0.0, &[1.0, 0.0]);
            let s = step(&mut f, 0.0, &[1.0, 0.0], &f0, h, &LOOSE);
            assert_eq!(s.at(0.0), s.y0);
            assert!((s.at(1.0)[0] - s.y1[0]).abs() < 1e-15);
            (1..10)
                .map(|i| {
                    let th = i as f64 / 10.0;
                    (s.at(th)[0] - (omega * th * h).cos()).abs()
                })
                .fold(0.0, f64::max)
        };
        let (e1, e2) = (worst(0.1), worst(0.05));
        let order = (e1 / e2).log2();
        assert!(order > 4.5, "measured local order {order} (errors {e1:e}, {e2:e})");
        // And small in absolute terms: below (ωh)⁵/1000 ≈ 2.4e-6 at h = 0.1 (measured 2.9e-7).
        assert!(e1 < (omega * 0.1f64).powi(5) / 1000.0, "{e1:e}");
    }

    #[test]
    fn error_estimate_scales_with_tolerance() {
        let mut f = oscillator(3.0);
        let f0 = f(0.0, &[1.0, 0.0]);
        let tight = Tolerances { rel_tol: 1e-10, abs_tol: 1e-12 };
        let s = step(&mut f, 0.0, &[1.0, 0.0], &f0, 0.1, &tight);
        assert!(s.err > 1.0, "a 0.1 s step is too big for 1e-10");
        let h = next_step_size(0.1, s.err);
        assert!((0.02..0.1).contains(&h));
        assert_eq!(next_step_size(0.1, 0.0), 0.5);
        assert!(initial_step(&[1.0, 0.0], &f0, &tight, 0.01) <= 0.01);
    }
}
