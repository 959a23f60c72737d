//! "Embed in course notes", any model's: a panel of the page, the controls to show beside it
//! (their keys, optional), and the `<iframe>` code with the page's current state, copied to the
//! clipboard and shown to copy by hand (`publish::iframe_code` writes it).

use yew::prelude::*;

use crate::components::export_bar::static_note;
use crate::dom::{copy_to_clipboard, input_value, select_value};
use crate::publish::parse_controls;

/// Properties of [`EmbedCode`].
#[derive(Properties, PartialEq)]
pub struct EmbedCodeProps {
    /// The page's panels that embed: their keys and titles.
    pub panels: Vec<(&'static str, &'static str)>,
    /// The place in `panels` of the one chosen at first.
    pub first: usize,
    /// An example of the controls' keys (the box's placeholder).
    pub placeholder: &'static str,
    /// The code for the panel at a place in `panels` with the controls listed.
    pub code: Callback<(usize, Vec<String>), String>,
}

/// The embed form.
#[function_component(EmbedCode)]
pub fn embed_code(props: &EmbedCodeProps) -> Html {
    let chosen = use_state(|| props.first);
    let controls = use_state(String::new);
    let shown = use_state(|| None::<String>);
    let on_panel = {
        let (chosen, keys) = (chosen.clone(), props.panels.iter().map(|(k, _)| *k).collect::<Vec<_>>());
        Callback::from(move |e: Event| {
            if let Some(i) = keys.iter().position(|k| *k == select_value(&e)) {
                chosen.set(i);
            }
        })
    };
    let on_controls = {
        let controls = controls.clone();
        Callback::from(move |e: Event| controls.set(input_value(&e)))
    };
    let on_copy = {
        let (chosen, controls, shown, code) = (chosen.clone(), controls.clone(), shown.clone(), props.code.clone());
        Callback::from(move |_: MouseEvent| {
            let text = code.emit((*chosen, parse_controls(&controls)));
            copy_to_clipboard(&text);
            shown.set(Some(text));
        })
    };
    html! {
        <details class="embed-code" id="embed-code">
            <summary>{ "Embed in course notes" }</summary>
            <label class="row">{ "Panel " }
                <select id="embed-panel" onchange={on_panel}>
                    { for props.panels.iter().enumerate().map(|(i, (key, title))| html! {
                        <option value={*key} selected={*chosen == i}>{ *title }</option>
                    }) }
                </select>
            </label>
            <label class="row">{ "Controls (keys, optional) " }
                <input type="text" id="embed-controls" placeholder={props.placeholder} value={(*controls).clone()} onchange={on_controls} />
            </label>
            <button type="button" id="copy-embed" onclick={on_copy}>{ "Copy embed code" }</button>
            <span class="copied" id="embed-copied" role="status" aria-live="polite">
                { if shown.is_some() { "Embed code copied" } else { "" } }</span>
            if let Some(code) = (*shown).clone() {
                { static_note("embed-note", "note") }
                <textarea id="embed-snippet" readonly=true rows="8" value={code} />
            }
        </details>
    }
}
