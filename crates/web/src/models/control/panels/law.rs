//! The law panel: what the force is, with the current coefficients; for the LQR the gains the
//! Riccati equation gives; the closed loop's poles (stable or not); the invariant points with
//! the car's numbers (Hedrick & Butsuen 1990) and what the car reaches there with its tire
//! damping.

use std::rc::Rc;

use qcar_plot::Figure;
use qcar_sim::control::Law;
use qcar_sim::quarter_car::LinearModel;
use yew::prelude::*;

use super::{caption, sig, stem};
use crate::components::chart_canvas::ChartCanvas;
use crate::components::export_bar::{data_button, export_bar, picture_buttons};
use crate::hooks::use_debounced;
use crate::models::control::results::Analysis;
use crate::models::control::state::Design;
use crate::worker::protocol::{Export, Format};

/// How long the sliders must rest before the pole plot's root locus (forty closed loops, for
/// the LQR forty Riccati solutions) follows them, ms; the poles listed above it follow every move.
const POLES_REST_MS: u32 = 150;

/// Properties of [`LawPanel`].
#[derive(Properties, PartialEq)]
pub struct LawPanelProps {
    /// The car and its law.
    pub design: Design,
    /// Its analysis.
    pub analysis: Rc<Analysis>,
    /// Takes the tire damping Ct to 0 (the invariant points then hold exactly).
    #[prop_or_default]
    pub on_ct_zero: Callback<()>,
}

/// The pole plot: the passive car's poles, the law's and its root locus, with its downloads.
#[function_component(PoleChart)]
fn pole_chart(props: &LawPanelProps) -> Html {
    let rested = use_debounced(props.design, POLES_REST_MS);
    let figure = use_memo(rested, |d| {
        qcar_plot::poles::poles_chart_of(&LinearModel::from_car(&d.car), &d.control)
            .map(|c| Rc::new(Figure::Xy(c)))
            .map_err(|e| e.to_string())
    });
    match &*figure {
        Err(e) => html! { <div class="notice" role="alert" id="poles-error">{ e.clone() }</div> },
        Ok(figure) => {
            let d = rested;
            let name = format!("{}-poles", stem(&d));
            let mut buttons = picture_buttons(
                "poles-chart",
                figure,
                &name,
                caption(&d, "closed-loop poles beside the passive car's"),
            );
            let (car, control) = (d.car, d.control);
            buttons.push(data_button("CSV", format!("{name}.csv"), move || Export::Poles(car, control)));
            buttons.push(data_button("JSON", format!("{name}.json"), move || {
                Export::ControlFrf(car, control, Format::Json)
            }));
            html! {
                <>
                    <ChartCanvas id="poles-chart" figure={Rc::clone(figure)}
                        aria_label="The closed loop's poles in the complex plane: the passive car's and the law's, with its root locus" />
                    { export_bar("poles-export", buttons) }
                    <p class="note">{ "Each pole is a mode's decay rate (Re s, left of 0 it dies away) and its frequency (Im s); \
                        the dashed lines are where the law's poles go as its coefficient sweeps the trade-off's range, \
                        the others as set. A pole right of the line Re s = 0 grows: the loop is unstable. The JSON is the frequency \
                        response's, with the poles and the locus." }</p>
                </>
            }
        }
    }
}

