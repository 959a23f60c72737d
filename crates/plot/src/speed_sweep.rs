//! The half car's speed sweep: the motion one bump leaves once the rear wheel has passed it
//! (the largest heave, mm, and pitch, mrad, from then on) against the speed, the null speeds
//! marked (`qcar_sim::half_car::speed_sweep`).

use qcar_sim::half_car::speed_sweep::SpeedSweep;

use crate::chart::{Axis, Chart, Marker, Series};
use crate::ticks::format_sig;

/// Builds the chart of a sweep.
pub fn speed_sweep_chart(s: &SpeedSweep) -> Chart {
    let kmh = |v: f64| v * 3.6;
    let line = |label: &str, color: usize, f: &dyn Fn(&qcar_sim::half_car::speed_sweep::SweepPoint) -> f64| Series {
        label: label.into(),
        points: s.points.iter().map(|p| (kmh(p.speed_m_per_s), f(p))).collect(),
        color,
        dashed: false,
    };
    let mut markers: Vec<Marker> = s
        .bounce_null_speeds_m_per_s
        .iter()
        .map(|v| Marker { x: kmh(*v), label: format!("bounce null {} km/h", format_sig(kmh(*v), 3)) })
        .collect();
    markers.extend(
        s.pitch_null_speeds_m_per_s
            .iter()
            .map(|v| Marker { x: kmh(*v), label: format!("pitch null {} km/h", format_sig(kmh(*v), 3)) }),
    );
    Chart {
        title: "Motion left after the bump, against speed".into(),
        x: Axis { label: "Speed V (km/h)".into(), log: false, range: None },
        y: Axis { label: "Largest after the rear wheel: heave (mm), pitch (mrad)".into(), log: false, range: None },
        series: vec![
            line("heave z (mm)", 0, &|p| p.residual_heave_m * 1e3),
            line("pitch θ (mrad)", 1, &|p| p.residual_pitch_rad * 1e3),
        ],
        markers,
        bands: Vec::new(),
        dots: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use qcar_sim::SolverSettings;
    use qcar_sim::half_car::HalfCarBumpInput;
    use qcar_sim::half_car::speed_sweep::{SWEEP_SPEEDS_M_S, speed_sweep, speeds};

    #[test]
    fn two_curves_and_the_null_speeds_marked() {
        let s = speed_sweep(&HalfCarBumpInput::default(), &speeds(SWEEP_SPEEDS_M_S, 4), &SolverSettings::default())
            .expect("runs");
        let c = speed_sweep_chart(&s);
        assert_eq!(c.series.len(), 2);
        assert_eq!(c.series[1].points[0], (7.2, s.points[0].residual_pitch_rad * 1e3));
        assert_eq!(c.markers.len(), s.bounce_null_speeds_m_per_s.len() + s.pitch_null_speeds_m_per_s.len());
        assert!(c.markers[0].label.starts_with("bounce null 23.0 km/h"), "{}", c.markers[0].label);
    }
}
