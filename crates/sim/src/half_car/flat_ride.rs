//! Flat ride: the body alone on each axle's ride rate (spring and tire in series,
//! KsKt/(Ks + Kt)), its two frequencies and centres of oscillation, each axle's ride frequency,
//! the dynamic index, and Olley's flat-ride rules checked against the car.
//!
//! ```text
//! body only:  M z̈ = −Kf (z + aθ) − Kr (z − bθ),   Iy θ̈ = −a Kf (z + aθ) + b Kr (z − bθ)
//!             M Iy ω⁴ − (M K22 + Iy K11) ω² + (K11 K22 − K12²) = 0,
//!             K11 = Kf + Kr,  K12 = a Kf − b Kr,  K22 = a² Kf + b² Kr,
//!             centre x = −z/θ = K12 / (K11 − ω² M)   (ahead of the CG)
//! ride frequencies:  ff = √(Kf / (M b/L)) / 2π,   fr = √(Kr / (M a/L)) / 2π
//! dynamic index:     DI = Iy / (M a b)   (1: each axle bounces on its own)
//! ```
//!
//! Olley's rules, as T. D. Gillespie, *Fundamentals of Vehicle Dynamics* (SAE 1992, ch. 5)
//! gives them from M. Olley's work of the 1930s: the front's ride frequency lower than the
//! rear's (about 30 % lower rate), so that the rear, which meets a bump L/V later, catches up
//! and the body bounces rather than pitches; the bounce and pitch frequencies close (Gillespie:
//! bounce under 1.2 × pitch; checked both ways, the higher under 1.2 × the lower); neither above
//! about 1.3 Hz. (His fourth, roll near pitch and bounce, has
//! no place in the pitch plane.)

use serde::Serialize;

use super::car::Axle;
use super::car::HalfCar;
use super::modal::{HalfCarMode, body_mode_names};

/// The two body-only modes of a body on two springs: (ω rad/s, centre ahead of the CG m or
/// `None` for pure heave), bounce first (the centre farther from the CG).
pub fn body_modes(m: f64, iy: f64, (a, b): (f64, f64), (kf, kr): (f64, f64)) -> [(f64, Option<f64>); 2] {
    let (k11, k12, k22) = (kf + kr, a * kf - b * kr, a * a * kf + b * b * kr);
    let (qa, qb, qc) = (m * iy, -(m * k22 + iy * k11), k11 * k22 - k12 * k12);
    let disc = (qb * qb - 4.0 * qa * qc).max(0.0).sqrt();
    // Both roots without cancellation: the small one as c/(the large one's numerator).
    let (hi, lo) = ((-qb + disc) / (2.0 * qa), 2.0 * qc / (-qb + disc));
    let centre = |w2: f64| {
        let d = k11 - w2 * m;
        // A pure heave (K12 = 0 and ω² = K11/M) has no centre; a pure pitch has it at the CG.
        if d == 0.0 || (k12 == 0.0 && (w2 * m - k11).abs() <= 1e-12 * k11) { None } else { Some(k12 / d) }
    };
    let modes = [lo, hi].map(|w2| (w2.max(0.0).sqrt(), centre(w2)));
    let far = |c: Option<f64>| c.map_or(f64::INFINITY, f64::abs);
    if far(modes[0].1) >= far(modes[1].1) { modes } else { [modes[1], modes[0]] }
}

/// One of Olley's rules checked against a car.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OlleyCheck {
    /// Key: `front_softer`, `bounce_near_pitch`, `below_1_3_hz`.
    pub rule: &'static str,
    /// The rule, in a sentence.
    pub statement: &'static str,
    /// The car's value.
    pub value: f64,
    /// The rule's limit (the value must be below it).
    pub limit: f64,
    /// Whether the car keeps the rule.
    pub holds: bool,
    /// What it means for the ride.
    pub meaning: &'static str,
}

