//! The frequency response of any linear model ([`LinearSystem`]), written once: at each
//! frequency the dynamic stiffness K − ω²M + iωC is solved for the road input (each wheel's
//! delayed by its own time) and every output formed from the result.
//!
//! ```text
//! s = iω,  u_j = e^(−iωτ_j)                        (unit road displacement at the front wheel)
//! (K + sC + s²M) Z = (B_d + s B_v) u              (Gaussian elimination, partial pivoting)
//! H = (C_d + s C_v + s² C_a) Z + (D_d + s D_v) u   per output
//! ```
//!
//! A result keeps the complex H of every output and its magnitude; phases are unwrapped from
//! H when asked ([`Curve::phase_deg`]: a page shows one output's phase at a time). Peaks are
//! the interior local maxima of each magnitude on the grid, each refined to the zero of the
//! magnitude's slope ([`transfer_and_slope`]).
//! The quarter car's closed-form transfer functions are this path's test oracle
//! (`crate::quarter_car::linear`).

mod grid;

pub use grid::{DEFAULT_FROM_HZ, DEFAULT_N_POINTS, DEFAULT_TO_HZ, FrequencyGrid, MAX_FREQ_HZ, MAX_POINTS, MIN_FREQ_HZ};

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use crate::numeric::brent_max;
use crate::system::linear::LinearSystem;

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
struct Factored<const D: usize> {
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
    fn new(a: [[Complex<f64>; D]; D]) -> Self {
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

    fn solve(&self, mut b: [Complex<f64>; D]) -> [Complex<f64>; D] {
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
type Matrix<const D: usize> = [[Complex<f64>; D]; D];

/// The dynamic stiffness A = K − ω²M + iωC of `sys`.
fn stiffness<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, omega: f64) -> Matrix<D> {
    let w2 = omega * omega;
    core::array::from_fn(|i| {
        core::array::from_fn(|j| Complex::new(sys.k[i][j] - w2 * sys.m[i][j], omega * sys.c[i][j]))
    })
}

/// Its derivative A′ = −2ωM + iC.
fn stiffness_slope<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, omega: f64) -> Matrix<D> {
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
struct Rows {
    /// Per output: (degree of freedom, disp, vel, acc) where any is nonzero.
    dof: Vec<Vec<(usize, f64, f64, f64)>>,
    /// Per output: (road input, road, road_vel) where either is nonzero.
    road: Vec<Vec<(usize, f64, f64)>>,
}

impl Rows {
    fn of<const D: usize, const R: usize>(sys: &LinearSystem<D, R>) -> Self {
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
fn transfers_with<const D: usize, const R: usize>(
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
fn transfers_factored<const D: usize, const R: usize>(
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

/// One output's response over the grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Curve {
    /// The output's key.
    pub key: String,
    /// Its unit.
    pub unit: String,
    /// The complex transfer function at each frequency.
    pub h: Vec<(f64, f64)>,
    /// Its magnitude |H|.
    pub mag: Vec<f64>,
}

impl Curve {
    /// The phase, degrees, unwrapped along the grid from the principal value at its first point.
    pub fn phase_deg(&self) -> Vec<f64> {
        let mut unwrap = Unwrap::default();
        self.h.iter().map(|&(re, im)| unwrap.next(arg_deg(re, im))).collect()
    }
}

/// A local maximum of a magnitude curve, refined between grid points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Peak {
    /// Which output (its key).
    pub output: String,
    /// Where, Hz.
    pub freq_hz: f64,
    /// Where, rad/s.
    pub omega_rad_s: f64,
    /// The magnitude there.
    pub mag: f64,
}

/// The frequency response of every output of a model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Frf {
    /// Grid, Hz.
    pub freq_hz: Vec<f64>,
    /// One curve per output, in the model's order.
    pub curves: Vec<Curve>,
    /// Interior local maxima of every curve, refined; ascending in frequency per output.
    pub peaks: Vec<Peak>,
}

impl Frf {
    /// The curve of the output `key`.
    pub fn curve(&self, key: &str) -> Option<&Curve> {
        self.curves.iter().find(|c| c.key == key)
    }

    /// The peaks of the output `key`, ascending in frequency.
    pub fn peaks_of<'a>(&'a self, key: &'a str) -> impl Iterator<Item = &'a Peak> + 'a {
        self.peaks.iter().filter(move |p| p.output == key)
    }
}

/// Phase unwrapping along a grid: each value moved by a multiple of 360° to within 180° of the
/// one before.
#[derive(Debug, Clone, Copy, Default)]
struct Unwrap {
    /// The multiple of 360° added so far.
    offset: f64,
    /// The last unwrapped value (none before the first).
    last: Option<f64>,
}

impl Unwrap {
    /// The next principal value `phase`, unwrapped.
    fn next(&mut self, phase: f64) -> f64 {
        if let Some(last) = self.last {
            let jump = phase + self.offset - last;
            if jump > 180.0 {
                self.offset -= 360.0 * ((jump + 180.0) / 360.0).floor();
            } else if jump < -180.0 {
                self.offset += 360.0 * ((-jump + 180.0) / 360.0).floor();
            }
        }
        let value = phase + self.offset;
        self.last = Some(value);
        value
    }
}

/// arg z in degrees. Natively by the `libm` crate's atan2 (musl's, to within an ulp), several
/// times faster than the C library's; on wasm32 `f64::atan2` is that same routine already (the
/// compiler's built-in maths), so the page and the CLI print the same phases and the page
/// carries one copy.
fn arg_deg(re: f64, im: f64) -> f64 {
    #[cfg(not(target_arch = "wasm32"))]
    let a = libm::atan2(im, re);
    #[cfg(target_arch = "wasm32")]
    let a = im.atan2(re);
    a.to_degrees()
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
fn transfer_and_slope_with<const D: usize, const R: usize>(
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

/// The maximum of |H(ω)| of output `k` between the grid points `lo_hz` and `hi_hz` (a local
/// maximum of the sampled magnitude lies between them): the zero of d|H|²/dω = 2 Re(H̄ H′),
/// positive below the peak and negative above, by the Illinois method to rounding (a
/// search for the largest value itself can place a flat top only to about √ε). Where the slope
/// does not change sign across the bracket, Brent's search in log ω.
fn refine_peak<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, k: usize, lo_hz: f64, hi_hz: f64) -> Peak {
    let slope = |w: f64| {
        let (h, dh) = transfer_and_slope(sys, k, w);
        (h.conj() * dh).re
    };
    let (lo, hi) = (lo_hz * std::f64::consts::TAU, hi_hz * std::f64::consts::TAU);
    let (g_lo, g_hi) = (slope(lo), slope(hi));
    let omega = if g_lo > 0.0 && g_hi < 0.0 {
        // To 1e-13 of the frequency: where the slope's rounding (relative 1e-16 of |H||H′|)
        // leaves the root.
        crate::numeric::illinois_to(slope, lo, hi, g_lo, g_hi, 1e-13 * hi)
    } else {
        let mag_sq = |lw: f64| transfer(sys, k, lw.exp()).norm_sqr();
        brent_max(mag_sq, lo.ln(), hi.ln(), 1e-9).0.exp()
    };
    let mag = transfer(sys, k, omega).norm();
    Peak { output: sys.outputs[k].key.to_string(), freq_hz: omega / std::f64::consts::TAU, omega_rad_s: omega, mag }
}

/// Evaluates every output of `sys` over the grid and locates its resonances.
///
/// With every road input at one delay (the quarter car, the seat, a control law) a resonance is
/// an interior local maximum of the magnitude, refined ([`refine_peak`]). With inputs at
/// several delays (a wheelbase, the rear wheels behind the front ones) most local maxima of a
/// curve are lobes of the inputs' interference, as many as the delay fits periods into the
/// grid, not resonances: there the resonances are the maxima of the envelope
/// E(ω) = Σ_g |H_g(ω)|, H_g the output's response to the inputs of delay group g alone (what the
/// output reaches where the delays bring the groups into phase, the curve's upper bound),
/// refined, with `mag` the envelope's value ([`refine_envelope_peak`]).
pub fn frequency_response<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, grid: &FrequencyGrid) -> Frf {
    let mut frf = curves(sys, grid);
    frf.peaks = resonances(sys, &frf, None);
    frf
}

/// The resonances of `frf` (the curves of `sys`, from [`curves`]), as [`frequency_response`]
/// finds them: of every output, or of the output `only` alone (a page's one number).
pub fn resonances<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    frf: &Frf,
    only: Option<&str>,
) -> Vec<Peak> {
    let freqs = &frf.freq_hz;
    let wanted = |k: usize| only.is_none_or(|key| sys.outputs[k].key == key);
    let mut peaks = Vec::new();
    // One input (a constant: the compiler drops the envelope's code from a one-input model's
    // program) or every input at one delay: the curve's own maxima.
    let groups = if R == 1 { Vec::new() } else { delay_groups(sys) };
    if R == 1 || groups.len() <= 1 {
        for (k, curve) in frf.curves.iter().enumerate().filter(|(k, _)| wanted(*k)) {
            for (i, m) in curve.mag.windows(3).enumerate() {
                if m[1] > m[0] && m[1] >= m[2] {
                    peaks.push(refine_peak(sys, k, freqs[i], freqs[i + 2]));
                }
            }
        }
        return peaks;
    }
    // The envelope has no lobes: its maxima are found on every `stride`-th point of the grid,
    // at least 60 a decade (a resonance's half-power band is wider than that step, 3.9 %, for
    // any damping ratio above 2 %), each then refined between its neighbours.
    let stride = envelope_stride(freqs);
    let coarse: Vec<f64> = freqs.iter().copied().step_by(stride).collect();
    let envelope = Envelope::of(&groups, &coarse);
    let null = null_outputs(sys, frf);
    for (k, e) in envelope.values.iter().enumerate() {
        if null[k] || !wanted(k) {
            continue;
        }
        for (i, m) in e.windows(3).enumerate() {
            if m[1] > m[0] && m[1] >= m[2] {
                peaks.push(refine_envelope_peak(&groups, k, coarse[i], coarse[i + 2]));
            }
        }
    }
    peaks
}

/// Every how many points of `freqs` the envelope is sampled: as many as leave 60 a decade.
fn envelope_stride(freqs: &[f64]) -> usize {
    let (Some(&lo), Some(&hi)) = (freqs.first(), freqs.last()) else { return 1 };
    let decades = (hi / lo).log10();
    if decades.is_nan() || decades <= 0.0 || freqs.len() < 3 {
        return 1;
    }
    let per_decade = (freqs.len() - 1) as f64 / decades;
    ((per_decade / 60.0).floor() as usize).max(1)
}

/// `sys` with only the road inputs `keep` says, each without its delay.
fn with_inputs<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    keep: impl Fn(usize) -> bool,
) -> LinearSystem<D, R> {
    let mut g = sys.clone();
    g.delays_s = [0.0; R];
    for j in (0..R).filter(|&j| !keep(j)) {
        for i in 0..D {
            g.b_disp[i][j] = 0.0;
            g.b_vel[i][j] = 0.0;
        }
        for o in &mut g.outputs {
            o.road[j] = 0.0;
            o.road_vel[j] = 0.0;
        }
    }
    g
}

