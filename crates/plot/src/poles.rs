//! The closed loop's poles in the complex plane: the passive car's and the law's (each pair's
//! upper member; the plane is symmetric about the real axis), the law's root locus as the
//! coefficient its trade-off front sweeps runs over that range, and the stability boundary
//! Re s = 0 (`qcar_sim::control::stability`).

use qcar_sim::control::Law;
use qcar_sim::control::stability::{ClosedLoop, Locus};

use crate::chart::{Axis, Chart, Dot, Marker, Series};
use crate::ticks::format_sig;

/// The law's colour: its front's on the trade-off chart.
fn color(law: Law) -> usize {
    Law::LINEAR.iter().position(|l| *l == law).unwrap_or(6)
}

/// Builds the pole plot: `passive` the car's own poles, `law` the chosen law's with its
/// closed loop, `locus` its root locus.
pub fn pole_chart(passive: &ClosedLoop, law: Option<(Law, &ClosedLoop)>, locus: Option<&Locus>) -> Chart {
    let upper = |cl: &ClosedLoop| cl.poles.iter().copied().filter(|p| p.1 >= 0.0).collect::<Vec<_>>();
    let mut dots: Vec<Dot> = upper(passive)
        .into_iter()
        .enumerate()
        .map(|(i, (x, y))| Dot { x, y, label: if i == 0 { "passive".into() } else { String::new() }, color: 6 })
        .collect();
    let mut series = Vec::new();
    if let Some((law, cl)) = law {
        let verdict = if cl.stable { "stable" } else { "UNSTABLE" };
        let label = format!("{}: largest Re s {} 1/s, {verdict}", law.label(), format_sig(cl.max_real_per_s, 3));
        dots.extend(upper(cl).into_iter().enumerate().map(|(i, (x, y))| Dot {
            x,
            y,
            label: if i == 0 { label.clone() } else { String::new() },
            color: color(law),
        }));
        if let Some(l) = locus {
            let (first, last) = (l.values.first().copied().unwrap_or(0.0), l.values.last().copied().unwrap_or(0.0));
            let symbol = qcar_sim::control::ControlParam::from_key(l.swept).map_or(l.swept, |p| p.spec().symbol);
            let label = format!("as {symbol} runs {} → {}", format_sig(first, 2), format_sig(last, 2));
            series.extend(l.branches.iter().enumerate().map(|(i, b)| Series {
                label: if i == 0 { label.clone() } else { String::new() },
                points: b.poles.clone(),
                color: color(law),
                dashed: true,
            }));
        }
    }
    // The view spans the two designs' poles (the locus runs on beyond them, clipped) and the
    // boundary, with room.
    let (mut re_lo, mut re_hi, mut im_hi) = (0.0f64, 0.0f64, 0.0f64);
    for d in &dots {
        (re_lo, re_hi, im_hi) = (re_lo.min(d.x), re_hi.max(d.x), im_hi.max(d.y));
    }
    let span = (re_hi - re_lo).max(1.0);
    Chart {
        title: "Closed-loop poles".into(),
        x: Axis {
            label: "Re s (1/s): left of 0 decays, right of it grows".into(),
            log: false,
            range: Some((re_lo - 0.15 * span, re_hi + 0.15 * span)),
        },
        y: Axis { label: "Im s (rad/s)".into(), log: false, range: Some((0.0, 1.15 * im_hi.max(1.0))) },
        series,
        // The boundary unlabelled (at the plot's right, its label would run under the legend):
        // the x axis says what either side of it means.
        markers: vec![Marker { x: 0.0, label: String::new() }],
        bands: Vec::new(),
        dots,
    }
}

/// The pole plot of `control` on the car `lin`: the passive car's poles, the law's and its
/// locus (a linear law), or the passive car's alone (`passive`); a semi-active damper has no
/// linear closed loop (an error saying so).
pub fn poles_chart_of(
    lin: &qcar_sim::quarter_car::LinearModel,
    control: &qcar_sim::control::Control,
) -> Result<Chart, qcar_sim::SimError> {
    use qcar_sim::control::stability::{LOCUS_POINTS, closed_loop, locus};
    if control.law.is_semi_active() {
        return Err(qcar_sim::SimError::Setting {
            setting: "control",
            value: control.law.key().to_string(),
            reason: "a semi-active damper switches with the motion: it has no linear closed loop, so no poles".into(),
        });
    }
    let passive = closed_loop(lin, &qcar_sim::control::Control::passive())?;
    if !control.is_active() {
        return Ok(pole_chart(&passive, None, None));
    }
    let cl = closed_loop(lin, control)?;
    Ok(pole_chart(&passive, Some((control.law, &cl)), locus(lin, control, LOCUS_POINTS).as_ref()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use qcar_sim::control::stability::{closed_loop, locus};
    use qcar_sim::control::{Control, ControlParam};
    use qcar_sim::quarter_car::{LinearModel, QuarterCar};

    #[test]
    fn the_poles_of_both_cars_the_locus_and_the_boundary() {
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let passive = closed_loop(&lin, &Control::passive()).expect("passive");
        let mut c = Control::with_law(Law::GroundhookIdeal);
        c.set(ControlParam::CGround, 10_000.0).expect("in range");
        let cl = closed_loop(&lin, &c).expect("a law");
        let l = locus(&lin, &c, 40).expect("a locus");
        let chart = pole_chart(&passive, Some((Law::GroundhookIdeal, &cl)), Some(&l));
        // Each car's poles on or above the real axis (the passive car's two pairs; the strong
        // groundhook's wheel overdamped into two real roots), the law's labelled with its verdict.
        let upper = |cl: &ClosedLoop| cl.poles.iter().filter(|p| p.1 >= 0.0).count();
        assert_eq!((upper(&passive), upper(&cl)), (2, 3));
        assert_eq!(chart.dots.len(), 5);
        assert_eq!(chart.dots[0].label, "passive");
        assert!(
            chart.dots[2].label.contains("UNSTABLE") && chart.dots[2].label.contains("0.808"),
            "{}",
            chart.dots[2].label
        );
        assert!(chart.dots[2..].iter().all(|d| d.color == 2), "the groundhook's trade-off colour");
        // The unstable pole is in view, right of the boundary, and the boundary is drawn.
        let (lo, hi) = chart.x.range.expect("a range");
        assert!(lo < -5.0 && hi > 0.808, "{lo}..{hi}");
        assert_eq!(chart.markers[0].x, 0.0);
        assert_eq!(chart.series.len(), l.branches.len());
        assert!(chart.series[0].label.starts_with("as c_ground runs 100 → 20000"), "{}", chart.series[0].label);
        // The passive car alone: its poles and the boundary.
        let alone = pole_chart(&passive, None, None);
        assert_eq!((alone.dots.len(), alone.series.len()), (2, 0));
    }
}
