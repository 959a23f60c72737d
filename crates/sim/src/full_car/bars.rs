//! The anti-roll bars' trade: what roll stiffness costs over one-sided inputs.
//!
//! A bar resists only the difference of its axle's two travels, so it stiffens roll and leaves
//! heave and pitch alone. What a car wants it for, a small roll angle in a turn, this model has
//! no lateral force to show; what it costs, it shows: a stiffer bar passes more of a one-sided
//! bump, and of the left–right difference of a two-track road, into the body's roll, and the
//! seat off the centre line feels it. The trade is a sweep of the bars, each axle's as a
//! multiple r of its springs' own roll stiffness Ks·t²/2:
//!
//! ```text
//! K_φ = Σ_axles (Ks·t²/2 + k_arb),   k_arb = r · Ks·t²/2   (r = 0: no bar)
//! ```
//!
//! and, for each r, the peak roll over the bump test under the left wheels (the nonlinear run)
//! and the seat's Wk-weighted RMS on the random road (the spectral RMS): one point of the
//! trade each.

use serde::{Deserialize, Serialize};

use super::car::{FullCar, Side};
use super::coherence::Coherence;
use super::model::FullCarBumpInput;
use super::random::spectral_rms;
use crate::error::SimError;
use crate::iso8608::RoadClass;

/// The sweep's bar ratios r: no bar, then up to three times the springs' roll stiffness (this
/// app's range: from a bar that adds a quarter to one that gives three quarters of the roll
/// stiffness).
pub const BAR_RATIOS: [f64; 8] = [0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0];

/// The springs' own roll stiffness of each axle, N·m/rad: Ks·t²/2 (front, rear).
pub fn spring_roll_stiffness(car: &FullCar) -> (f64, f64) {
    let axle = |ks: f64, t: f64| ks * t * t / 2.0;
    (axle(car.front.spring_rate_n_per_m, car.track_front_m), axle(car.rear.spring_rate_n_per_m, car.track_rear_m))
}

/// The body's roll stiffness on its suspension, N·m/rad (the wheels held): the springs' and
/// the bars'.
pub fn roll_stiffness(car: &FullCar) -> f64 {
    let (f, r) = spring_roll_stiffness(car);
    f + r + car.arb_front_n_m_per_rad + car.arb_rear_n_m_per_rad
}

/// `car` with bars of ratio `r` at both axles.
pub fn with_bar_ratio(car: &FullCar, r: f64) -> FullCar {
    let (f, rear) = spring_roll_stiffness(car);
    FullCar { arb_front_n_m_per_rad: r * f, arb_rear_n_m_per_rad: r * rear, ..*car }
}

/// The road a point of the trade is judged on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TradeRoad {
    /// The random road's class.
    pub class: RoadClass,
    /// Its tracks' coherence.
    pub coherence: Coherence,
    /// The seat (x, y), m.
    pub seat: (f64, f64),
}

/// One car of the trade.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BarPoint {
    /// The front bar, N·m/rad.
    pub arb_front_n_m_per_rad: f64,
    /// The rear bar, N·m/rad.
    pub arb_rear_n_m_per_rad: f64,
    /// K_φ, N·m/rad.
    pub roll_stiffness_n_m_per_rad: f64,
    /// The peak |roll| over the bump under the left wheels, rad.
    pub peak_roll_rad: f64,
    /// The peak |roll acceleration| there, rad/s².
    pub peak_roll_accel_rad_s2: f64,
    /// The seat's Wk-weighted RMS acceleration on the random road, m/s².
    pub weighted_seat_accel_m_s2: f64,
    /// The RMS roll on the random road, rad.
    pub roll_rms_rad: f64,
}

/// The point of the trade of `input`'s car (its own bars), its bump under the left wheels
/// whatever side the test names, at the test's speed.
pub fn bar_point(input: &FullCarBumpInput, road: &TradeRoad) -> Result<BarPoint, SimError> {
    let car = input.car;
    let one_sided = FullCarBumpInput { car: FullCar { side: Side::Left, ..car }, ..*input };
    let run = crate::model::simulate(&one_sided)?;
    let rms = spectral_rms(&car, road.class, input.speed_m_per_s, road.coherence, road.seat);
    Ok(BarPoint {
        arb_front_n_m_per_rad: car.arb_front_n_m_per_rad,
        arb_rear_n_m_per_rad: car.arb_rear_n_m_per_rad,
        roll_stiffness_n_m_per_rad: roll_stiffness(&car),
        peak_roll_rad: run.metrics.peak_roll_rad,
        peak_roll_accel_rad_s2: run.metrics.peak_roll_accel_rad_s2,
        weighted_seat_accel_m_s2: rms.weighted_seat_accel_m_s2,
        roll_rms_rad: rms.roll_rad,
    })
}

/// The trade of `input`'s car over the bar ratios [`BAR_RATIOS`], in their order.
pub fn bar_trade(input: &FullCarBumpInput, road: &TradeRoad) -> Result<Vec<BarPoint>, SimError> {
    BAR_RATIOS
        .iter()
        .map(|&r| bar_point(&FullCarBumpInput { car: with_bar_ratio(&input.car, r), ..*input }, road))
        .collect()
}

