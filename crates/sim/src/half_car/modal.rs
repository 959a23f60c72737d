//! The half car's four modes, named: the general modal analysis ([`crate::modal`]) of its
//! linear form ([`super::linear::matrices`]), each mode named by its shape.
//!
//! Naming (never by index):
//!
//! - the two modes in which the body carries the larger share of the kinetic energy
//!   (M|z|² + Iy|θ|² against Muf|zuf|² + Mur|zur|²) are the body modes; of those, the one whose
//!   centre of oscillation (the body point that stays still, x = −z/θ ahead of the CG) lies
//!   nearer the CG is **pitch**, the other **bounce** (a pure heave, θ = 0, has no centre) —
//!   unless the farther centre is within [`END_MOTION_RATIO`] times the nearer's distance, when
//!   they are the **front-end** and **rear-end motions** ([`body_mode_names`]);
//! - of the two wheel modes, the one in which the front wheel moves more is the **front wheel
//!   hop**, the other the **rear wheel hop**.
//!
//! Bounce and pitch are coupled: each mode both heaves and pitches. The body alone on its
//! axles' ride rates is decoupled where their moments balance (a·Kf = b·Kr, Kf and Kr the ride
//! rates Ks·Kt/(Ks + Kt): [`super::flat_ride`]); the four-degree-of-freedom modes keep a little
//! coupling through the wheels' masses (docs/model.md gives Jazar's figures). With the dynamic index
//! Iy/(M·a·b) = 1 the half car is two independent quarter cars (the front's body mass M·b/L,
//! the rear's M·a/L; see [`super::flat_ride`]): each body mode moves one end, its centre over
//! the other axle. Where the two ends also share one frequency the body modes are repeated
//! ([`HalfCarModes::repeated_body_modes`]): any combination of them is a mode, and the pair
//! returned is one choice.

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use super::car::HalfCar;
use super::linear::frf_system;
use crate::modal::{DampedRoot, UndampedShape};

/// The name of a half-car mode, from its shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HalfCarMode {
    /// The body heaves, its centre of oscillation far from the CG.
    Bounce,
    /// The body pitches about a point near the CG.
    Pitch,
    /// The front wheel moves on its tire, the body nearly still.
    FrontWheelHop,
    /// The rear wheel moves on its tire.
    RearWheelHop,
    /// Near dynamic index 1: the front end moves, the body pivoting near the rear axle (its
    /// centre behind the CG, neither clearly a heave nor a pitch: [`body_mode_names`]).
    FrontEnd,
    /// Near dynamic index 1: the rear end moves, the centre ahead of the CG.
    RearEnd,
}

/// The two body modes are named by the end that moves (front-end, rear-end) where the farther
/// centre of oscillation is less than this many times as far from the CG as the nearer: this
/// app's rule. The centres' product is −Iy/M (exactly for the body alone), so their distances
/// straddle the radius of gyration k = √(Iy/M), and the ratio says how far each is from it:
/// a bounce's centre far beyond (a heave), a pitch's near the CG. Within a factor 2 neither
/// name says what the body does, and at dynamic index 1 (centres over the axles) the names would
/// swap with a rounding of Iy.
pub const END_MOTION_RATIO: f64 = 2.0;

/// What the front-end and rear-end names mean, for people (the CLI's note, the page's).
pub const END_MOTIONS: &str = "Near dynamic index 1 the two body modes are named by the end that moves: their centres of oscillation \
     (x₁·x₂ = −Iy/M, on either side of the CG) lie within a factor 2 of each other's distance from the CG, so neither is clearly \
     a bounce (a centre far out) nor a pitch (a centre near the CG), and which is nearer swaps with a rounding of Iy.";

