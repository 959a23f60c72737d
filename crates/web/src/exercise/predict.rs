//! Predict, then reveal: the change in words and the quantity, the student's prediction (which
//! way, and by about how much), committed before anything is shown; then both results side
//! by side, the change in per cent, and how the prediction fared. The page then shows the
//! changed car with the car as handed out as the pinned baseline (dashed on every chart).

use qcar_plot::ticks::format_sig;
use qcar_sim::exercise::{Direction, Outcome, Prediction, Quantity, Subject};
use yew::prelude::*;

use crate::dom::{input_value, select_value};

/// Properties of [`PredictCard`].
#[derive(Properties, PartialEq)]
pub struct PredictCardProps<S: Subject + PartialEq> {
    /// What is predicted.
    pub prediction: Prediction<S>,
    /// Whether the prediction is committed (the change applied).
    pub committed: bool,
    /// Before and after (a message when the model has no value), once computed (on the model's
    /// runs worker) after the commit.
    pub outcome: Option<Result<Outcome, String>>,
    /// Commit: apply the change.
    pub on_commit: Callback<()>,
}

fn words(d: Direction) -> &'static str {
    match d {
        Direction::Up => "up",
        Direction::Same => "about the same (within ±2 %)",
        Direction::Down => "down",
    }
}

/// The prediction's card.
#[function_component(PredictCard)]
pub fn predict_card<S: Subject + PartialEq>(props: &PredictCardProps<S>) -> Html {
    let way = use_state(|| None::<Direction>);
    let by = use_state(String::new);
    let p = props.prediction;
    let unit = p.quantity.unit();
    let on_way = {
        let way = way.clone();
        Callback::from(move |e: Event| {
            way.set(match select_value(&e).as_str() {
                "up" => Some(Direction::Up),
                "same" => Some(Direction::Same),
                "down" => Some(Direction::Down),
                _ => None,
            })
        })
    };
    let on_by = {
        let by = by.clone();
        Callback::from(move |e: InputEvent| by.set(input_value(&e)))
    };
    let on_submit = {
        let (way, commit) = (way.clone(), props.on_commit.clone());
        Callback::from(move |e: SubmitEvent| {
            e.prevent_default();
            if way.is_some() {
                commit.emit(());
            }
        })
    };
    let said_by = by.trim().trim_end_matches('%').replace(',', ".");
    let said_by = qcar_sim::number::parse_number(&said_by).filter(|v| v.is_finite());
    let committed = props.committed;
    let computing = (committed && props.outcome.is_none())
        .then(|| html! { <p class="note" role="status" id="predict-computing">{ "Computing before and after…" }</p> });
    let result = props.outcome.as_ref().filter(|_| committed).map(|outcome| match outcome {
        Err(msg) => html! { <p class="notice" role="alert">{ msg.clone() }</p> },
        Ok(o) => {
            let r = o.relative();
            let pct = if r.is_finite() {
                format!("{}{} %", if r > 0.0 { "+" } else { "" }, format_sig(r * 100.0, 3))
            } else {
                "from zero".into()
            };
            let actual = o.direction();
            let said = *way;
            let verdict = match said {
                Some(d) if d == actual => format!("✔ Right: it went {}.", words(actual)),
                Some(d) => format!("✘ You said {}; it went {}.", words(d), words(actual)),
                None => String::new(),
            };
            let size = match (said_by, r.is_finite()) {
                (Some(b), true) => format!(" You said by about {} %; it changed by {} %.", format_sig(b.abs(), 3), format_sig((r * 100.0).abs(), 3)),
                _ => String::new(),
            };
            let value = |v: f64| if unit.is_empty() { format_sig(v, 4) } else { format!("{} {unit}", format_sig(v, 4)) };
            html! {
                <>
                    <table class="values" id="predict-table">
                        <thead><tr><th scope="col">{ "" }</th><th scope="col">{ "as handed out" }</th><th scope="col">{ "after the change" }</th><th scope="col">{ "change" }</th></tr></thead>
                        <tbody><tr>
                            <th scope="row">{ name(&p.quantity.label()) }</th>
                            <td class="num" id="predict-before">{ value(o.before) }</td>
                            <td class="num" id="predict-after">{ value(o.after) }</td>
                            <td class="num" id="predict-change">{ pct }</td>
                        </tr></tbody>
                    </table>
                    <p class={classes!("verdict", (said == Some(actual)).then_some("ok"))} id="predict-verdict" role="status">{ format!("{verdict}{size}") }</p>
                    <p class="note">{ "The panels now show the changed car, with the car as handed out dashed (the pinned baseline)." }</p>
                    <p class="note">{ p.quantity.working() }</p>
                </>
            }
        }
    });
    html! {
        <div class="question predict" id="predict-card">
            <p class="ask" id="predict-text">{ format!("Predict, then see. {}", p.question()) }</p>
            <form class="answer-row" onsubmit={on_submit}>
                <label for="predict-way">{ "It will go" }</label>
                <select id="predict-way" onchange={on_way} disabled={committed}>
                    <option value="" selected={way.is_none()} disabled=true>{ "choose" }</option>
                    <option value="up" selected={*way == Some(Direction::Up)}>{ "up" }</option>
                    <option value="same" selected={*way == Some(Direction::Same)}>{ "about the same" }</option>
                    <option value="down" selected={*way == Some(Direction::Down)}>{ "down" }</option>
                </select>
                <label for="predict-by">{ "by about" }</label>
                <input type="text" inputmode="decimal" id="predict-by" value={(*by).clone()} oninput={on_by} disabled={committed} />
                <span class="unit">{ "%" }</span>
                <button type="submit" id="predict-commit" disabled={committed || way.is_none()}>{ "Commit, then see" }</button>
            </form>
            { for computing }
            { for result }
        </div>
    }
}

/// A quantity's label as a row's name: "the peak body acceleration over the bump" → "Peak body
/// acceleration over the bump".
fn name(label: &str) -> String {
    // (ASCII: the labels start with a letter of it, and `char::to_uppercase` would bring
    // Unicode's case tables into the bundle, some 7 KB.)
    let rest = label.strip_prefix("the ").unwrap_or(label);
    let mut chars = rest.chars();
    chars.next().map_or_else(String::new, |c| std::iter::once(c.to_ascii_uppercase()).chain(chars).collect())
}
