//! The seat car's modes named by their shapes (body bounce, seat bounce, the occupant's, the
//! head's, wheel hop): undamped f, damped fd and ζ, the shape over [floor, wheel, seat, the
//! occupant's masses], the pinned car's f and ζ beside each mode of the same name.

use std::rc::Rc;

use qcar_sim::seat::{SeatCar, SeatModes};
use yew::prelude::*;

use super::super::state::SeatState;
use super::{car_stem, data_of};
use crate::components::export_bar::{export_bar, teaching};
use crate::components::modes_table::{ModeRow, ModesTable, modes_table, rows_of};
use qcar_sim::seat::SeatBumpInput;

/// Properties of [`SeatModesPanel`].
#[derive(Properties, PartialEq)]
pub struct SeatModesProps {
    /// The car.
    pub car: SeatCar,
    /// Its modes.
    pub modes: Rc<SeatModes>,
    /// The pinned car's.
    #[prop_or_default]
    pub baseline: Option<Rc<SeatModes>>,
}

fn s4(x: f64) -> String {
    qcar_plot::ticks::format_sig(x, 4)
}

/// The modes' rows.
fn rows(m: &SeatModes) -> Vec<ModeRow> {
    rows_of(
        &m.undamped,
        &m.damped,
        |u| ModeRow::named(u.mode.label(), u.freq_hz, u.shape.clone()),
        |d| (d.mode.label(), d.damped_hz(), d.zeta),
    )
}

/// The modes panel.
#[function_component(SeatModesPanel)]
pub fn seat_modes_panel(props: &SeatModesProps) -> Html {
    crate::perf::count_render("seat-modes-panel");
    let (modes, car) = (&props.modes, props.car);
    let base = props.baseline.as_ref();
    let order = qcar_sim::seat::export::shape_order(&car).join(", ");
    let (rows, pinned) = (rows(modes), base.map(|b| rows(b)));
    let state = SeatState { input: SeatBumpInput { car, ..SeatBumpInput::default() }, ..SeatState::default() };
    let json = data_of("JSON", format!("{}-modes.json", car_stem(&car)), state, "modes-json");
    // The seat alone on a rigid floor: the frequency a seat maker quotes.
    let alone = (car.seat.spring_n_per_m / car.seat_moving_kg()).sqrt() / std::f64::consts::TAU;
    html! {
        <section class="panel modes-panel" id="modes-panel" aria-label="Modes">
            <h2>{ "Natural frequencies and modes" }</h2>
            { modes_table(ModesTable {
                id: "seat-modal-table",
                caption: format!("Undamped f, damped fd and ζ (the corner's damper at (Cc + Cr)/2), the shape [{order}], the largest 1"),
                own: None,
                rows: &rows,
                pinned: pinned.as_deref(),
            }) }
            <p class="note" id="seat-alone">{ format!(
                "The seat alone on a rigid floor, √(k_seat / (m_seat + what of the occupant moves with it)) / 2π = {} Hz: a seat isolates above √2 times its own frequency.",
                s4(alone)
            ) }</p>
            { export_bar("seat-modes-export", vec![json]) }
            { teaching("Why a seat of about 2 Hz?", html! {
                <p>{ "The body's bounce sits near 1 to 1.5 Hz, the seated body's own resonance near 4 to 6 Hz (ISO 5982). A seat tuned between them isolates the body's resonance region above √2 · f_seat while it amplifies near its own frequency, where the road puts little: the seat's mode is a compromise between isolation and travel." }</p>
            }) }
        </section>
    }
}
