//! `qcar plot`: the quarter car's figures, the web page's charts built by the same `qcar-plot`
//! code (drawn as SVG by the seam's `crate::model::write_svg`).

use qcar_plot::bump::Shown;
use qcar_plot::{Figure, FreqMark, bump_chart, damper_fv_chart, frf_chart, report_view_chart};
use qcar_sim::SimError;
use qcar_sim::quarter_car::{LinearModel, analyse, simulate};

use super::args::Plot;

/// The figure of a plot.
pub fn figure(plot: &Plot) -> Result<Figure, SimError> {
    Ok(match plot {
        Plot::Frf { car, grid, view, .. } if view.is_report() => Figure::Xy(report_view_chart(car, grid)),
        Plot::Frf { car, control, grid, view } => {
            let lin = LinearModel::from_car(car);
            let passive = lin.frequency_response(grid);
            let mut marks: Vec<FreqMark> = analyse(&lin)
                .undamped
                .iter()
                .map(|m| FreqMark { label: m.mode.label().to_string(), freq_hz: m.freq_hz })
                .collect();
            if control.is_active() {
                // The law's response against the passive car's, and where no law can move it.
                let force = qcar_sim::control::linear::force(&lin, control)?;
                let controlled =
                    qcar_sim::frf::frequency_response(&qcar_sim::control::linear::system(&lin, &force), grid);
                let p = qcar_sim::control::linear::invariant_points(&lin);
                marks.push(FreqMark {
                    label: "invariant z̈s".into(),
                    freq_hz: p.body_accel_omega_rad_s / std::f64::consts::TAU,
                });
                marks.push(FreqMark {
                    label: "invariant travel".into(),
                    freq_hz: p.travel_omega_rad_s / std::f64::consts::TAU,
                });
                let names = qcar_plot::DesignNames { current: control.law.label().into(), baseline: "passive".into() };
                Figure::Xy(frf_chart(&controlled, view, &marks, Some(&passive), &names))
            } else {
                Figure::Xy(frf_chart(&passive, view, &marks, None, &qcar_plot::DesignNames::default()))
            }
        }
        Plot::Bump { input, chart } => {
            let r = simulate(input)?;
            let traces = r.traces(input);
            match chart {
                Some(chart) => Figure::Xy(bump_chart(
                    *chart,
                    Shown { response: &r, traces: &traces },
                    None,
                    &qcar_plot::DesignNames::default(),
                )),
                None => Figure::Xy(damper_fv_chart(&input.car, &traces, None, None)),
            }
        }
        Plot::LawBump { input, control, chart } => {
            let settings = qcar_sim::SolverSettings::default();
            let limit = qcar_sim::control::time::FORCE_LIMIT.default;
            let law = qcar_sim::control::time::simulate_law(input, control, limit, &settings)?;
            let passive = simulate(input)?;
            let (law_traces, passive_traces) = (law.traces(), passive.traces(input));
            let names = qcar_plot::DesignNames { current: control.law.label().into(), baseline: "passive".into() };
            let fan = control.semi_active().map(|d| d.range());
            Figure::Xy(qcar_plot::actuator::law_bump_chart(
                *chart,
                Shown { response: &law.run.response, traces: &law_traces },
                Shown { response: &passive, traces: &passive_traces },
                fan,
                0.5 * (input.car.compression_damping_n_s_per_m + input.car.rebound_damping_n_s_per_m),
                &names,
            ))
        }
        Plot::Modes { car } => Figure::Modes(analyse(&LinearModel::from_car(car)), 0.0),
        Plot::Tradeoff { car, control, class, speed_m_per_s } => {
            use qcar_sim::control::tradeoff;
            let lin = LinearModel::from_car(car);
            let fronts = tradeoff::every_front(&lin, control, *class, *speed_m_per_s, tradeoff::TRADEOFF_POINTS);
            let point = |c: &qcar_sim::control::Control| tradeoff::point(&lin, c, *class, *speed_m_per_s, 0.0);
            let passive = point(&qcar_sim::control::Control::passive())?;
            let chosen = if control.is_active() { Some((control.law, point(control)?)) } else { None };
            Figure::Xy(qcar_plot::tradeoff_chart(&fronts, &passive, chosen.as_ref().map(|(l, p)| (*l, p)), None))
        }
        Plot::Poles { car, control } => {
            Figure::Xy(qcar_plot::poles::poles_chart_of(&LinearModel::from_car(car), control)?)
        }
    })
}
