//! Natural frequencies, damping ratios and mode shapes as tables; with a pinned baseline each
//! value gets a second column.

use std::rc::Rc;

use qcar_plot::ticks::{format_number, format_sig};
use qcar_sim::quarter_car::{ModalAnalysis, ModeName};
use yew::prelude::*;

/// Properties of [`ModalTable`].
#[derive(Properties, PartialEq)]
pub struct ModalTableProps {
    /// The analysis to show.
    pub modal: Rc<ModalAnalysis>,
    /// The pinned baseline's analysis.
    #[prop_or_default]
    pub baseline: Option<Rc<ModalAnalysis>>,
    /// The baseline column's name (what differs in the pinned design).
    #[prop_or_default]
    pub baseline_name: Option<AttrValue>,
}

use crate::components::compare::cells;

fn head(name: &str, base: Option<&str>) -> Html {
    html! {
        <>
            <th>{ name }</th>
            if let Some(b) = base { <th class="baseline">{ format!("{name}, {b}") }</th> }
        </>
    }
}

/// Undamped and damped modes, named by shape.
#[function_component(ModalTable)]
pub fn modal_table(props: &ModalTableProps) -> Html {
    let m = &props.modal;
    let b = props.baseline.as_deref();
    let base_name = props.baseline_name.as_ref().map_or("baseline", |n| n.as_str());
    let base = b.map(|_| base_name);
    let base_undamped = |mode: ModeName| b.and_then(|b| b.undamped.iter().find(|u| u.mode == mode).copied());
    let base_damped = |mode: ModeName| b.and_then(|b| b.damped.iter().find(|d| d.mode == mode).copied());
    let undamped = m.undamped.iter().map(|u| {
        let bu = base_undamped(u.mode);
        html! {
            <tr data-mode={u.mode.label()}>
                <th scope="row">{ u.mode.label() }</th>
                { cells("freq_hz", format_sig(u.freq_hz, 5), bu.map(|x| format_sig(x.freq_hz, 5))) }
                { cells("omega_rad_s", format_sig(u.omega_rad_s, 6), bu.map(|x| format_sig(x.omega_rad_s, 6))) }
                { cells("zs_over_zu", format_sig(u.zs_over_zu, 5), bu.map(|x| format_sig(x.zs_over_zu, 5))) }
            </tr>
        }
    });
    let damped = m.damped.iter().map(|d| {
        let bd = base_damped(d.mode);
        let shape = |x: &qcar_sim::quarter_car::DampedMode| {
            format!("{} ∠ {}°", format_sig(x.zs_over_zu_mag, 4), format_sig(x.zs_over_zu_phase_deg, 3))
        };
        html! {
            <tr data-mode={d.mode.label()}>
                <th scope="row">{ d.mode.label() }</th>
                { cells("damped_freq_hz", format_sig(d.freq_hz, 5), bd.map(|x| format_sig(x.freq_hz, 5))) }
                { cells("omega_d_rad_s", format_sig(d.omega_d_rad_s, 6), bd.map(|x| format_sig(x.omega_d_rad_s, 6))) }
                { cells("zeta", format_sig(d.zeta, 4), bd.map(|x| format_sig(x.zeta, 4))) }
                { cells("shape", shape(d), bd.as_ref().map(shape)) }
            </tr>
        }
    });
    let overdamped = (!m.real_roots_per_s.is_empty()).then(|| {
        let roots: Vec<String> = m.real_roots_per_s.iter().map(|r| format_sig(*r, 4)).collect();
        html! { <p class="note" id="overdamped">{ format!("Overdamped (no oscillation): real roots {} 1/s", roots.join(", ")) }</p> }
    });
    let damping_note = if m.damping_is_equivalent {
        format!(
            "Damped values use the equivalent linear damper Cs = (Cc + Cr)/2 = {} N·s/m.",
            format_number(m.damping_n_s_per_m)
        )
    } else {
        format!("Damped values use Cs = {} N·s/m.", format_number(m.damping_n_s_per_m))
    };
    html! {
        <div class="modal-table">
            <table id="undamped-modes">
                <caption>{ "Undamped natural frequencies, det(K − ω²M) = 0" }</caption>
                <thead><tr><th>{ "mode" }</th>{ head("f (Hz)", base) }{ head("ω (rad/s)", base) }{ head("zs/zu", base) }</tr></thead>
                <tbody>{ for undamped }</tbody>
            </table>
            <table id="damped-modes">
                <caption>{ "Damped modes (eigenvalues of the 4-state system)" }</caption>
                <thead><tr><th>{ "mode" }</th>{ head("fd (Hz)", base) }{ head("ωd (rad/s)", base) }{ head("ζ", base) }{ head("zs/zu", base) }</tr></thead>
                <tbody>{ for damped }</tbody>
            </table>
            { for overdamped }
            <p class="note">{ damping_note }</p>
        </div>
    }
}