/// The names of two body modes from their centres ahead of the CG (`None`: a pure heave):
/// bounce (the farther) and pitch (the nearer), or front-end and rear-end by
/// [`END_MOTION_RATIO`]. Equally far (or both pure heaves), the first is named bounce.
pub fn body_mode_names(x: [Option<f64>; 2]) -> [HalfCarMode; 2] {
    let d = x.map(|c| c.map_or(f64::INFINITY, f64::abs));
    let (far, near) = (d[0].max(d[1]), d[0].min(d[1]));
    if let [Some(a), Some(_)] = x
        && far < END_MOTION_RATIO * near
    {
        // The end away from the centre moves: a centre behind the CG moves the front end.
        return if a < 0.0 {
            [HalfCarMode::FrontEnd, HalfCarMode::RearEnd]
        } else {
            [HalfCarMode::RearEnd, HalfCarMode::FrontEnd]
        };
    }
    if d[0] >= d[1] { [HalfCarMode::Bounce, HalfCarMode::Pitch] } else { [HalfCarMode::Pitch, HalfCarMode::Bounce] }
}

impl HalfCarMode {
    /// "bounce", "pitch", "front wheel hop", "rear wheel hop".
    pub fn label(self) -> &'static str {
        match self {
            HalfCarMode::Bounce => "bounce",
            HalfCarMode::Pitch => "pitch",
            HalfCarMode::FrontWheelHop => "front wheel hop",
            HalfCarMode::RearWheelHop => "rear wheel hop",
            HalfCarMode::FrontEnd => "front-end motion",
            HalfCarMode::RearEnd => "rear-end motion",
        }
    }

    /// Whether it is a body mode (bounce, pitch, front-end or rear-end motion).
    pub fn is_body(self) -> bool {
        !matches!(self, HalfCarMode::FrontWheelHop | HalfCarMode::RearWheelHop)
    }
}

/// One undamped mode of the half car.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HalfCarUndamped {
    /// Its name.
    pub mode: HalfCarMode,
    /// ω, rad/s.
    pub omega_rad_s: f64,
    /// f = ω/2π, Hz.
    pub freq_hz: f64,
    /// The body's centre of oscillation x = −z/θ ahead of the CG, m (negative: behind); `None`
    /// for a wheel mode and for a pure heave.
    pub node_m: Option<f64>,
    /// The shape [z (m), θ (rad), zuf, zur (m)], its largest component ±1.
    pub shape: [f64; 4],
}

/// One damped (oscillating) mode of the half car.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HalfCarDamped {
    /// Its name.
    pub mode: HalfCarMode,
    /// Re λ, 1/s.
    pub eigenvalue_re: f64,
    /// Im λ (the member of the pair above the axis), rad/s.
    pub eigenvalue_im: f64,
    /// ωn = |λ|, rad/s.
    pub omega_n_rad_s: f64,
    /// ωd = Im λ, rad/s.
    pub omega_d_rad_s: f64,
    /// ζ = −Re λ/|λ|.
    pub zeta: f64,
    /// The body's point of least motion x = −Re(z θ̄)/|θ|² ahead of the CG, m (where |z + x·θ|
    /// is least): not a still point, z and θ being out of phase in a damped mode; `None` for a
    /// wheel mode.
    pub least_motion_m: Option<f64>,
    /// |shape| of [z, θ, zuf, zur], the largest 1.
    pub shape_mag: [f64; 4],
    /// The phase of each component against the largest, degrees.
    pub shape_phase_deg: [f64; 4],
}

/// The half car's modal analysis (each damper its mean (Cc + Cr)/2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HalfCarModes {
    /// The four undamped modes, ascending in frequency.
    pub undamped: Vec<HalfCarUndamped>,
    /// The oscillating damped modes, ascending in damped frequency (fewer than four when a
    /// heavy damper makes a mode overdamped).
    pub damped: Vec<HalfCarDamped>,
    /// Real eigenvalues (1/s) of overdamped motion, ascending.
    pub real_roots_per_s: Vec<f64>,
}

/// Two frequencies this close (relative) are one repeated frequency: rounding, not physics,
/// tells them apart.
const REPEATED: f64 = 1e-9;

