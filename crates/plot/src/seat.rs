//! The seat car's charts: its bump charts, a table of descriptions drawn by the seam's trace
//! chart ([`crate::traces::model_chart`]: the corner's and the seat's end stops shaded), and the
//! transmissibility chart: the seat's |a_seat/a_floor| and the occupant's seat-to-head
//! transmissibility beside ISO 5982's measured body (dashed, within the standard's domain).

use qcar_sim::Frf;
use qcar_sim::seat::design::{SPRING_FACTORS, SeatDesign, SeatDesignMap};
use qcar_sim::seat::export::iso5982_target;

use crate::chart::{Axis, Chart, Dot, Marker, Series};
use crate::ticks::{format_number, format_sig};
use crate::traces::{Trace, TraceChart, TraceLine};

const MM: f64 = 1e3;

/// The seat car's bump charts (`qcar seat plot bump --chart KEY`), in display order.
pub static BUMP_CHARTS: [TraceChart; 6] = [
    TraceChart::new(
        "accel",
        "Floor, seat and head acceleration",
        "m/s²",
        &[
            TraceLine::of("sprung_accel_m_s2", "floor z̈s", 1.0, 0),
            TraceLine::of("seat_accel_m_s2", "seat z̈t", 1.0, 1),
            TraceLine::of("head_accel_m_s2", "head", 1.0, 2),
        ],
    ),
    TraceChart::new(
        "weighted",
        "Wk-weighted floor and seat acceleration (ISO 2631-1)",
        "a_w (m/s²)",
        &[
            TraceLine::of("sprung_accel_m_s2", "floor, Wk", 1.0, 0).made(Trace::Weighted),
            TraceLine::of("seat_accel_m_s2", "seat, Wk", 1.0, 1).made(Trace::Weighted),
        ],
    ),
    TraceChart::new(
        "seat-travel",
        "Seat travel (+ extension)",
        "travel (mm)",
        &[TraceLine::of("seat_travel_m", "seat travel zt − zs", MM, 1)],
    ),
    TraceChart::new(
        "seat-stop",
        "The seat's end stops' force",
        "F_stop (N)",
        &[TraceLine::of("seat_stop_force_n", "seat end stops", 1.0, 4)],
    ),
    TraceChart::new(
        "displacement",
        "Road, floor, seat and head",
        "Displacement (mm)",
        &[
            TraceLine::of("z0_m", "road z0", MM, 6).current_only(),
            TraceLine::of("zs_m", "floor zs", MM, 0),
            TraceLine::of("zt_m", "seat zt", MM, 1),
            TraceLine::of("head_m", "head", MM, 2),
        ],
    ),
    TraceChart::new("tire-force", "Tire force", "Ft (N)", &[TraceLine::of("tire_force_n", "Ft", 1.0, 0)]),
];

/// The transmissibility chart: `|a_seat/a_floor|` and the STHT `|a_head/a_seat|` over the
/// response's grid, ISO 5982's target dashed beside the STHT (only for an occupant with a body:
/// a rigid one's STHT is 1), the modes marked.
pub fn transmissibility_chart(frf: &Frf, with_body: bool, marks: &[(String, f64)]) -> Chart {
    let curve = |key: &str, label: &str, color: usize| {
        frf.curve(key).map(|c| Series {
            label: label.to_string(),
            points: frf.freq_hz.iter().copied().zip(c.mag.iter().copied()).collect(),
            color,
            dashed: false,
        })
    };
    let mut series: Vec<Series> = curve("seat_transmissibility", "seat |a_seat/a_floor|", 1).into_iter().collect();
    if with_body {
        series.extend(curve("stht", "seat-to-head |a_head/a_seat|", 2));
        series.push(Series {
            label: "ISO 5982 seated body (Annex C)".into(),
            points: iso5982_target(&frf.freq_hz),
            color: 2,
            dashed: true,
        });
    }
    Chart {
        title: "Transmissibility".into(),
        x: Axis { label: "Frequency (Hz)".into(), log: true, range: None },
        y: Axis { label: "|H| (1)".into(), log: true, range: None },
        series,
        markers: marks.iter().map(|(label, f)| Marker { x: *f, label: label.clone() }).collect(),
        bands: Vec::new(),
        dots: Vec::new(),
    }
}