/// The inputs of `sys` grouped by their delay: one system per distinct delay, carrying that
/// group's inputs alone with their delay removed (a common phase e^(−iωτ) leaves every
/// magnitude as it is).
fn delay_groups<const D: usize, const R: usize>(sys: &LinearSystem<D, R>) -> Vec<LinearSystem<D, R>> {
    let mut delays: Vec<f64> = Vec::with_capacity(R);
    for &tau in &sys.delays_s {
        if !delays.contains(&tau) {
            delays.push(tau);
        }
    }
    if delays.len() <= 1 {
        return Vec::new();
    }
    delays.iter().map(|&tau| with_inputs(sys, |j| sys.delays_s[j] == tau)).collect()
}

/// Which outputs the inputs cancel in exactly (the roll of a car whose tracks are in phase):
/// those whose envelope is at rounding level, below 1e-9 of the sum of every single input's
/// |H_j|, at each of about twenty frequencies of the grid (the curves' own values there). Such
/// a curve is rounding noise, and its maxima are no resonances.
fn null_outputs<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, frf: &Frf) -> Vec<bool> {
    let singles: Vec<LinearSystem<D, R>> = (0..R).map(|j| with_inputs(sys, |l| l == j)).collect();
    let single_rows: Vec<Rows> = singles.iter().map(Rows::of).collect();
    let n_out = sys.outputs.len();
    let mut null = vec![true; n_out];
    let (mut h, mut gross) = (vec![Complex::new(0.0, 0.0); n_out], vec![0.0; n_out]);
    let freqs = &frf.freq_hz;
    for i in (0..freqs.len()).step_by(freqs.len().div_ceil(20).max(1)) {
        envelope_into(&singles, &single_rows, freqs[i] * std::f64::consts::TAU, &mut h, &mut gross);
        for ((n, curve), g) in null.iter_mut().zip(&frf.curves).zip(&gross) {
            *n &= curve.mag[i] <= 1e-9 * g;
        }
    }
    null
}

