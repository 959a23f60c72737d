//! Natural frequencies, damping ratios and mode shapes as a table.

use qcar_plot::ticks::format_sig;
use qcar_sim::ModalAnalysis;
use yew::prelude::*;

/// Properties of [`ModalTable`].
#[derive(Properties, PartialEq)]
pub struct ModalTableProps {
    /// The analysis to show.
    pub modal: std::rc::Rc<ModalAnalysis>,
}

/// Undamped and damped modes, named by shape.
#[function_component(ModalTable)]
pub fn modal_table(props: &ModalTableProps) -> Html {
    let m = &props.modal;
    let undamped = m.undamped.iter().map(|u| {
        html! {
            <tr data-mode={u.mode.label()}>
                <th scope="row">{ u.mode.label() }</th>
                <td class="num" data-q="freq_hz">{ format_sig(u.freq_hz, 5) }</td>
                <td class="num" data-q="omega_rad_s">{ format_sig(u.omega_rad_s, 6) }</td>
                <td class="num" data-q="zs_over_zu">{ format_sig(u.zs_over_zu, 5) }</td>
            </tr>
        }
    });
    let damped = m.damped.iter().map(|d| {
        html! {
            <tr data-mode={d.mode.label()}>
                <th scope="row">{ d.mode.label() }</th>
                <td class="num" data-q="damped_freq_hz">{ format_sig(d.freq_hz, 5) }</td>
                <td class="num" data-q="omega_d_rad_s">{ format_sig(d.omega_d_rad_s, 6) }</td>
                <td class="num" data-q="zeta">{ format_sig(d.zeta, 4) }</td>
                <td class="num">{ format!("{} ∠ {}°", format_sig(d.zs_over_zu_mag, 4), format_sig(d.zs_over_zu_phase_deg, 3)) }</td>
            </tr>
        }
    });
    let overdamped = (!m.real_roots_per_s.is_empty()).then(|| {
        let roots: Vec<String> = m.real_roots_per_s.iter().map(|r| format_sig(*r, 4)).collect();
        html! { <p class="note">{ format!("Overdamped (no oscillation): real roots {} 1/s", roots.join(", ")) }</p> }
    });
    let damping_note = if m.damping_is_equivalent {
        format!(
            "Damped values use the equivalent linear damper Cs = (Cc + Cr)/2 = {} N·s/m.",
            format_sig(m.damping_n_s_per_m, 4)
        )
    } else {
        format!("Damped values use Cs = {} N·s/m.", format_sig(m.damping_n_s_per_m, 4))
    };
    html! {
        <div class="modal-table">
            <table id="undamped-modes">
                <caption>{ "Undamped natural frequencies, det(K − ω²M) = 0" }</caption>
                <thead><tr><th>{ "mode" }</th><th>{ "f (Hz)" }</th><th>{ "ω (rad/s)" }</th><th>{ "zs/zu" }</th></tr></thead>
                <tbody>{ for undamped }</tbody>
            </table>
            <table id="damped-modes">
                <caption>{ "Damped modes (eigenvalues of the 4-state system)" }</caption>
                <thead><tr><th>{ "mode" }</th><th>{ "fd (Hz)" }</th><th>{ "ωd (rad/s)" }</th><th>{ "ζ" }</th><th>{ "zs/zu" }</th></tr></thead>
                <tbody>{ for damped }</tbody>
            </table>
            { for overdamped }
            <p class="note">{ damping_note }</p>
        </div>
    }
}