/// The seat's design map: SEAT % against RMS seat travel (mm), one line per seat stiffness as
/// the damping sweeps, the current design and the best within the end stops' budget as dots,
/// the budget (the smaller gap / 3) as a marked line; `baseline` adds a pinned design's dot.
pub fn design_map_chart(map: &SeatDesignMap, baseline: Option<&SeatDesign>) -> Chart {
    let mm = |d: &SeatDesign| d.travel_m * 1e3;
    let series = map
        .sweeps
        .iter()
        .zip(SPRING_FACTORS)
        .enumerate()
        .map(|(i, (sweep, f))| Series {
            label: format!(
                "k_seat {} N/m{}",
                format_sig(sweep.first().map_or(0.0, |d| d.spring_n_per_m), 3),
                if f == 1.0 { " (this seat's)" } else { "" }
            ),
            points: sweep.iter().map(|d| (mm(d), d.seat_value_percent)).collect(),
            color: [3, 4, 1, 2, 0][i % 5],
            dashed: f != 1.0,
        })
        .collect();
    let dot = |d: &SeatDesign, what: &str, color| Dot {
        x: mm(d),
        y: d.seat_value_percent,
        label: format!(
            "{what} {} N/m, {} N·s/m: {} %",
            format_sig(d.spring_n_per_m, 3),
            format_sig(d.damping_n_s_per_m, 3),
            format_sig(d.seat_value_percent, 3)
        ),
        color,
    };
    let mut dots = vec![dot(&map.current, "this seat", 6)];
    dots.extend(map.best_within_budget.as_ref().map(|b| dot(b, "best within the stops", 2)));
    dots.extend(baseline.map(|b| dot(b, "pinned", 5)));
    let markers = map
        .travel_budget_m
        .map(|b| Marker {
            x: b * 1e3,
            label: format!("stops' budget: gap/3 = {} mm", format_number((b * 1e4).round() / 10.0)),
        })
        .into_iter()
        .collect();
    Chart {
        title: "Seat design map: SEAT % against seat travel as its damping sweeps".into(),
        x: Axis { label: "RMS seat travel (mm)".into(), log: false, range: None },
        y: Axis { label: "SEAT % (100 · a_w,seat / a_w,floor)".into(), log: false, range: None },
        series,
        markers,
        bands: Vec::new(),
        dots,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use qcar_sim::seat::{SeatCar, SeatOutput};
    use qcar_sim::{BumpTest, FrequencyGrid, model};

    #[test]
    fn every_bump_chart_finds_its_channels() {
        let test = BumpTest::<SeatCar>::default();
        let r = model::simulate(&test).expect("runs");
        let traces = r.traces(&test);
        for spec in &BUMP_CHARTS {
            let c = crate::traces::model_chart::<SeatCar>(spec, &r.events, &traces, None, &Default::default());
            assert!(!c.series.is_empty() && !c.title.contains("no output channel"), "{}: {}", spec.key, c.title);
        }
    }

    #[test]
    fn the_transmissibility_chart_draws_the_standards_body_beside_the_occupants() {
        let car = SeatCar { occupant: qcar_sim::seat::OccupantKind::Giacomin, ..SeatCar::default() };
        let frf = qcar_sim::seat::export::frequency_response_of(&car, &FrequencyGrid::default_hz());
        let c = transmissibility_chart(&frf, true, &[]);
        assert_eq!(c.series.len(), 3);
        let target = &c.series[2];
        assert!(target.dashed && target.points.iter().all(|(f, _)| (0.5..=20.0).contains(f)));
        // The rigid occupant: the seat's curve only.
        assert_eq!(transmissibility_chart(&frf, false, &[]).series.len(), 1);
        assert_eq!(SeatOutput::ALL.len() + 2, frf.curves.len());
    }

    #[test]
    fn the_design_map_has_a_line_per_stiffness_and_marks_the_budget() {
        let mut car = SeatCar::default();
        car.seat.set_stops(true);
        let map = qcar_sim::seat::design::design_map(&car, qcar_sim::iso8608::RoadClass::C, 20.0);
        let c = design_map_chart(&map, None);
        assert_eq!(c.series.len(), SPRING_FACTORS.len());
        assert_eq!(c.series.iter().filter(|s| !s.dashed).count(), 1, "this seat's stiffness drawn solid");
        assert_eq!(c.markers.len(), 1);
        assert!((c.markers[0].x - 50.0 / 3.0).abs() < 1e-9);
        assert_eq!(c.dots.len(), 2, "this seat and the best within the stops");
    }
}