/// Every output's envelope Σ_g |H_g| over a grid (one row per output).
struct Envelope {
    values: Vec<Vec<f64>>,
}

impl Envelope {
    fn of<const D: usize, const R: usize>(groups: &[LinearSystem<D, R>], freqs: &[f64]) -> Self {
        let n_out = groups.first().map_or(0, |g| g.outputs.len());
        let mut values = vec![Vec::with_capacity(freqs.len()); n_out];
        let mut h = vec![Complex::new(0.0, 0.0); n_out];
        let mut sum = vec![0.0; n_out];
        let rows: Vec<Rows> = groups.iter().map(Rows::of).collect();
        for &f in freqs {
            envelope_into(groups, &rows, f * std::f64::consts::TAU, &mut h, &mut sum);
            for (row, &v) in values.iter_mut().zip(&sum) {
                row.push(v);
            }
        }
        Envelope { values }
    }
}

/// Every output's envelope at ω into `sum` (`h`: scratch).
fn envelope_into<const D: usize, const R: usize>(
    groups: &[LinearSystem<D, R>],
    rows: &[Rows],
    omega: f64,
    h: &mut [Complex<f64>],
    sum: &mut [f64],
) {
    sum.fill(0.0);
    let Some(first) = groups.first() else { return };
    let f = Factored::new(stiffness(first, omega));
    for (g, rows) in groups.iter().zip(rows) {
        transfers_factored(g, rows, omega, &f, h);
        for (s, v) in sum.iter_mut().zip(h.iter()) {
            *s += v.norm_sqr().sqrt();
        }
    }
}

