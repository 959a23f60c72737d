//! The half car's four modes (bounce and pitch named by their centre of oscillation, the two
//! wheel hops) undamped and damped, and the flat-ride card: each of Olley's rules checked
//! against the car on the sliders, with what it means.

use qcar_sim::half_car::{FlatRide, HalfCar, HalfCarModes};
use yew::prelude::*;

use super::car_stem;
use crate::components::export_bar::{data_button, export_bar, teaching_note};
use crate::components::modes_table::{ModeRow, ModesTable, modes_table, rows_of};
use crate::worker::protocol::Export;

fn n(x: f64, sig: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return qcar_plot::ticks::format_number(x);
    }
    let digits = sig as i32 - 1 - x.abs().log10().floor() as i32;
    let f = 10f64.powi(digits.max(0));
    qcar_plot::ticks::format_number((x * f).round() / f)
}

fn node_text(node_m: Option<f64>) -> String {
    match node_m {
        None => "—".to_string(),
        Some(x) if x >= 0.0 => format!("{} m ahead of the CG", n(x, 3)),
        Some(x) => format!("{} m behind the CG", n(-x, 3)),
    }
}

/// The modes' rows with each one's centre of oscillation.
fn rows(m: &HalfCarModes) -> Vec<ModeRow> {
    rows_of(
        &m.undamped,
        &m.damped,
        |u| ModeRow { own: Some(node_text(u.node_m)), ..ModeRow::named(u.mode.label(), u.freq_hz, u.shape.to_vec()) },
        |d| (d.mode.label(), d.omega_d_rad_s / std::f64::consts::TAU, d.zeta),
    )
}

/// Properties of [`HalfCarModesPanel`].
#[derive(Properties, PartialEq)]
pub struct HalfCarModesProps {
    /// The car.
    pub car: HalfCar,
    /// Its modes.
    pub modes: std::rc::Rc<HalfCarModes>,
    /// Its flat-ride analysis.
    pub flat: std::rc::Rc<FlatRide>,
    /// The pinned car's modes (a second f and ζ for each mode).
    #[prop_or_default]
    pub baseline: Option<std::rc::Rc<HalfCarModes>>,
}

/// The modes panel.
#[function_component(HalfCarModesPanel)]
pub fn half_car_modes_panel(props: &HalfCarModesProps) -> Html {
    crate::perf::count_render("hc-modes-panel");
    let (modes, flat, car) = (&props.modes, &props.flat, props.car);
    let base = props.baseline.as_ref();
    let (rows, pinned) = (rows(modes), base.map(|b| rows(b)));
    let olley = flat.olley.iter().map(|c| {
        html! {
            <li class={if c.holds { "holds" } else { "fails" }} data-rule={c.rule}>
                <span class="mark" aria-hidden="true">{ if c.holds { "✔" } else { "✘" } }</span>
                <strong>{ c.statement }</strong>
                { format!(" This car: {} (limit {}: {}). ", n(c.value, 3), n(c.limit, 3), if c.holds { "kept" } else { "broken" }) }
                <span class="meaning">{ c.meaning }</span>
            </li>
        }
    });
    let json = data_button("JSON", format!("{}-modes.json", car_stem(&car)), move || Export::HalfCarModal(car));
    html! {
        <section class="panel modes-panel" id="modes-panel" aria-label="Modes">
            <h2>{ "Natural frequencies and modes" }</h2>
            { modes_table(ModesTable {
                id: "hc-modal-table",
                caption: "The four modes: undamped f, damped fd and ζ (each damper at (Cc + Cr)/2), the body's centre of oscillation, the shape [z, θ (rad), zuf, zur]".to_string(),
                own: Some(("Centre", "node")),
                rows: &rows,
                pinned: pinned.as_deref(),
            }) }
            if modes.repeated_body_modes() {
                <p class="note" id="hc-repeated-modes">{ qcar_sim::half_car::REPEATED_BODY_MODES }</p>
            }
            if modes.end_motions() {
                <p class="note" id="hc-end-motions">{ qcar_sim::half_car::END_MOTIONS }</p>
            }
            <super::mode_picture::HalfCarModePicture {car} modes={modes.clone()} />
            <div class="flat-ride" id="flat-ride">
                <h3>{ "Flat ride (Olley)" }</h3>
                <p>{ format!(
                    "Ride frequencies: front {} Hz, rear {} Hz (each axle's share of the body on the spring and the tire in series). \
                     Dynamic index Iy/(M a b) = {}: 1 makes the axles two independent quarter cars. Body alone: {} {} Hz (centre {}), {} {} Hz (centre {}); \
                     the centres' product x₁·x₂ = −Iy/M = {} m².",
                    n(flat.front_ride_hz, 3), n(flat.rear_ride_hz, 3), n(flat.dynamic_index, 3),
                    flat.body_modes[0].label(), n(flat.body_hz[0], 3), node_text(flat.body_nodes_m[0]),
                    flat.body_modes[1].label(), n(flat.body_hz[1], 3), node_text(flat.body_nodes_m[1]),
                    n(flat.centre_product_m2, 4)
                ) }</p>
                <ul class="olley">{ for olley }</ul>
                { teaching_note("Why did Olley want the front softer?", "hc-flat-ride") }
            </div>
            { export_bar("hc-modes-export", vec![json]) }
            { teaching_note("Where are the bounce and pitch centres, and why?", "hc-modes") }
        </section>
    }
}