/// What repeated body modes mean, for people (the CLI's note, the page's).
pub const REPEATED_BODY_MODES: &str = "The two body modes are repeated (one frequency): any combination of them is a mode too, the front-end and rear-end motions (each centred over the other axle) among them; the pair listed is one choice of many.";

impl HalfCarModes {
    /// Whether the undamped body modes are named front-end and rear-end ([`END_MOTIONS`]).
    pub fn end_motions(&self) -> bool {
        self.undamped.iter().any(|m| m.mode == HalfCarMode::FrontEnd)
    }

    /// Whether the two undamped body modes share one frequency (dynamic index 1 on corners of
    /// equal frequency, the report-corners preset): then any combination of them is a mode too
    /// (a front-end and a rear-end motion, each centred over the other axle, among them), and
    /// the pair the solver returns (here pure heave and pure pitch, so bounce and pitch by their
    /// shapes) is one choice of many.
    pub fn repeated_body_modes(&self) -> bool {
        let body: Vec<f64> = self.undamped.iter().filter(|m| m.mode.is_body()).map(|m| m.omega_rad_s).collect();
        matches!(body.as_slice(), [a, b] if (a - b).abs() <= REPEATED * a.abs().max(b.abs()))
    }
}

/// The body's share of a shape's kinetic energy, and the front wheel's share of the wheels'.
fn shares(car: &HalfCar, mag2: [f64; 4]) -> (f64, f64) {
    let body = car.mass_kg * mag2[0] + car.pitch_inertia_kg_m2 * mag2[1];
    let (front, rear) = (car.front.unsprung_mass_kg * mag2[2], car.rear.unsprung_mass_kg * mag2[3]);
    (body / (body + front + rear), front / (front + rear).max(f64::MIN_POSITIVE))
}

/// Whether a shape with heave |z| and pitch |θ| has a centre worth naming: one within a
/// thousand wheelbases of the CG (|z/θ| < 1000 L). Farther out the mode is a heave (a
/// degenerate pair, as with dynamic index 1 on equal corners, mixes in rounding-level pitch).
fn heave_free(z: f64, theta: f64, car: &HalfCar) -> bool {
    theta * 1000.0 * car.wheelbase_m() > z
}

/// Names modes from their energy shares and nodes (`None`: no centre), in the modes' order.
fn name_modes(car: &HalfCar, modes: &[((f64, f64), Option<f64>)]) -> Vec<HalfCarMode> {
    let n = modes.len();
    // Body modes: the two with the largest body share of a complete set, else each with more
    // than half.
    let mut by_body: Vec<usize> = (0..n).collect();
    by_body.sort_by(|&i, &j| modes[j].0.0.total_cmp(&modes[i].0.0));
    let is_body: Vec<bool> =
        (0..n).map(|i| if n == 4 { by_body[..2].contains(&i) } else { modes[i].0.0 > 0.5 }).collect();
    let body: Vec<usize> = (0..n).filter(|&i| is_body[i]).collect();
    let wheels: Vec<usize> = (0..n).filter(|&i| !is_body[i]).collect();
    let mut names = vec![HalfCarMode::Bounce; n];
    match body.as_slice() {
        [i, j] => {
            // A tie (a repeated pair's two pure shapes) names the first pitch, as it always has.
            [names[*j], names[*i]] = body_mode_names([modes[*j].1, modes[*i].1]);
        }
        [i] => {
            // Alone: pitch if its centre lies within the wheelbase.
            let inside = modes[*i].1.is_some_and(|x| -car.cg_to_rear_m < x && x < car.cg_to_front_m);
            names[*i] = if inside { HalfCarMode::Pitch } else { HalfCarMode::Bounce };
        }
        _ => {}
    }
    match wheels.as_slice() {
        [i, j] => {
            let (front, rear) = if modes[*i].0.1 >= modes[*j].0.1 { (*i, *j) } else { (*j, *i) };
            names[front] = HalfCarMode::FrontWheelHop;
            names[rear] = HalfCarMode::RearWheelHop;
        }
        [i] => {
            names[*i] = if modes[*i].0.1 >= 0.5 { HalfCarMode::FrontWheelHop } else { HalfCarMode::RearWheelHop };
        }
        _ => {}
    }
    names
}