/// The maximum of output `k`'s envelope E = Σ_g |H_g| between the grid points `lo_hz` and
/// `hi_hz`: the zero of its slope dE/dω = Σ_g Re(H̄_g H′_g)/|H_g| ([`transfer_and_slope`] of
/// each group), positive below the peak and negative above, by the Illinois method to 1e-13 of
/// the frequency as [`refine_peak`] does; where the slope does not change sign across the
/// bracket, Brent's search in log ω.
fn refine_envelope_peak<const D: usize, const R: usize>(
    groups: &[LinearSystem<D, R>],
    k: usize,
    lo_hz: f64,
    hi_hz: f64,
) -> Peak {
    // The groups share the dynamic stiffness: one factorisation per frequency for all.
    let slope = |w: f64| {
        let (f, da) = (Factored::new(stiffness(&groups[0], w)), stiffness_slope(&groups[0], w));
        groups
            .iter()
            .map(|g| {
                let (h, dh) = transfer_and_slope_with(g, k, w, &f, &da);
                let n = h.norm();
                if n > 0.0 { (h.conj() * dh).re / n } else { 0.0 }
            })
            .sum::<f64>()
    };
    let envelope = |w: f64| groups.iter().map(|g| transfer(g, k, w).norm()).sum::<f64>();
    let (lo, hi) = (lo_hz * std::f64::consts::TAU, hi_hz * std::f64::consts::TAU);
    let (g_lo, g_hi) = (slope(lo), slope(hi));
    let omega = if g_lo > 0.0 && g_hi < 0.0 {
        crate::numeric::illinois_to(slope, lo, hi, g_lo, g_hi, 1e-13 * hi)
    } else {
        brent_max(|lw: f64| envelope(lw.exp()), lo.ln(), hi.ln(), 1e-9).0.exp()
    };
    Peak {
        output: groups[0].outputs[k].key.to_string(),
        freq_hz: omega / std::f64::consts::TAU,
        omega_rad_s: omega,
        mag: envelope(omega),
    }
}

