//! The half car's charts: its bump charts, each a description drawn by the seam's trace chart
//! ([`crate::traces`]: front and rear together, each axle's flights shaded); its frequency
//! response is the seam's [`crate::frf::curves_chart`].

use qcar_sim::Traces;
use qcar_sim::half_car::{HalfCar, HalfCarResponse};

use crate::chart::Chart;
use crate::designs::DesignNames;
use crate::traces::{TraceChart, TraceLine, model_chart};

/// Which half-car bump chart.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HalfCarBumpChart {
    /// The road under each wheel, the body above each axle and the heave (mm).
    Displacement,
    /// Pitch θ (mrad, nose up).
    Pitch,
    /// Body acceleration above each axle and at the CG (m/s²).
    BodyAccel,
    /// Each wheel's acceleration (m/s²).
    WheelAccel,
    /// Each axle's suspension travel (mm).
    Travel,
    /// Each tire's force (N).
    TireForce,
}

const MM: f64 = 1e3;

impl HalfCarBumpChart {
    /// All, in display order.
    pub const ALL: [HalfCarBumpChart; 6] = [
        HalfCarBumpChart::Displacement,
        HalfCarBumpChart::Pitch,
        HalfCarBumpChart::BodyAccel,
        HalfCarBumpChart::WheelAccel,
        HalfCarBumpChart::Travel,
        HalfCarBumpChart::TireForce,
    ];

    /// The chart's description: its title, axis and lines by channel (front in colour 0, rear in 1).
    pub fn spec(self) -> &'static TraceChart {
        static DISPLACEMENT: TraceChart = TraceChart::new(
            "displacement",
            "Road and body displacements",
            "Displacement (mm)",
            &[
                TraceLine::of("z0_front_m", "road, front wheel", MM, 6).current_only(),
                TraceLine::of("z0_rear_m", "road, rear wheel", MM, 6).current_only().dashed(),
                TraceLine::of("body_front_m", "body above axle, front", MM, 0),
                TraceLine::of("body_rear_m", "body above axle, rear", MM, 1),
                TraceLine::of("heave_m", "heave z", MM, 2),
            ],
        );
        static PITCH: TraceChart =
            TraceChart::new("pitch", "Pitch (nose up)", "θ (mrad)", &[TraceLine::of("pitch_rad", "θ", MM, 2)]);
        static BODY: TraceChart = TraceChart::new(
            "body-accel",
            "Body acceleration",
            "m/s²",
            &[
                TraceLine::of("body_accel_front_m_s2", "above axle, front", 1.0, 0),
                TraceLine::of("body_accel_rear_m_s2", "above axle, rear", 1.0, 1),
                TraceLine::of("heave_accel_m_s2", "heave z̈ (CG)", 1.0, 2),
            ],
        );
        static WHEEL: TraceChart = TraceChart::new(
            "wheel-accel",
            "Wheel acceleration",
            "z̈u (m/s²)",
            &[
                TraceLine::of("unsprung_accel_front_m_s2", "wheel, front", 1.0, 0),
                TraceLine::of("unsprung_accel_rear_m_s2", "wheel, rear", 1.0, 1),
            ],
        );
        static TRAVEL: TraceChart = TraceChart::new(
            "travel",
            "Suspension travel (+ extension)",
            "travel (mm)",
            &[
                TraceLine::of("travel_front_m", "travel, front", MM, 0),
                TraceLine::of("travel_rear_m", "travel, rear", MM, 1),
            ],
        );
        static TIRE: TraceChart = TraceChart::new(
            "tire-force",
            "Tire force",
            "Ft (N)",
            &[
                TraceLine::of("tire_force_front_n", "Ft, front", 1.0, 0),
                TraceLine::of("tire_force_rear_n", "Ft, rear", 1.0, 1),
            ],
        );
        match self {
            HalfCarBumpChart::Displacement => &DISPLACEMENT,
            HalfCarBumpChart::Pitch => &PITCH,
            HalfCarBumpChart::BodyAccel => &BODY,
            HalfCarBumpChart::WheelAccel => &WHEEL,
            HalfCarBumpChart::Travel => &TRAVEL,
            HalfCarBumpChart::TireForce => &TIRE,
        }
    }

    /// Short key (CLI `--chart`, DOM ids, file names).
    pub fn key(self) -> &'static str {
        self.spec().key
    }

    /// Looks a chart up by its key.
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.key() == key)
    }
}

/// One half-car bump chart.
pub fn half_car_bump_chart(which: HalfCarBumpChart, r: &HalfCarResponse, s: &Traces) -> Chart {
    half_car_bump_chart_with(which, r, s, None, &DesignNames::default())
}

/// [`half_car_bump_chart`] with a pinned design's run (`baseline`: its traces) dashed beside
/// each line but the road's, the legend naming both designs by `names` (the seam's convention).
pub fn half_car_bump_chart_with(
    which: HalfCarBumpChart,
    r: &HalfCarResponse,
    s: &Traces,
    baseline: Option<&Traces>,
    names: &DesignNames,
) -> Chart {
    model_chart::<HalfCar>(which.spec(), &r.events, s, baseline, names)
}

#[cfg(test)]
mod tests {
    use super::*;
    use qcar_sim::half_car::{self, HalfCarBumpInput};

    #[test]
    fn every_chart_has_its_series_and_the_flights_of_both_axles() {
        let input = HalfCarBumpInput {
            car: half_car::half_car_preset("report-corners").expect("a preset").input.car,
            ..HalfCarBumpInput::default()
        };
        let r = half_car::simulate(&input).expect("runs");
        let traces = r.traces(&input);
        for which in HalfCarBumpChart::ALL {
            let c = half_car_bump_chart(which, &r, &traces);
            assert!(!c.series.is_empty() && c.series.iter().all(|s| s.points.len() > 100), "{which:?}");
            assert_eq!(HalfCarBumpChart::from_key(which.key()), Some(which));
        }
        // The report's corner lifts off once on each axle: two shaded flights, two markers.
        let c = half_car_bump_chart(HalfCarBumpChart::TireForce, &r, &traces);
        assert_eq!(c.bands.iter().filter(|b| b.kind == crate::chart::BandKind::Airborne).count(), 2);
        assert_eq!(c.markers.len(), 2);
    }
}
