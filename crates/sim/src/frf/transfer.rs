//! Transfer functions at one frequency: the dynamic stiffness K − ω²M + iωC and its slope, the
//! road's forcing of each delayed input, every output formed from the degrees of freedom
//! ([`Rows`]: each output's nonzero coefficients, gathered once for a sweep), and one output's
//! transfer function with its derivative in ω ([`transfer_and_slope`], what a peak is refined
//! on).

use nalgebra::Complex;

use super::factor::{Factored, Matrix, solve};
use crate::system::linear::LinearSystem;

/// The dynamic stiffness A = K − ω²M + iωC of `sys`.
pub(super) fn stiffness<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, omega: f64) -> Matrix<D> {
    let w2 = omega * omega;
    core::array::from_fn(|i| {
        core::array::from_fn(|j| Complex::new(sys.k[i][j] - w2 * sys.m[i][j], omega * sys.c[i][j]))
    })
}

/// Its derivative A′ = −2ωM + iC.
pub(super) fn stiffness_slope<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, omega: f64) -> Matrix<D> {
    core::array::from_fn(|i| core::array::from_fn(|j| Complex::new(-2.0 * omega * sys.m[i][j], sys.c[i][j])))
}

/// The response of every degree of freedom at ω (rad/s) to a unit road displacement.
pub fn dof_response<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, omega: f64) -> [Complex<f64>; D] {
    dof_response_to(sys, omega, &road_inputs(sys, omega))
}

/// [`dof_response`] to the road inputs `u` at ω.
fn dof_response_to<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    omega: f64,
    u: &[Complex<f64>; R],
) -> [Complex<f64>; D] {
    solve(stiffness(sys, omega), forcing(sys, omega, u))
}

/// The road's force on each degree of freedom at ω for the inputs `u`: (B_d + iωB_v) u.
fn forcing<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    omega: f64,
    u: &[Complex<f64>; R],
) -> [Complex<f64>; D] {
    let mut b = [Complex::new(0.0, 0.0); D];
    for (i, bi) in b.iter_mut().enumerate() {
        for (j, uj) in u.iter().enumerate() {
            *bi += Complex::new(sys.b_disp[i][j], omega * sys.b_vel[i][j]) * uj;
        }
    }
    b
}

/// Each road input at ω: e^(−iωτ_j).
fn road_inputs<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, omega: f64) -> [Complex<f64>; R] {
    sys.delays_s.map(|tau| if tau == 0.0 { Complex::new(1.0, 0.0) } else { Complex::from_polar(1.0, -omega * tau) })
}

/// Every output's transfer function at ω (rad/s), in the order of `sys.outputs`.
pub fn transfers<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, omega: f64) -> Vec<Complex<f64>> {
    let mut out = vec![Complex::new(0.0, 0.0); sys.outputs.len()];
    transfers_into(sys, omega, &mut out);
    out
}

fn transfers_into<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, omega: f64, out: &mut [Complex<f64>]) {
    transfers_with(sys, &Rows::of(sys), omega, out);
}

/// The outputs' nonzero coefficients, gathered once for a sweep: an output reads one to three
/// of the degrees of freedom, and skipping the rest is a third of a frequency's work.
pub(super) struct Rows {
    /// Per output: (degree of freedom, disp, vel, acc) where any is nonzero.
    dof: Vec<Vec<(usize, f64, f64, f64)>>,
    /// Per output: (road input, road, road_vel) where either is nonzero.
    road: Vec<Vec<(usize, f64, f64)>>,
}

impl Rows {
    pub(super) fn of<const D: usize, const R: usize>(sys: &LinearSystem<D, R>) -> Self {
        let dof = sys
            .outputs
            .iter()
            .map(|o| {
                (0..D)
                    .filter(|&i| o.disp[i] != 0.0 || o.vel[i] != 0.0 || o.acc[i] != 0.0)
                    .map(|i| (i, o.disp[i], o.vel[i], o.acc[i]))
                    .collect()
            })
            .collect();
        let road = sys
            .outputs
            .iter()
            .map(|o| {
                (0..R)
                    .filter(|&j| o.road[j] != 0.0 || o.road_vel[j] != 0.0)
                    .map(|j| (j, o.road[j], o.road_vel[j]))
                    .collect()
            })
            .collect();
        Rows { dof, road }
    }
}

/// Every output's transfer function at ω into `out`, with `rows` gathered from `sys`.
pub(super) fn transfers_with<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    rows: &Rows,
    omega: f64,
    out: &mut [Complex<f64>],
) {
    let u = road_inputs(sys, omega);
    let z = dof_response_to(sys, omega, &u);
    outputs_from(rows, omega, &z, &u, out);
}