/// Every output of `sys` over the grid, without the peak search (`peaks` empty): for a chart,
/// where a delayed input's ripple would make the search cost more than the curves.
pub fn curves<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, grid: &FrequencyGrid) -> Frf {
    let n = grid.freq_hz().len();
    let mut curves: Vec<Curve> = sys
        .outputs
        .iter()
        .map(|o| Curve {
            key: o.key.to_string(),
            unit: o.unit.to_string(),
            h: Vec::with_capacity(n),
            mag: Vec::with_capacity(n),
        })
        .collect();
    let mut h = vec![Complex::new(0.0, 0.0); sys.outputs.len()];
    let rows = Rows::of(sys);
    for &f in grid.freq_hz() {
        transfers_with(sys, &rows, f * std::f64::consts::TAU, &mut h);
        for (curve, v) in curves.iter_mut().zip(&h) {
            curve.h.push((v.re, v.im));
            // √(re² + im²): no overflow or underflow is possible at these magnitudes (1e-12
            // to 1e9), and it is several times cheaper than `hypot`.
            curve.mag.push(v.norm_sqr().sqrt());
        }
    }
    Frf { freq_hz: grid.freq_hz().to_vec(), curves, peaks: Vec::new() }
}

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

    #[test]
    fn the_slope_is_the_derivative_and_peaks_are_where_it_vanishes() {
        // dH/dω against a central difference (error ~ δ²H‴, far below 1e-7 here) for every
        // output of the quarter car, with a delay on its input to exercise u′.
        let mut sys = crate::quarter_car::LinearModel::from_car(&crate::quarter_car::QuarterCar::report_car()).system();
        sys.delays_s = [0.05];
        for k in 0..sys.outputs.len() {
            for w in [1.0, 8.6, 40.0, 69.0, 200.0] {
                let (h, dh) = transfer_and_slope(&sys, k, w);
                assert!((h - transfer(&sys, k, w)).norm() <= 1e-12 * h.norm(), "H at {w}");
                let d = 1e-5 * w;
                let fd = (transfer(&sys, k, w + d) - transfer(&sys, k, w - d)) / (2.0 * d);
                assert!((dh - fd).norm() <= 1e-6 * fd.norm().max(1e-9), "output {k} at {w}: {dh} vs {fd}");
            }
        }
        sys.delays_s = [0.0];
        let frf = frequency_response(&sys, &FrequencyGrid::default_hz());
        for p in &frf.peaks {
            let k = sys.outputs.iter().position(|o| o.key == p.output).expect("an output");
            let (h, dh) = transfer_and_slope(&sys, k, p.omega_rad_s);
            // At the peak the slope of |H|² vanishes to rounding: relative to |H|²/ω.
            assert!((h.conj() * dh).re.abs() <= 1e-9 * h.norm_sqr() / p.omega_rad_s, "{}: {p:?}", p.output);
        }
    }

    #[test]
    fn with_a_wheelbase_the_peaks_are_the_resonances_not_the_lobes() {
        // The default half car at 20 m/s: the heave curve has a lobe per period of the delay
        // L/V in the grid, the resonances are few, and each lies near one of the car's
        // undamped natural frequencies.
        let car = crate::half_car::HalfCar::default();
        let sys = crate::half_car::frf_system(&car, 20.0, 0.0);
        let grid = FrequencyGrid::default_hz();
        let frf = frequency_response(&sys, &grid);
        let heave = frf.curve("heave").expect("heave");
        let maxima = heave.mag.windows(3).filter(|m| m[1] > m[0] && m[1] >= m[2]).count();
        let resonances: Vec<&Peak> = frf.peaks_of("heave").collect();
        assert!(maxima >= 10, "{maxima} lobes");
        assert!(!resonances.is_empty() && resonances.len() <= 4, "{resonances:?}");
        let modes = crate::half_car::half_car_modes(&car);
        for p in &resonances {
            let near = modes.undamped.iter().any(|m| (p.freq_hz / m.freq_hz - 1.0).abs() < 0.25);
            assert!(near, "{p:?} is near no natural frequency");
        }
        // The envelope bounds the curve (to rounding) wherever it is sampled.
        let groups = delay_groups(&sys);
        let env = Envelope::of(&groups, grid.freq_hz());
        let k = sys.outputs.iter().position(|o| o.key == "heave").expect("heave");
        assert!(env.values[k].iter().zip(&heave.mag).all(|(e, m)| *m <= e * (1.0 + 1e-12)));
    }

    #[test]
    fn a_symmetric_half_cars_heave_resonances_are_its_in_phase_peaks() {
        // A car symmetric front to rear: the heave responses to the front and to the rear
        // input are equal, so the envelope 2|H_front| is the response with no delay, whose
        // peaks the one-group path refines on the slope's zero (an independent route).
        let mut car = crate::half_car::HalfCar::default();
        car.rear = car.front;
        car.cg_to_rear_m = car.cg_to_front_m;
        let grid = FrequencyGrid::default_hz();
        let delayed = frequency_response(&crate::half_car::frf_system(&car, 15.0, 0.0), &grid);
        let mut in_phase = crate::half_car::frf_system(&car, 15.0, 0.0);
        in_phase.delays_s = [0.0, 0.0];
        let in_phase = frequency_response(&in_phase, &grid);
        let (a, b): (Vec<&Peak>, Vec<&Peak>) =
            (delayed.peaks_of("heave").collect(), in_phase.peaks_of("heave").collect());
        assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
        for (p, q) in a.iter().zip(&b) {
            // Both on their slope's zero to 1e-13; the slopes' rounding differs.
            assert!((p.freq_hz / q.freq_hz - 1.0).abs() < 1e-9, "{p:?} vs {q:?}");
            assert!((p.mag / q.mag - 1.0).abs() < 1e-10, "{p:?} vs {q:?}");
        }
    }

    #[test]
    fn phase_unwraps_across_the_branch_cut() {
        // A phase that falls steadily through −180°: unwrapped it keeps falling.
        let h: Vec<(f64, f64)> = (0..200).map(|i| -(i as f64) * 0.05).map(|p: f64| (p.cos(), p.sin())).collect();
        let c = Curve { key: "x".into(), unit: "m/m".into(), mag: vec![1.0; 200], h };
        let p = c.phase_deg();
        assert!(p.windows(2).all(|w| w[1] < w[0] && w[0] - w[1] < 3.0));
        assert!((p[199] + 199.0 * 0.05f64.to_degrees()).abs() < 1e-9);
    }

    #[test]
    fn the_curves_without_the_peak_search_are_the_same_curves() {
        let car = crate::half_car::HalfCar::default();
        let sys = crate::half_car::frf_system(&car, 12.0, 0.3);
        let grid = FrequencyGrid::log_hz(0.1, 50.0, 300).expect("grid");
        let (full, bare) = (frequency_response(&sys, &grid), curves(&sys, &grid));
        assert_eq!((&full.freq_hz, &full.curves), (&bare.freq_hz, &bare.curves));
        assert!(bare.peaks.is_empty() && !full.peaks.is_empty());
    }
}