/// The trade as CSV, a row per ratio of [`BAR_RATIOS`] (the page's download).
pub fn trade_csv(points: &[BarPoint]) -> String {
    let mut s = String::from(
        "r,arb_front_n_m_per_rad,arb_rear_n_m_per_rad,roll_stiffness_n_m_per_rad,peak_roll_rad,peak_roll_accel_rad_s2,weighted_seat_accel_m_s2,roll_rms_rad\n",
    );
    for (p, r) in points.iter().zip(BAR_RATIOS) {
        s.push_str(&format!(
            "{r},{},{},{},{},{},{},{}\n",
            p.arb_front_n_m_per_rad,
            p.arb_rear_n_m_per_rad,
            p.roll_stiffness_n_m_per_rad,
            p.peak_roll_rad,
            p.peak_roll_accel_rad_s2,
            p.weighted_seat_accel_m_s2,
            p.roll_rms_rad
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn road(coherence: Coherence) -> TradeRoad {
        TradeRoad { class: RoadClass::C, coherence, seat: (0.0, 0.35) }
    }

    #[test]
    fn the_roll_stiffness_is_the_assembled_stiffness_of_roll() {
        // Against the linear model's K matrix (its own assembly from the potential energy):
        // the roll row's diagonal, the wheels held.
        for r in [0.0, 0.5, 2.0] {
            let car = with_bar_ratio(&FullCar::default(), r);
            let k = crate::full_car::frf_system(&car, 20.0, crate::full_car::Input::InPhase, (0.0, 0.0)).k;
            assert!(
                (k[2][2] / roll_stiffness(&car) - 1.0).abs() < 1e-12,
                "r = {r}: {} vs {}",
                k[2][2],
                roll_stiffness(&car)
            );
        }
        let car = with_bar_ratio(&FullCar::default(), 1.0);
        let (f, rear) = spring_roll_stiffness(&car);
        assert!((roll_stiffness(&car) - 2.0 * (f + rear)).abs() < 1e-9);
    }

    #[test]
    fn identical_tracks_give_the_bars_nothing_to_do_on_the_road() {
        // γ = 1: the two tracks alike, no roll input, the bars never twist: the ride is the
        // same whatever the bars, and the car does not roll.
        let points = bar_trade(&FullCarBumpInput::default(), &road(Coherence::Identical)).expect("runs");
        let ride = points[0].weighted_seat_accel_m_s2;
        for p in &points {
            assert!((p.weighted_seat_accel_m_s2 / ride - 1.0).abs() < 1e-9, "{p:?}");
            assert!(p.roll_rms_rad < 1e-9 * ride, "{p:?}");
        }
    }

    #[test]
    fn stiffer_bars_cost_ride_and_roll_over_one_sided_inputs() {
        // A bump under the left wheels and a road whose tracks differ: each step of the bars
        // raises the roll frequency, so more of the left–right difference arrives as roll
        // acceleration and the off-centre seat's ride worsens with it; the bump's roll angle
        // grows too once the bars carry a quarter of the springs' roll stiffness.
        let points = bar_trade(&FullCarBumpInput::default(), &road(Coherence::Isotropic)).expect("runs");
        assert_eq!(points.len(), BAR_RATIOS.len());
        for w in points.windows(2) {
            assert!(w[1].roll_stiffness_n_m_per_rad > w[0].roll_stiffness_n_m_per_rad);
            assert!(w[1].weighted_seat_accel_m_s2 > w[0].weighted_seat_accel_m_s2, "{w:?}");
            assert!(w[1].peak_roll_accel_rad_s2 > w[0].peak_roll_accel_rad_s2, "{w:?}");
        }
        for w in points[1..].windows(2) {
            assert!(w[1].peak_roll_rad > w[0].peak_roll_rad, "{w:?}");
        }
        // A seat on the centre line feels no roll: there the bars change nothing of the ride.
        let centre = TradeRoad { seat: (0.0, 0.0), ..road(Coherence::Isotropic) };
        let on_axis = bar_trade(&FullCarBumpInput::default(), &centre).expect("runs");
        for p in &on_axis {
            let ride = on_axis[0].weighted_seat_accel_m_s2;
            assert!((p.weighted_seat_accel_m_s2 / ride - 1.0).abs() < 1e-9, "{p:?}");
        }
        let csv = trade_csv(&points);
        assert_eq!(csv.lines().count(), 1 + BAR_RATIOS.len());
        assert!(csv.lines().nth(1).is_some_and(|l| l.starts_with("0,0,0,")), "{csv}");
        // Each point is its car's: the bump's side does not matter to the caller.
        let input = FullCarBumpInput {
            car: FullCar { side: Side::Both, ..with_bar_ratio(&FullCar::default(), 1.0) },
            ..Default::default()
        };
        assert_eq!(bar_point(&input, &road(Coherence::Isotropic)).expect("runs"), points[4]);
    }
}