/// [`transfers_with`] with the dynamic stiffness at ω factored (`f`).
pub(super) fn transfers_factored<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    rows: &Rows,
    omega: f64,
    f: &Factored<D>,
    out: &mut [Complex<f64>],
) {
    let u = road_inputs(sys, omega);
    let z = f.solve(forcing(sys, omega, &u));
    outputs_from(rows, omega, &z, &u, out);
}

/// Every output from the degrees of freedom `z` and the road inputs `u` at ω.
fn outputs_from<const D: usize, const R: usize>(
    rows: &Rows,
    omega: f64,
    z: &[Complex<f64>; D],
    u: &[Complex<f64>; R],
    out: &mut [Complex<f64>],
) {
    let w2 = omega * omega;
    for ((h, dof), road) in out.iter_mut().zip(&rows.dof).zip(&rows.road) {
        let mut sum = Complex::new(0.0, 0.0);
        for &(i, d, v, a) in dof {
            sum += Complex::new(d - w2 * a, omega * v) * z[i];
        }
        for &(j, r, rv) in road {
            sum += Complex::new(r, omega * rv) * u[j];
        }
        *h = sum;
    }
}

/// One output's transfer function at ω (rad/s).
pub fn transfer<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, output: usize, omega: f64) -> Complex<f64> {
    let u = road_inputs(sys, omega);
    let z = dof_response_to(sys, omega, &u);
    let o = &sys.outputs[output];
    let w2 = omega * omega;
    let mut sum = Complex::new(0.0, 0.0);
    for i in 0..D {
        let c = Complex::new(o.disp[i] - w2 * o.acc[i], omega * o.vel[i]);
        if c.re != 0.0 || c.im != 0.0 {
            sum += c * z[i];
        }
    }
    for j in 0..R {
        let c = Complex::new(o.road[j], omega * o.road_vel[j]);
        if c.re != 0.0 || c.im != 0.0 {
            sum += c * u[j];
        }
    }
    sum
}

/// Output `k`'s transfer function H and its derivative dH/dω at ω (rad/s):
///
/// ```text
/// A = K − ω²M + iωC,  A′ = −2ωM + iC,  b = Σ (B_d + iωB_v) u,  b′ = Σ (iB_v u + (B_d + iωB_v) u′),
/// u′_j = −iτ_j u_j,   Z = A⁻¹ b,  Z′ = A⁻¹ (b′ − A′ Z),
/// H = c·Z + d·u,  H′ = c′·Z + c·Z′ + d′·u + d·u′,  c = C_d − ω²C_a + iωC_v,  d = D_d + iωD_v
/// ```
pub fn transfer_and_slope<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    k: usize,
    omega: f64,
) -> (Complex<f64>, Complex<f64>) {
    transfer_and_slope_with(sys, k, omega, &Factored::new(stiffness(sys, omega)), &stiffness_slope(sys, omega))
}

/// [`transfer_and_slope`] with the dynamic stiffness at ω factored (`f`) and its derivative
/// `da`: the inputs of `sys` may be one delay group of a system with that stiffness.
pub(super) fn transfer_and_slope_with<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    k: usize,
    omega: f64,
    f: &Factored<D>,
    da: &[[Complex<f64>; D]; D],
) -> (Complex<f64>, Complex<f64>) {
    let zero = Complex::new(0.0, 0.0);
    let i1 = Complex::new(0.0, 1.0);
    let w2 = omega * omega;
    let u = road_inputs(sys, omega);
    let du: [Complex<f64>; R] = core::array::from_fn(|j| -i1 * sys.delays_s[j] * u[j]);
    let mut b = [zero; D];
    let mut db = [zero; D];
    for i in 0..D {
        for j in 0..R {
            let bj = Complex::new(sys.b_disp[i][j], omega * sys.b_vel[i][j]);
            b[i] += bj * u[j];
            db[i] += i1 * sys.b_vel[i][j] * u[j] + bj * du[j];
        }
    }
    let z = f.solve(b);
    let mut rhs = db;
    for i in 0..D {
        for j in 0..D {
            rhs[i] -= da[i][j] * z[j];
        }
    }
    let dz = f.solve(rhs);
    let o = &sys.outputs[k];
    let (mut h, mut dh) = (zero, zero);
    for i in 0..D {
        let c = Complex::new(o.disp[i] - w2 * o.acc[i], omega * o.vel[i]);
        let dc = Complex::new(-2.0 * omega * o.acc[i], o.vel[i]);
        h += c * z[i];
        dh += dc * z[i] + c * dz[i];
    }
    for j in 0..R {
        let d = Complex::new(o.road[j], omega * o.road_vel[j]);
        h += d * u[j];
        dh += i1 * o.road_vel[j] * u[j] + d * du[j];
    }
    (h, dh)
}