fn undamped_of(car: &HalfCar, modes: &[UndampedShape]) -> Vec<HalfCarUndamped> {
    let info: Vec<((f64, f64), Option<f64>)> = modes
        .iter()
        .map(|m| {
            let s = &m.shape;
            let node = heave_free(s[0].abs(), s[1].abs(), car).then(|| -s[0] / s[1]);
            (shares(car, core::array::from_fn(|i| s[i] * s[i])), node)
        })
        .collect();
    let names = name_modes(car, &info);
    modes
        .iter()
        .zip(names)
        .zip(info)
        .map(|((m, mode), (_, node))| HalfCarUndamped {
            mode,
            omega_rad_s: m.omega_rad_s,
            freq_hz: m.omega_rad_s / std::f64::consts::TAU,
            node_m: if mode.is_body() { node } else { None },
            shape: core::array::from_fn(|i| m.shape[i]),
        })
        .collect()
}

fn damped_of(car: &HalfCar, roots: &[DampedRoot]) -> Vec<HalfCarDamped> {
    let info: Vec<((f64, f64), Option<f64>)> = roots
        .iter()
        .map(|r| {
            let c: [Complex<f64>; 4] = core::array::from_fn(|i| Complex::new(r.shape[i].0, r.shape[i].1));
            let theta2 = c[1].norm_sqr();
            let node = heave_free(c[0].norm(), c[1].norm(), car).then(|| -(c[0] * c[1].conj()).re / theta2);
            (shares(car, c.map(|z| z.norm_sqr())), node)
        })
        .collect();
    let names = name_modes(car, &info);
    roots
        .iter()
        .zip(names)
        .zip(info)
        .map(|((r, mode), (_, node))| {
            let c: [Complex<f64>; 4] = core::array::from_fn(|i| Complex::new(r.shape[i].0, r.shape[i].1));
            HalfCarDamped {
                mode,
                eigenvalue_re: r.lambda.0,
                eigenvalue_im: r.lambda.1,
                omega_n_rad_s: r.omega_n_rad_s(),
                omega_d_rad_s: r.lambda.1,
                zeta: r.zeta(),
                least_motion_m: if mode.is_body() { node } else { None },
                shape_mag: c.map(|z| z.norm()),
                shape_phase_deg: c.map(|z| z.arg().to_degrees()),
            }
        })
        .collect()
}

/// The half car's undamped and damped modes, named.
pub fn half_car_modes(car: &HalfCar) -> HalfCarModes {
    // The speed only sets the rear input's delay, which no mode sees.
    let modes = crate::modal::modes(&frf_system(car, 1.0, 0.0));
    HalfCarModes {
        undamped: undamped_of(car, &modes.undamped),
        damped: damped_of(car, &modes.damped),
        real_roots_per_s: modes.real_roots_per_s,
    }
}