/// The law panel.
#[function_component(LawPanel)]
pub fn law_panel(props: &LawPanelProps) -> Html {
    let (c, a) = (&props.design.control, &props.analysis);
    // A prediction about Ct locks its switch too, as its slider.
    let ct_locked = use_context::<crate::components::param_slider::Locked>().is_some_and(|l| l.locks("ct"));
    let coefficients = c.active_params().into_iter().map(|(p, v)| {
        let s = p.spec();
        html! { <li data-key={s.key}>{ format!("{} {} = {} {}", s.label, s.symbol, sig(v, 4), s.unit) }</li> }
    });
    let lqr = match &a.lqr {
        None => html! {},
        Some(Ok(d)) => {
            let [k1, k2, k3, k4] = d.gains;
            html! { <>
                <p id="lqr-gains">{ format!(
                    "Gains from the Riccati equation: k1 = {} N/m, k2 = {} N·s/m, k3 = {} N/m, k4 = {} N·s/m \
                     (relative residual {:.1e}; slowest closed-loop pole at Re λ = {} 1/s: stable).",
                    sig(k1, 4), sig(k2, 4), sig(k3, 4), sig(k4, 4), d.riccati_residual, sig(d.closed_loop_abscissa, 3)
                ) }</p>
                <p class="note" id="lqr-estimator">{ qcar_sim::control::lqr::ESTIMATOR_NOTE }</p>
            </> }
        }
        Some(Err(e)) => html! { <div class="notice" role="alert" id="lqr-error">{ e.clone() }</div> },
    };
    let p = &a.invariant;
    let tau = std::f64::consts::TAU;
    let closed_loop = a.closed_loop.as_ref().filter(|_| c.law != Law::Passive).map(|cl| {
        let poles: Vec<String> = cl
            .poles
            .iter()
            .filter(|(_, im)| *im >= 0.0)
            .map(|(re, im)| if *im > 0.0 { format!("{} ± {}i", sig(*re, 3), sig(*im, 3)) } else { sig(*re, 3) })
            .collect();
        let verdict = if cl.stable {
            format!("stable: its slowest pole at Re s = {} 1/s", sig(cl.max_real_per_s, 3))
        } else {
            format!(
                "unstable: a pole at Re s = +{} 1/s. The force feeds the motion back and it grows without bound: there is no \
                 steady response, so no RMS on a random road and no frequency response to read",
                sig(cl.max_real_per_s, 3)
            )
        };
        html! {
            <p id="closed-loop" data-stable={cl.stable.to_string()} class={classes!((!cl.stable).then_some("notice"))}>
                { format!("Closed loop {verdict}. Poles (1/s): {}.", poles.join(", ")) }</p>
        }
    });
    let reached = match (a.invariant_law, a.invariant_passive) {
        (Some(l), Some(pas)) if c.law != Law::Passive => format!(
            " With its tire damping Ct this car reaches |z̈s/z0| = {} (the passive car {}) and |(zs − zu)/z0| = {} (passive {}) there.",
            sig(l.body_accel_per_road_s2, 3),
            sig(pas.body_accel_per_road_s2, 3),
            sig(l.travel_per_road, 4),
            sig(pas.travel_per_road, 4)
        ),
        (_, Some(pas)) => format!(
            " With its tire damping Ct this car reaches |z̈s/z0| = {} and |(zs − zu)/z0| = {} there.",
            sig(pas.body_accel_per_road_s2, 3),
            sig(pas.travel_per_road, 4)
        ),
        _ => String::new(),
    };
    html! {
        <section class="panel law-panel" id="law-panel" aria-label="Control law">
            <h2>{ "The control law" }</h2>
            <p class="equation" id="law-formula">{ format!("{}: {}", c.law.label(), c.law.formula()) }</p>
            if c.law.is_semi_active() {
                <p class="note">{ "A semi-active damper in place of the passive one: u = −c·v with its valve's coefficient c(t) between c_min and c_max \
                    chosen from the motion, so that it can only dissipate. It switches with the motion and has no frequency response: \
                    the bump test shows it." }</p>
            } else {
                <p class="note">{ "u is a force between body and wheel, up on the body and down on the wheel, beside the passive spring Ks and damper Cs." }</p>
            }
            if c.law == Law::Passive {
                <p class="note">{ "No control: the car's own spring and damper." }</p>
            } else {
                <ul class="coefficients">{ for coefficients }</ul>
            }
            { lqr }
            { for closed_loop }
            if !c.law.is_semi_active() {
                <PoleChart design={props.design} analysis={Rc::clone(a)} />
            }
            <h3>{ "The invariant points" }</h3>
            <p id="invariant-points">{ format!(
                "Whatever the law, a force between the masses cannot change the body's acceleration at √(Kt/Mu) = {} Hz, where it is \
                 Kt/Ms = {} (m/s²) per m of road, nor the suspension travel at √(Kt/(Ms + Mu)) = {} Hz, where it is (Ms + Mu)/Ms = {} \
                 (exact with Ct = 0). They are marked on the frequency response.{reached}",
                sig(p.body_accel_omega_rad_s / tau, 4), sig(p.body_accel_per_road_s2, 4),
                sig(p.travel_omega_rad_s / tau, 4), sig(p.travel_per_road, 4)
            ) }</p>
            if props.design.car.tire_damping_n_s_per_m > 0.0 {
                <button type="button" id="ct-zero" onclick={props.on_ct_zero.reform(|_| ())} disabled={ct_locked}>
                    { "Take Ct to 0: the points exact" }</button>
            } else {
                <p class="note" id="ct-zero-note">{ format!(
                    "Ct = 0: every law passes through the points exactly. The tire damping's slider sets it back (the report car's {} N·s/m).",
                    qcar_plot::ticks::format_number(qcar_sim::quarter_car::CarParam::TireDamping.spec().default)
                ) }</p>
            }
        </section>
    }
}