/// The flat-ride analysis of a half car.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlatRide {
    /// The front's ride frequency √(Kf/(M b/L))/2π, Hz.
    pub front_ride_hz: f64,
    /// The rear's, √(Kr/(M a/L))/2π, Hz.
    pub rear_ride_hz: f64,
    /// Iy/(M a b).
    pub dynamic_index: f64,
    /// The body-only bounce and pitch frequencies, Hz, bounce first (the farther centre).
    pub body_hz: [f64; 2],
    /// Their centres of oscillation ahead of the CG, m (`None`: pure heave), bounce first.
    pub body_nodes_m: [Option<f64>; 2],
    /// Their names ([`body_mode_names`]: bounce and pitch, or front-end and rear-end motion).
    pub body_modes: [HalfCarMode; 2],
    /// The centres' product x₁·x₂ = −Iy/M, m² (exactly, for the body alone): the two centres
    /// lie on either side of the CG, straddling the radius of gyration √(Iy/M).
    pub centre_product_m2: f64,
    /// Olley's rules, checked.
    pub olley: Vec<OlleyCheck>,
}

/// Olley's limits.
const BOUNCE_OVER_PITCH_MAX: f64 = 1.2;
const BODY_FREQ_MAX_HZ: f64 = 1.3;

/// The flat-ride analysis of `car`.
pub fn flat_ride(car: &HalfCar) -> FlatRide {
    let tau = std::f64::consts::TAU;
    let (kf, kr) = (car.front.ride_rate_n_per_m(), car.rear.ride_rate_n_per_m());
    let ride_hz = |axle: Axle, k: f64| (k / car.axle_body_mass_kg(axle)).sqrt() / tau;
    let (front_ride_hz, rear_ride_hz) = (ride_hz(Axle::Front, kf), ride_hz(Axle::Rear, kr));
    let modes = body_modes(car.mass_kg, car.pitch_inertia_kg_m2, (car.cg_to_front_m, car.cg_to_rear_m), (kf, kr));
    let body_hz = modes.map(|(w, _)| w / tau);
    let close_ratio = body_hz[0].max(body_hz[1]) / body_hz[0].min(body_hz[1]);
    let olley = vec![
        OlleyCheck {
            rule: "front_softer",
            statement: "The front's ride frequency is lower than the rear's.",
            value: front_ride_hz / rear_ride_hz,
            limit: 1.0,
            holds: front_ride_hz < rear_ride_hz,
            meaning: "The rear wheel meets a bump one wheelbase later; on a stiffer rear its motion catches up \
                      with the front's, so the body bounces instead of pitching.",
        },
        OlleyCheck {
            rule: "bounce_near_pitch",
            statement: "The bounce and pitch frequencies are close: the higher under 1.2 times the lower.",
            value: close_ratio,
            limit: BOUNCE_OVER_PITCH_MAX,
            holds: close_ratio < BOUNCE_OVER_PITCH_MAX,
            meaning: "Close frequencies keep the two motions from beating against each other after a bump \
                      (Gillespie writes it one way, bounce under 1.2 × pitch; closeness asks it both ways).",
        },
        OlleyCheck {
            rule: "below_1_3_hz",
            statement: "Neither body frequency is above 1.3 Hz.",
            value: body_hz[0].max(body_hz[1]),
            limit: BODY_FREQ_MAX_HZ,
            holds: body_hz[0].max(body_hz[1]) < BODY_FREQ_MAX_HZ,
            meaning: "Soft enough that the body rides over the road instead of following it (a static deflection \
                      of some 150 mm).",
        },
    ];
    FlatRide {
        front_ride_hz,
        rear_ride_hz,
        dynamic_index: car.dynamic_index(),
        body_hz,
        body_nodes_m: modes.map(|(_, x)| x),
        body_modes: body_mode_names(modes.map(|(_, x)| x)),
        centre_product_m2: -car.pitch_inertia_kg_m2 / car.mass_kg,
        olley,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::{close, close_printed};

    #[test]
    fn raos_pitch_bounce_example() {
        // S. S. Rao, Mechanical Vibrations (the car of the pitch–bounce example): m 1000 kg,
        // J 810 kg·m², l1 1.0 m (front), l2 1.5 m, k1 18 kN/m, k2 22 kN/m: ω 5.8593 and
        // 9.4341 rad/s, centres 2.646 m behind and 0.306 m ahead of the CG (printed digits).
        let [bounce, pitch] = body_modes(1000.0, 810.0, (1.0, 1.5), (18_000.0, 22_000.0));
        close_printed(bounce.0, "5.8593", "bounce ω");
        close_printed(pitch.0, "9.4341", "pitch ω");
        close_printed(bounce.1.expect("a centre"), "-2.646", "bounce centre");
        close_printed(pitch.1.expect("a centre"), "0.306", "pitch centre");
    }

    #[test]
    fn balanced_moments_give_pure_heave_and_pitch() {
        // a Kf = b Kr: ω² = (Kf + Kr)/M with no centre, and (a²Kf + b²Kr)/Iy about the CG.
        let (m, iy, a, b, kf) = (500.0, 600.0, 1.5, 1.0, 20_000.0);
        let kr = a * kf / b;
        let [bounce, pitch] = body_modes(m, iy, (a, b), (kf, kr));
        close(bounce.0, ((kf + kr) / m).sqrt(), 1e-12, "heave");
        assert_eq!(bounce.1, None);
        close(pitch.0, ((a * a * kf + b * b * kr) / iy).sqrt(), 1e-12, "pitch");
        assert_eq!(pitch.1, Some(0.0));
    }

    #[test]
    fn dynamic_index_one_puts_the_centres_over_the_axles_at_the_ride_frequencies() {
        let car = crate::half_car::presets::half_car_preset("report-corners").expect("exists").input.car;
        let mut car = car;
        car.rear.spring_rate_n_per_m *= 1.3;
        let fr = flat_ride(&car);
        close(fr.dynamic_index, 1.0, 1e-15, "DI");
        let mut hz = fr.body_hz;
        hz.sort_by(f64::total_cmp);
        close(hz[0], fr.front_ride_hz, 1e-12, "front alone");
        close(hz[1], fr.rear_ride_hz, 1e-12, "rear alone");
        // The front's mode pivots about the rear axle and the other way round.
        let mut nodes = fr.body_nodes_m.map(|x| x.expect("centres"));
        nodes.sort_by(f64::total_cmp);
        close(nodes[0], -car.cg_to_rear_m, 1e-9, "rear axle");
        close(nodes[1], car.cg_to_front_m, 1e-9, "front axle");
    }

    #[test]
    fn olleys_rules_read_the_car() {
        let car = HalfCar::default();
        let fr = flat_ride(&car);
        // Jazar's car: front 10 kN/m on 420·1.47/2.87 kg, rear 13 kN/m on 420·1.4/2.87 kg.
        let kf: f64 = 10_000.0 * 200_000.0 / 210_000.0;
        close(fr.front_ride_hz, (kf / (420.0 * 1.47 / 2.87)).sqrt() / std::f64::consts::TAU, 1e-12, "ff");
        let rules: Vec<(&str, bool)> = fr.olley.iter().map(|o| (o.rule, o.holds)).collect();
        assert_eq!(rules[0], ("front_softer", fr.front_ride_hz < fr.rear_ride_hz));
        // A front stiffer than the rear breaks the first rule.
        let mut stiff_front = car;
        stiff_front.front.spring_rate_n_per_m = 30_000.0;
        let broken = flat_ride(&stiff_front);
        assert!(!broken.olley[0].holds && broken.olley[0].value > 1.0);
        assert!(!broken.olley[2].holds, "a 30 kN/m front is above 1.3 Hz");
    }

    #[test]
    fn olleys_second_rule_asks_closeness_both_ways() {
        // A lecturer's point: checked one way (bounce < 1.2 × pitch) Jazar's car (0.76) and Rao's
        // (0.62) passed with their pitch 31 % and 61 % above their bounce. Both ways they fail.
        let jazar = flat_ride(&HalfCar::default());
        close(jazar.olley[1].value, jazar.body_hz[1] / jazar.body_hz[0], 1e-15, "pitch over bounce");
        close_printed(jazar.olley[1].value, "1.315", "Jazar's pitch over bounce");
        assert!(!jazar.olley[1].holds);
        let [bounce, pitch] = body_modes(1000.0, 810.0, (1.0, 1.5), (18_000.0, 22_000.0));
        assert!(pitch.0 / bounce.0 > 1.6, "Rao's car: {}", pitch.0 / bounce.0);
        // A car whose frequencies are close keeps it: Jazar's with Iy 870 kg·m² (1.160).
        let near = flat_ride(&HalfCar { pitch_inertia_kg_m2: 870.0, ..HalfCar::default() });
        assert!(near.olley[1].holds && (near.olley[1].value - 1.160).abs() < 5e-4, "{}", near.olley[1].value);
        // One way round or the other alike: a heavy pitch inertia puts the pitch below the
        // bounce, and the rule reads bounce over pitch (Iy 2 000 kg·m²: bounce 1.23 × pitch).
        let heavy = flat_ride(&HalfCar { pitch_inertia_kg_m2: 2_000.0, ..HalfCar::default() });
        let (b, p) = (heavy.body_hz[0], heavy.body_hz[1]);
        assert!(b > p, "bounce {b} Hz above pitch {p} Hz");
        close(heavy.olley[1].value, b / p, 1e-15, "bounce over pitch");
        assert!(!heavy.olley[1].holds, "{}", heavy.olley[1].value);
    }

    #[test]
    fn near_dynamic_index_one_the_body_modes_are_the_front_and_rear_ends() {
        // A lecturer's figures on Jazar's car: at Iy = 870 kg·m² (DI 1.006) the centres are
        // −1.443 and +1.436 m, over the axles; between 870 and 900 kg·m² bounce and pitch (by the
        // nearer centre) swapped and the one-way ratio jumped 0.862 → 1.161. Named by the ends
        // that move, nothing swaps, and the both-ways ratio holds at 1.160–1.161.
        let at = |iy: f64| flat_ride(&HalfCar { pitch_inertia_kg_m2: iy, ..HalfCar::default() });
        let f = at(870.0);
        let mut centres = f.body_nodes_m.map(|x| x.expect("centres"));
        centres.sort_by(f64::total_cmp);
        close_printed(centres[0], "-1.443", "behind");
        close_printed(centres[1], "1.436", "ahead");
        close(centres[0] * centres[1], f.centre_product_m2, 1e-12, "x1·x2 = −Iy/M");
        close(f.centre_product_m2, -870.0 / 420.0, 1e-15, "−Iy/M");
        for iy in [860.0, 870.0, 880.0, 890.0, 900.0] {
            let f = at(iy);
            let named =
                |m: HalfCarMode| f.body_modes.iter().position(|n| *n == m).map(|i| (f.body_hz[i], f.body_nodes_m[i]));
            let (front, rear) =
                (named(HalfCarMode::FrontEnd).expect("front"), named(HalfCarMode::RearEnd).expect("rear"));
            assert!(front.1.is_some_and(|x| x < 0.0) && rear.1.is_some_and(|x| x > 0.0), "Iy {iy}");
            assert!(front.0 < rear.0, "Iy {iy}: the softer front moves at the lower frequency");
            assert!((f.olley[1].value - 1.1605).abs() < 7e-4, "Iy {iy}: {}", f.olley[1].value);
        }
        // Far from DI 1 the names are bounce and pitch (Jazar's own 0.636).
        assert_eq!(flat_ride(&HalfCar::default()).body_modes, [HalfCarMode::Bounce, HalfCarMode::Pitch]);
        // The four-degree-of-freedom car names its modes by the same rule.
        let car = HalfCar { pitch_inertia_kg_m2: 870.0, ..HalfCar::default() };
        let names: Vec<HalfCarMode> =
            crate::half_car::half_car_modes(&car).undamped.iter().map(|u| u.mode).filter(|m| m.is_body()).collect();
        assert_eq!(names, [HalfCarMode::FrontEnd, HalfCarMode::RearEnd]);
    }
}
