//! The full car's charts: its bump charts, a table of descriptions drawn by the seam's trace
//! chart ([`crate::traces::model_chart`]: each corner's flights and stops shaded).

use crate::traces::{TraceChart, TraceLine};

const MM: f64 = 1e3;
const MRAD: f64 = 1e3;

/// The full car's bump charts (`qcar full-car plot bump --chart KEY`), in display order.
pub static BUMP_CHARTS: [TraceChart; 5] = [
    TraceChart::new(
        "body",
        "Heave, pitch and roll",
        "z (mm), θ and φ (mrad)",
        &[
            TraceLine::of("heave_m", "heave z (mm)", MM, 0),
            TraceLine::of("pitch_rad", "pitch θ (mrad)", MRAD, 1),
            TraceLine::of("roll_rad", "roll φ (mrad)", MRAD, 2),
        ],
    ),
    TraceChart::new(
        "body-accel",
        "Heave, pitch and roll acceleration",
        "z̈ (m/s²), θ̈ and φ̈ (rad/s²)",
        &[
            TraceLine::of("heave_accel_m_s2", "z̈ (m/s²)", 1.0, 0),
            TraceLine::of("pitch_accel_rad_s2", "θ̈ (rad/s²)", 1.0, 1),
            TraceLine::of("roll_accel_rad_s2", "φ̈ (rad/s²)", 1.0, 2),
        ],
    ),
    TraceChart::new(
        "travel",
        "Suspension travel at each corner (+ extension)",
        "travel (mm)",
        &[
            TraceLine::of("travel_fl_m", "front left", MM, 0),
            TraceLine::of("travel_fr_m", "front right", MM, 1),
            TraceLine::of("travel_rl_m", "rear left", MM, 2),
            TraceLine::of("travel_rr_m", "rear right", MM, 3),
        ],
    ),
    TraceChart::new(
        "tire-force",
        "Tire force at each corner",
        "Ft (N)",
        &[
            TraceLine::of("tire_force_fl_n", "front left", 1.0, 0),
            TraceLine::of("tire_force_fr_n", "front right", 1.0, 1),
            TraceLine::of("tire_force_rl_n", "rear left", 1.0, 2),
            TraceLine::of("tire_force_rr_n", "rear right", 1.0, 3),
        ],
    ),
    TraceChart::new(
        "bars",
        "The anti-roll bars' force on the body",
        "F (N)",
        &[TraceLine::of("bar_force_fl_n", "front left", 1.0, 0), TraceLine::of("bar_force_rl_n", "rear left", 1.0, 2)],
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_line_is_a_channel_of_the_full_car() {
        let keys: Vec<&str> = qcar_sim::full_car::system::CHANNELS.iter().map(|d| d.channel.key).collect();
        for c in &BUMP_CHARTS {
            for l in c.lines {
                assert!(keys.contains(&l.key), "{}: {}", c.key, l.key);
            }
        }
    }
}
