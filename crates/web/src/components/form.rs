//! Small building blocks written once: a labelled `<select>`, a number box that keeps what is
//! being typed, a run of paragraphs, a table of labelled values. (Each `html!` element costs code in the wasm: a helper called many times
//! costs it once.)

use std::cell::RefCell;
use std::rc::Rc;

use yew::prelude::*;

/// A `<label>` with a `<select id>` of `(value, text)` options, `selected` chosen.
pub fn select_field(
    id: &'static str,
    label: &'static str,
    options: Vec<(String, String)>,
    selected: &str,
    onchange: Callback<Event>,
) -> Html {
    html! {
        <label>{ label }
            <select {id} {onchange}>
                { for options.into_iter().map(|(value, text)| {
                    let sel = value == selected;
                    html! { <option {value} selected={sel}>{ text }</option> }
                }) }
            </select>
        </label>
    }
}

/// What the user is typing in a number box, kept until it is committed ([`number_input`]).
pub type Draft = Rc<RefCell<Option<String>>>;

/// A [`Draft`] for one number box of a component.
#[hook]
pub fn use_draft() -> Draft {
    use_mut_ref(|| None)
}

/// A number box showing `value`, or what the user is typing in it until the change is
/// committed (Enter, or leaving the box). Yew sets an input's value from its vnode at every
/// re-render of the component that draws it, so a box drawn by a panel that re-renders
/// meanwhile (say for a debounced recalculation) would otherwise lose the keys typed so far.
pub fn number_input(
    id: &'static str,
    (min, step): (&'static str, &'static str),
    value: String,
    draft: &Draft,
    onchange: Callback<Event>,
) -> Html {
    let (value, oninput, onchange) = drafted(value, draft, onchange);
    html! { <input type="number" {id} {min} {step} {value} {oninput} {onchange} /> }
}

/// The value a number box shows (the draft while one is being typed) and its `oninput`
/// (which keeps the draft) and `onchange` (which drops it, then calls `onchange`).
pub fn drafted(
    value: String,
    draft: &Draft,
    onchange: Callback<Event>,
) -> (String, Callback<InputEvent>, Callback<Event>) {
    let value = draft.borrow().clone().unwrap_or(value);
    let oninput = {
        let draft = draft.clone();
        Callback::from(move |e: InputEvent| *draft.borrow_mut() = Some(crate::dom::input_value(&e)))
    };
    let onchange = {
        let draft = draft.clone();
        Callback::from(move |e: Event| {
            *draft.borrow_mut() = None;
            onchange.emit(e);
        })
    };
    (value, oninput, onchange)
}

/// A table of rows `(data-q key, label, value)`, each row headed by its label.
pub fn value_table(id: &'static str, caption: String, rows: Vec<(&'static str, String, String)>) -> Html {
    html! {
        <table {id}>
            <caption>{ caption }</caption>
            <tbody>
                { for rows.into_iter().map(|(q, label, v)| html! {
                    <tr><th scope="row">{ label }</th><td class="num" data-q={q}>{ v }</td></tr>
                }) }
            </tbody>
        </table>
    }
}

/// A job under way in the worker: `what`, its progress bar at `fraction` (0 to 1) and its
/// "Cancel" button (ids `{id}-running`, `{id}-progress`, `cancel-{id}`).
pub fn running_note(id: &str, what: &str, fraction: f64, on_cancel: Callback<MouseEvent>) -> Html {
    html! {
        <p class="note" id={format!("{id}-running")} role="status">
            { what }
            <progress id={format!("{id}-progress")} max="1" value={fraction.to_string()}></progress>
            { format!(" {} %", (fraction * 100.0).round()) }
            <button type="button" class="small" id={format!("cancel-{id}")} onclick={on_cancel}>{ "Cancel" }</button>
        </p>
    }
}

/// The "Chart" menu of a model's bump charts (a table of descriptions, `qcar_plot::traces`),
/// `chart` chosen; `on_chart` hears the key of the one chosen.
pub fn trace_chart_select(
    id: &'static str,
    charts: &'static [qcar_plot::TraceChart],
    chart: &'static str,
    on_chart: &Callback<&'static str>,
) -> Html {
    let cb = on_chart.clone();
    let onchange = Callback::from(move |e: Event| {
        if let Some(c) = qcar_plot::chart_of(charts, &crate::dom::select_value(&e)) {
            cb.emit(c.key);
        }
    });
    html! {
        <label class="row">{ "Chart " }
            <select {id} {onchange}>
                { for charts.iter().map(|c| html! { <option value={c.key} selected={c.key == chart}>{ c.title }</option> }) }
            </select>
        </label>
    }
}