/// The undamped modes only (what the nonlinear run's step cap reads).
pub fn half_car_undamped(car: &HalfCar) -> Vec<HalfCarUndamped> {
    undamped_of(car, &crate::modal::undamped(&frf_system(car, 1.0, 0.0)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::half_car::presets::half_car_preset;
    use crate::quarter_car::{QuarterCar, analyse, linear::LinearModel};
    use crate::testutil::{close, close_printed};

    #[test]
    fn dynamic_index_one_gives_the_quarter_cars_modes_twice() {
        // The report's corner on both axles, Iy = M·a·b: two independent quarter cars of
        // Ms = M·b/L = 240 kg (docs/model.md's 8.65257 and 69.0679 rad/s, each twice).
        let car = half_car_preset("report-corners").expect("exists").input.car;
        let m = half_car_modes(&car);
        let omegas: Vec<f64> = m.undamped.iter().map(|u| u.omega_rad_s).collect();
        for (w, want) in omegas.iter().zip(["8.65257", "8.65257", "69.0679", "69.0679"]) {
            close_printed(*w, want, "ω");
        }
        let q = analyse(&LinearModel::from_car(&QuarterCar::report_car()));
        assert_eq!(m.damped.len(), 4);
        for (d, k) in m.damped.iter().zip([0, 0, 1, 1]) {
            close(d.omega_n_rad_s, q.damped[k].omega_n_rad_s, 1e-7, "ωn");
            close(d.zeta, q.damped[k].zeta, 1e-6, "ζ");
        }
        let mut names: Vec<HalfCarMode> = m.undamped.iter().map(|u| u.mode).collect();
        names.sort_by_key(|n| *n as u8);
        assert_eq!(
            names,
            [HalfCarMode::Bounce, HalfCarMode::Pitch, HalfCarMode::FrontWheelHop, HalfCarMode::RearWheelHop]
        );
        // The body's two modes are one repeated frequency: said (the lecturer's read: the
        // preset was said to put the centres over the axles, the solver returned heave and
        // pitch); a car with DI = 1 and ends of different frequency, and the default car, are not.
        assert!(m.repeated_body_modes());
        assert!(!half_car_modes(&HalfCar::default()).repeated_body_modes());
        let mut uneven = car;
        uneven.front.spring_rate_n_per_m *= 1.2;
        assert!(!half_car_modes(&uneven).repeated_body_modes());
    }

    #[test]
    fn balanced_ride_rates_decouple_the_body_alone_not_quite_the_four_degree_of_freedom_car() {
        // The lecturer's read: "a·Kf = b·Kr decouples" holds for the body on its ride rates;
        // in the 4-DOF model bounce still pitches a little (docs/model.md's figures).
        let jazar = HalfCar::default();
        let (a, b, kt) = (jazar.cg_to_front_m, jazar.cg_to_rear_m, jazar.rear.tire_rate_n_per_m);
        let ride = |ks: f64| ks * kt / (ks + kt);
        let theta_over_z = |ks_rear: f64| {
            let mut car = jazar;
            car.rear.spring_rate_n_per_m = ks_rear;
            let m = half_car_modes(&car);
            let bounce = m.undamped.iter().find(|u| u.mode == HalfCarMode::Bounce).expect("bounce");
            bounce.shape[1] / bounce.shape[0]
        };
        let target = a * ride(jazar.front.spring_rate_n_per_m) / b;
        let ks_ride = target * kt / (kt - target);
        let ks_spring = a * jazar.front.spring_rate_n_per_m / b;
        close(ks_ride, 9_501.19, 1e-6, "Ks,r for balanced ride rates");
        let (with_ride, with_spring) = (theta_over_z(ks_ride), theta_over_z(ks_spring));
        assert!(with_ride.abs() > 1e-5 && with_ride.abs() < 3e-4, "{with_ride}");
        close(with_spring, 0.001_971, 1e-3, "θ/z with the spring rates balanced");
    }

    #[test]
    fn the_default_car_has_bounce_pitch_and_two_wheel_hops_by_shape() {
        let car = HalfCar::default();
        let m = half_car_modes(&car);
        let find = |name: HalfCarMode| m.undamped.iter().find(|u| u.mode == name).expect("named once");
        let mut names: Vec<HalfCarMode> = m.undamped.iter().map(|u| u.mode).collect();
        names.sort_by_key(|n| *n as u8);
        assert_eq!(
            names,
            [HalfCarMode::Bounce, HalfCarMode::Pitch, HalfCarMode::FrontWheelHop, HalfCarMode::RearWheelHop]
        );
        // The pitch centre lies within the wheelbase, the bounce centre outside it.
        let (pitch, bounce) = (find(HalfCarMode::Pitch), find(HalfCarMode::Bounce));
        let node = |u: &HalfCarUndamped| u.node_m.expect("a body mode");
        assert!(-car.cg_to_rear_m < node(pitch) && node(pitch) < car.cg_to_front_m, "{}", node(pitch));
        assert!(node(bounce).abs() > car.wheelbase_m() / 2.0, "{}", node(bounce));
        // Each wheel hops near √((Ks + Kt)/Mu) on its own axle, the body nearly still: the
        // front's 10 + 200 kN/m on 53 kg, the rear's 13 + 200 kN/m on 76 kg (below the front's).
        for (name, c) in [(HalfCarMode::FrontWheelHop, &car.front), (HalfCarMode::RearWheelHop, &car.rear)] {
            let w = ((c.spring_rate_n_per_m + c.tire_rate_n_per_m) / c.unsprung_mass_kg).sqrt();
            close(find(name).omega_rad_s, w, 0.02, name.label());
            assert_eq!(find(name).node_m, None);
        }
        // Each damped mode is named as its undamped one (both lists ascend in frequency), and
        // damping lowers ωd below ωn.
        assert_eq!(m.damped.len(), 4);
        for (d, u) in m.damped.iter().zip(&m.undamped) {
            assert_eq!(d.mode, u.mode);
            assert!(d.omega_d_rad_s < d.omega_n_rad_s && d.zeta > 0.0);
            close(d.omega_n_rad_s, u.omega_rad_s, 0.1, "ωn near ω");
        }
    }

    #[test]
    fn a_damped_body_mode_has_a_point_of_least_motion_not_a_still_point() {
        // A lecturer's note: with z and θ out of phase no body point is still; the one given is
        // where |z + x·θ| is least (checked against a scan), and it still moves there.
        let car = HalfCar::default();
        for d in half_car_modes(&car).damped.iter().filter(|d| d.mode.is_body()) {
            let x0 = d.least_motion_m.expect("a body mode");
            let phase = (d.shape_phase_deg[0] - d.shape_phase_deg[1]).to_radians();
            let z = Complex::from_polar(d.shape_mag[0], phase);
            let theta = Complex::new(d.shape_mag[1], 0.0);
            let motion = |x: f64| (z + theta * x).norm();
            let scan = (-4000..=4000).map(|i| i as f64 * 1e-3).min_by(|a, b| motion(*a).total_cmp(&motion(*b)));
            assert!((scan.expect("a scan") - x0).abs() <= 1e-3, "{:?}: {x0}", d.mode);
            assert!(motion(x0) > 1e-3 * d.shape_mag[0].max(d.shape_mag[1]), "{:?} moves at {x0}", d.mode);
        }
    }

    #[test]
    fn undamped_frequencies_solve_the_characteristic_equation() {
        // det(K − ω²M) = 0 at each ω, by a 4×4 determinant written out independently
        // (cofactor expansion), relative to the product of the diagonal.
        let car = HalfCar::default();
        let (m, _, k) = super::super::linear::matrices(&car);
        for u in half_car_modes(&car).undamped {
            let w2 = u.omega_rad_s * u.omega_rad_s;
            let a: [[f64; 4]; 4] = core::array::from_fn(|i| core::array::from_fn(|j| k[i][j] - w2 * m[i][j]));
            let scale: f64 = (0..4).map(|i| k[i][i].abs()).product();
            assert!(det4(&a).abs() < 1e-9 * scale, "{:?}: det {}", u.mode, det4(&a));
        }
    }

    fn det3(a: [[f64; 3]; 3]) -> f64 {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    }

    fn det4(a: &[[f64; 4]; 4]) -> f64 {
        (0..4)
            .map(|j| {
                let minor: [[f64; 3]; 3] =
                    core::array::from_fn(|r| core::array::from_fn(|c| a[r + 1][if c < j { c } else { c + 1 }]));
                let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
                sign * a[0][j] * det3(minor)
            })
            .sum()
    }
}
