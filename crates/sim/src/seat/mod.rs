//! The driver's seat: the quarter car (its corner exactly) with, on its body (the floor), a seat
//! on its suspension (spring, damper, end stops with the corner's stop law) and on the seat an
//! occupant (rigid, a one-mass seated body, or lumped masses from a table).
//!
//! - [`car`]: the table and the car; [`occupant`]: the occupant's models.
//! - [`linear`]: M, C, K for the frequency, modal and random-road analyses; [`modal`]: the modes
//!   by their shapes; [`random`]: the RMS on a random road and SEAT %; [`design`]: the seat's
//!   design map (its stiffness and damping swept).
//! - [`system`]: the nonlinear model (the corner, the seat's end stops: an element with its own
//!   events); [`model`]: the seat car as a `Model` (its table, presets, metrics); [`shocks`]:
//!   VDV, SEAT(VDV) and the spinal dose of a run; [`export`]: its data sets' keys.
//!
//! Coordinates from static equilibrium, up positive: floor zs, wheel zu, seat zt, occupant
//! masses zo1 … zon. The body mass Ms excludes the seat and the occupant.

pub mod car;
pub mod design;
pub mod exercise;
pub mod export;
pub mod linear;
pub mod modal;
pub mod model;
pub mod occupant;
pub mod presets;
pub mod random;
pub mod shocks;
pub mod system;

pub use car::{SEAT_PARAMS, Seat, SeatCar, SeatParam};
pub use linear::{SeatOutput, system};
pub use modal::{SeatMode, SeatModes, seat_modes};
pub use model::{SeatBumpInput, SeatMetrics, SeatRunMetrics};
pub use occupant::{Lumped, OccupantKind};
pub use random::{SeatRms, SeatSpectralRms, spectral_rms};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::iso8608::RoadClass;
    use crate::quarter_car::{LinearModel, QuarterCar};

    /// The report car (Cs 500) with a 15 kg seat, k_seat 20 kN/m, c_seat 800 N·s/m and a rigid
    /// 75 kg occupant: the spec's public check.
    fn check_car() -> SeatCar {
        SeatCar::default()
    }

    #[test]
    fn the_report_car_with_its_seat_has_the_published_frequencies_and_seat_value() {
        // Undamped 1.1303, 2.8904, 10.9927 Hz; on class C at 20 m/s, SEAT 70.33 % (4 and 2 decimals).
        let m = seat_modes(&check_car());
        let f: Vec<f64> = m.undamped.iter().map(|u| u.freq_hz).collect();
        assert_eq!(f.len(), 3, "{f:?}");
        for (got, want) in f.iter().zip([1.1303, 2.8904, 10.9927]) {
            assert!((got - want).abs() < 5e-5, "{got} vs {want}");
        }
        let names: Vec<SeatMode> = m.undamped.iter().map(|u| u.mode).collect();
        assert_eq!(names, [SeatMode::BodyBounce, SeatMode::SeatBounce, SeatMode::WheelHop]);
        let r = spectral_rms(&check_car(), RoadClass::C, 20.0);
        assert!((r.seat.seat_value_percent - 70.33).abs() < 5e-3, "{}", r.seat.seat_value_percent);
    }

    #[test]
    fn a_rigid_seat_is_the_quarter_car_with_the_added_mass() {
        // A seat bolted to the floor moves with it: the car's modes are the quarter car's with
        // Ms + m_seat + m_occupant, and SEAT is 100 % (a spring far beyond the table's, set
        // directly: the seat's own mode goes far above the Wk band).
        let mut car = check_car();
        car.seat.spring_n_per_m = 1e10;
        let heavy = QuarterCar { sprung_mass_kg: 240.0 + 15.0 + 75.0, ..car.car };
        let qc = crate::quarter_car::analyse(&LinearModel::from_car(&heavy));
        let m = seat_modes(&car);
        let body = m.undamped.iter().find(|u| u.mode == SeatMode::BodyBounce).expect("body bounce");
        assert!(
            (body.freq_hz / qc.undamped[0].freq_hz - 1.0).abs() < 2e-3,
            "{} vs {}",
            body.freq_hz,
            qc.undamped[0].freq_hz
        );
        let r = spectral_rms(&car, RoadClass::C, 20.0);
        assert!((r.seat.seat_value_percent - 100.0).abs() < 0.05, "{}", r.seat.seat_value_percent);
        let q = crate::random_road::spectral_rms(&LinearModel::from_car(&heavy), RoadClass::C, 20.0);
        assert!((r.floor.weighted_sprung_accel_m_s2 / q.weighted_sprung_accel_m_s2 - 1.0).abs() < 5e-3);
    }

    #[test]
    fn a_stiffly_linked_occupant_is_the_rigid_one() {
        // The one-mass body on a very stiff link moves with the seat: the rigid occupant's
        // numbers (to the link's compliance).
        let mut stiff = check_car();
        stiff.occupant = OccupantKind::Table;
        let mut l = Lumped::rigid(25.0);
        l.masses_kg[0] = 50.0;
        l.n = 1;
        l.links[0] = occupant::Link { i: 0, j: None, k_n_per_m: 1e9, c_n_s_per_m: 0.0 };
        l.n_links = 1;
        stiff.table = l;
        let (a, b) = (seat_modes(&check_car()), seat_modes(&stiff));
        for (x, y) in a.undamped.iter().zip(&b.undamped) {
            assert!((x.freq_hz / y.freq_hz - 1.0).abs() < 1e-5, "{} vs {}", x.freq_hz, y.freq_hz);
        }
        let (ra, rb) = (spectral_rms(&check_car(), RoadClass::C, 20.0), spectral_rms(&stiff, RoadClass::C, 20.0));
        assert!((ra.seat.seat_value_percent / rb.seat.seat_value_percent - 1.0).abs() < 1e-4);
        assert_eq!(b.undamped.len(), 4, "the stiff link's own mode stays, far above");
    }
}

#[cfg(test)]
mod run_tests;
