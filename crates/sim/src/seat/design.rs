//! The seat's design map: its suspension's stiffness and damping swept on a random road, each
//! design's SEAT % (comfort the seat adds or takes away) against its RMS travel (what it asks
//! of its end stops), the current design marked and the travel the end stops allow.
//!
//! The travel budget: an end stop a gap g from the static position is reached, for a Gaussian
//! travel of RMS σ, a share 2·(1 − Φ(g/σ)) of the time; σ = g/3 keeps it to 0.27 % (the 3σ rule),
//! so a design right of g/3 on the map spends a visible share of the ride on its stops.

use serde::{Deserialize, Serialize};

use super::car::SeatCar;
use super::random::spectral_rms;
use crate::iso8608::RoadClass;

/// The stiffness factors swept, × the current seat spring.
pub const SPRING_FACTORS: [f64; 5] = [0.5, 0.71, 1.0, 1.41, 2.0];

/// The damping swept, N·s/m (log-spaced, both ends included).
pub const DAMPING_SWEEP_N_S_PER_M: (f64, f64) = (100.0, 4000.0);

/// How many damping values per stiffness.
pub const DAMPING_POINTS: usize = 8;

/// One design of the map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SeatDesign {
    /// Its seat spring, N/m.
    pub spring_n_per_m: f64,
    /// Its seat damper, N·s/m.
    pub damping_n_s_per_m: f64,
    /// SEAT %.
    pub seat_value_percent: f64,
    /// RMS seat travel, m.
    pub travel_m: f64,
}

/// The design map of a seat car on a class of road at a speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeatDesignMap {
    /// One damping sweep per stiffness factor ([`SPRING_FACTORS`]), in that order.
    pub sweeps: Vec<Vec<SeatDesign>>,
    /// The current design.
    pub current: SeatDesign,
    /// The best SEAT % of the map within the travel budget (if any design keeps to it).
    pub best_within_budget: Option<SeatDesign>,
    /// The RMS travel the end stops allow (the smaller gap / 3), m; `None` without stops.
    pub travel_budget_m: Option<f64>,
}

/// A design's numbers.
fn design(car: &SeatCar, class: RoadClass, speed_m_per_s: f64, k: f64, c: f64) -> SeatDesign {
    let mut trial = *car;
    trial.seat.spring_n_per_m = k;
    trial.seat.damping_n_s_per_m = c;
    let r = spectral_rms(&trial, class, speed_m_per_s);
    SeatDesign {
        spring_n_per_m: k,
        damping_n_s_per_m: c,
        seat_value_percent: r.seat.seat_value_percent,
        travel_m: r.seat.travel_m,
    }
}

/// The damping values of a sweep.
pub fn damping_values() -> Vec<f64> {
    let (lo, hi) = DAMPING_SWEEP_N_S_PER_M;
    (0..DAMPING_POINTS).map(|i| lo * (hi / lo).powf(i as f64 / (DAMPING_POINTS - 1) as f64)).collect()
}

/// The map of `car` on a class-`class` road at V m/s.
pub fn design_map(car: &SeatCar, class: RoadClass, speed_m_per_s: f64) -> SeatDesignMap {
    let k0 = car.seat.spring_n_per_m;
    let cs = damping_values();
    let sweeps: Vec<Vec<SeatDesign>> = SPRING_FACTORS
        .iter()
        .map(|f| cs.iter().map(|c| design(car, class, speed_m_per_s, f * k0, *c)).collect())
        .collect();
    let gaps = [car.seat.stop_gap_compression_m, car.seat.stop_gap_rebound_m];
    let travel_budget_m = gaps.iter().flatten().copied().reduce(f64::min).map(|g| g / 3.0);
    let best_within_budget = travel_budget_m.and_then(|b| {
        sweeps
            .iter()
            .flatten()
            .filter(|d| d.travel_m <= b)
            .copied()
            .reduce(|a, d| if d.seat_value_percent < a.seat_value_percent { d } else { a })
    });
    SeatDesignMap {
        sweeps,
        current: design(car, class, speed_m_per_s, k0, car.seat.damping_n_s_per_m),
        best_within_budget,
        travel_budget_m,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_map_holds_the_current_design_and_trades_seat_value_for_travel() {
        let car = SeatCar::default();
        let map = design_map(&car, RoadClass::C, 20.0);
        assert_eq!(map.sweeps.len(), SPRING_FACTORS.len());
        // The current design is the factor-1 sweep's at the car's damping (the sweep's own
        // values are not the car's 800; its SEAT % is the random panel's).
        assert!((map.current.seat_value_percent - 70.33).abs() < 5e-3, "{}", map.current.seat_value_percent);
        // A softer seat isolates better (lower SEAT %) and travels more, at the same damping.
        let (soft, stiff) = (&map.sweeps[0][3], &map.sweeps[4][3]);
        assert!(soft.seat_value_percent < stiff.seat_value_percent && soft.travel_m > stiff.travel_m);
        // More damping: less travel.
        let s = &map.sweeps[2];
        assert!(s.windows(2).all(|w| w[1].travel_m < w[0].travel_m), "{s:?}");
        assert_eq!(map.travel_budget_m, None, "no stops, no budget");
        let mut stops = car;
        stops.seat.set_stops(true);
        let m = design_map(&stops, RoadClass::C, 20.0);
        let budget = m.travel_budget_m.expect("a budget");
        assert!((budget - 0.05 / 3.0).abs() < 1e-12);
        let best = m.best_within_budget.expect("some design keeps to it");
        assert!(best.travel_m <= budget);
        assert!(
            m.sweeps
                .iter()
                .flatten()
                .filter(|d| d.travel_m <= budget)
                .all(|d| d.seat_value_percent >= best.seat_value_percent)
        );
    }
}
