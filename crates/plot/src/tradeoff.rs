//! The trade-off chart: comfort (Wk-weighted RMS body acceleration) against road holding (RMS
//! dynamic tire load over the static load) for each control law as its coefficient sweeps
//! (`qcar_sim::control::tradeoff`), with the car as it is (passive) and the chosen law's design
//! marked.

use qcar_sim::control::Law;
use qcar_sim::control::tradeoff::{Front, TradeoffPoint};

use crate::chart::{Axis, Chart, Dot, Series};
use crate::ticks::format_sig;

/// The swept coefficient of a front, in words, from its first to its last value.
fn sweep_label(f: &Front) -> String {
    let (first, last) = match (f.points.first(), f.points.last()) {
        (Some(a), Some(b)) => (a.value, b.value),
        _ => return f.label(),
    };
    let what = match f.law {
        Law::Passive => "Cs",
        Law::SkyhookIdeal => "c_sky",
        Law::GroundhookIdeal => "c_ground",
        Law::HybridIdeal => "α",
        Law::Lqr => "q_tire",
        Law::Skyhook | Law::Groundhook | Law::SkyhookOnOff | Law::Add => "c",
    };
    let beyond = match f.unstable.iter().copied().reduce(f64::min) {
        Some(u) => format!(" (unstable from {})", format_sig(u, 2)),
        None => String::new(),
    };
    format!("{}, {what} {} → {}{beyond}", f.label(), format_sig(first, 2), format_sig(last, 2))
}

/// Builds the chart from the fronts; `passive` is the car as it is, `chosen` the chosen law's
/// design, `pinned` a pinned design (each a dot).
pub fn tradeoff_chart(
    fronts: &[Front],
    passive: &TradeoffPoint,
    chosen: Option<(Law, &TradeoffPoint)>,
    pinned: Option<(Law, &TradeoffPoint)>,
) -> Chart {
    let series = fronts
        .iter()
        .enumerate()
        .map(|(i, f)| Series {
            label: sweep_label(f),
            points: f.points.iter().map(|p| (p.dynamic_tire_load_ratio, p.weighted_sprung_accel_m_s2)).collect(),
            // The Wk-weighted LQR in the LQR's colour, dashed as the passive car's.
            color: if f.wk_weighted_cost { fronts.iter().position(|g| g.law == f.law).unwrap_or(i) } else { i },
            dashed: f.law == Law::Passive || f.wk_weighted_cost,
        })
        .collect();
    let dot = |p: &TradeoffPoint, label: String, color: usize| Dot {
        x: p.dynamic_tire_load_ratio,
        y: p.weighted_sprung_accel_m_s2,
        label,
        color,
    };
    let mut dots =
        vec![dot(passive, format!("this car, passive (travel {} mm)", format_sig(passive.travel_m * 1e3, 3)), 6)];
    if let Some((law, p)) = chosen {
        let color = fronts.iter().position(|f| f.law == law).unwrap_or(6);
        dots.push(dot(p, format!("{} (travel {} mm)", law.label(), format_sig(p.travel_m * 1e3, 3)), color));
    }
    if let Some((law, p)) = pinned {
        dots.push(dot(p, format!("pinned: {} (travel {} mm)", law.label(), format_sig(p.travel_m * 1e3, 3)), 5));
    }
    // The axes span the passive car's front (with room): the extremes of a strong groundhook or
    // an LQR that ignores comfort run far off it and would squash the region a designer reads.
    let passive_front = fronts.iter().find(|f| f.law == Law::Passive).map(|f| f.points.as_slice()).unwrap_or(&[]);
    let top = |key: fn(&TradeoffPoint) -> f64| passive_front.iter().map(key).fold(0.0, f64::max);
    let (x_max, y_max) = (top(|p| p.dynamic_tire_load_ratio), top(|p| p.weighted_sprung_accel_m_s2));
    let range = |m: f64, k: f64| (m > 0.0).then_some((0.0, k * m));
    Chart {
        title: "Control: comfort vs road holding".into(),
        x: Axis { label: "Road holding: RMS dynamic / static tire load".into(), log: false, range: range(x_max, 1.3) },
        y: Axis { label: "Comfort: Wk-weighted z̈s RMS (m/s²)".into(), log: false, range: range(y_max, 1.15) },
        series,
        markers: Vec::new(),
        bands: Vec::new(),
        dots,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use qcar_sim::control::{Control, tradeoff};
    use qcar_sim::iso8608::RoadClass;
    use qcar_sim::quarter_car::{LinearModel, QuarterCar};

    #[test]
    fn a_series_per_law_and_the_designs_marked() {
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let fronts = tradeoff::fronts(&lin, &Control::passive(), RoadClass::C, 20.0, 6);
        let p = fronts[0].points[0];
        let chart = tradeoff_chart(&fronts, &p, Some((Law::Lqr, &fronts[4].points[2])), None);
        assert_eq!(chart.series.len(), 5);
        assert!(chart.series[0].label.starts_with("Passive, Cs 100 → 20"), "{}", chart.series[0].label);
        assert!(chart.series[4].label.starts_with("LQR active, q_tire"), "{}", chart.series[4].label);
        // The groundhook's unstable designs are named in its legend; the stable fronts say nothing.
        let from = fronts[2].unstable.iter().copied().reduce(f64::min).expect("an unstable groundhook design");
        assert!(
            chart.series[2].label.ends_with(&format!("(unstable from {})", format_sig(from, 2))),
            "{}",
            chart.series[2].label
        );
        assert!(!chart.series[1].label.contains("unstable"), "{}", chart.series[1].label);
        assert_eq!(chart.dots.len(), 2);
        assert_eq!(chart.dots[1].color, 4);
        assert_eq!(chart.dots[1].x, fronts[4].points[2].dynamic_tire_load_ratio);
        // The axes span the passive front.
        let x_max = fronts[0].points.iter().map(|p| p.dynamic_tire_load_ratio).fold(0.0, f64::max);
        assert_eq!(chart.x.range, Some((0.0, 1.3 * x_max)));
    }
}
