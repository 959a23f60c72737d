//! The full car's seven modes named by their shapes (bounce, pitch, roll with what each is
//! coupled to; each axle's hop and tramp): undamped f, damped fd and ζ, the shape over [z, θ, φ,
//! the four wheels], the pinned car's f and ζ beside each mode of the same name; the warp stiffness.

use std::rc::Rc;

use qcar_sim::full_car::{FullCar, FullCarModes};
use yew::prelude::*;

use super::super::state::FullCarState;
use super::{car_stem, data_of};
use crate::components::export_bar::{export_bar, teaching};
use crate::components::modes_table::{ModeRow, ModesTable, modes_table, rows_of};

/// Properties of [`FullCarModesPanel`].
#[derive(Properties, PartialEq)]
pub struct FullCarModesProps {
    /// The car.
    pub car: FullCar,
    /// Its modes.
    pub modes: Rc<FullCarModes>,
    /// The pinned car's.
    #[prop_or_default]
    pub baseline: Option<Rc<FullCarModes>>,
}

fn s4(x: f64) -> String {
    qcar_plot::ticks::format_sig(x, 4)
}

/// The modes' rows: a body mode coupled to another says so.
fn rows(m: &FullCarModes) -> Vec<ModeRow> {
    rows_of(
        &m.undamped,
        &m.damped,
        |u| {
            let row = ModeRow::named(u.mode.label(), u.freq_hz, u.shape.clone());
            match u.coupled_with {
                Some(c) => ModeRow { heading: format!("{} (with {})", row.label, c.label()), ..row },
                None => row,
            }
        },
        |d| (d.mode.label(), d.damped_hz(), d.zeta),
    )
}

/// The modes panel.
#[function_component(FullCarModesPanel)]
pub fn full_car_modes_panel(props: &FullCarModesProps) -> Html {
    crate::perf::count_render("fc-modes-panel");
    let (modes, car) = (&props.modes, props.car);
    let base = props.baseline.as_ref();
    let (rows, pinned) = (rows(modes), base.map(|b| rows(b)));
    let mut state = FullCarState::default();
    state.input.car = car;
    let json = data_of("JSON", format!("{}-modes.json", car_stem(&car)), state, "modes-json");
    let warp = base.map_or(String::new(), |b| format!(" (pinned: {} N/m)", s4(b.warp_stiffness_n_per_m)));
    html! {
        <section class="panel modes-panel" id="modes-panel" aria-label="Modes">
            <h2>{ "Natural frequencies, modes and warp" }</h2>
            { modes_table(ModesTable {
                id: "fc-modal-table",
                caption: "Undamped f, damped fd and ζ (each axle's damper at (Cc + Cr)/2), the shape [z, θ, φ, zu FL, FR, RL, RR], the largest 1".to_string(),
                own: None,
                rows: &rows,
                pinned: pinned.as_deref(),
            }) }
            <p class="note" id="fc-warp">{ format!(
                "Warp (FL and RR up, FR and RL down) has no frequency: the springs, tires and bars resist it. Warp stiffness {} N/m{warp}: the change of the FL + RR tire loads per metre of warp.",
                s4(modes.warp_stiffness_n_per_m)
            ) }</p>
            { export_bar("fc-modes-export", vec![json]) }
            { teaching("Hop and tramp: the wheels of an axle", html! {
                <p>{ "Each axle's two wheels have two modes near the wheel-hop frequency √((Ks + Kt)/Mu): hop, both wheels up together (it moves the body in heave and pitch, a little), and tramp, the wheels in anti-phase (it rolls the body, a little). An anti-roll bar stiffens tramp, not hop; the body's roll mode rises with it." }</p>
            }) }
        </section>
    }
}
