//! One question: what is asked (in which unit, within what), the box labelled "Answer" (Enter
//! or "Check" submits), the verdict (which way and roughly how far, never the answer), the
//! hint, and after the set number of wrong tries or on "Reveal" the answer and its working.

use qcar_plot::ticks::format_sig;
use qcar_sim::exercise::lms::scorm::Outcome;
use qcar_sim::exercise::{Quantity, Question, Subject, Tolerance, Verdict, check, parse_answer};
use yew::prelude::*;

use crate::dom::input_value;

/// Properties of [`QuestionCard`].
#[derive(Properties, PartialEq)]
pub struct QuestionCardProps<S: Subject + PartialEq> {
    /// Its number, from 1.
    pub index: usize,
    /// The question.
    pub question: Question<S>,
    /// The model's answer for the car as handed out (a message when it has none).
    pub answer: Option<Result<f64, String>>,
    /// Wrong answers before the answer is shown (0: only on "Reveal").
    pub tries: u32,
    /// Whether the answer can be shown.
    pub reveal: bool,
    /// Hears (index from 0, outcome) as the question is checked right or its answer shown.
    #[prop_or_default]
    pub on_outcome: Callback<(usize, Outcome)>,
}

/// A tolerance as the question states it.
fn within<S: Subject>(q: &Question<S>) -> String {
    match q.tolerance {
        Tolerance::Relative(_) => format!("within {}", q.tolerance.text()),
        Tolerance::Absolute(a) => format!("within ±{} {}", format_sig(a, 3), q.quantity.unit()),
    }
}

/// One question.
#[function_component(QuestionCard)]
pub fn question_card<S: Subject + PartialEq>(props: &QuestionCardProps<S>) -> Html {
    let q = &props.question;
    let n = props.index;
    let text = use_state(String::new);
    let verdict = use_state(|| None::<Result<Verdict, String>>);
    let wrong = use_state(|| 0u32);
    let revealed = use_state(|| false);
    let unit = q.quantity.unit();
    let on_input = {
        let text = text.clone();
        Callback::from(move |e: InputEvent| text.set(input_value(&e)))
    };
    let on_submit = {
        let (text, verdict, wrong, answer, tol) =
            (text.clone(), verdict.clone(), wrong.clone(), props.answer.clone(), q.tolerance);
        Callback::from(move |e: SubmitEvent| {
            e.prevent_default();
            let v = match (&answer, parse_answer(&text, unit)) {
                (_, Err(msg)) => Err(msg),
                (Some(Ok(truth)), Ok(a)) => Ok(check(a, *truth, tol)),
                (Some(Err(msg)), _) => Err(format!("The model has no answer here: {msg}")),
                (None, _) => Err("The answer is still being computed.".into()),
            };
            if matches!(v, Ok(Verdict::Wrong { .. })) {
                wrong.set(*wrong + 1);
            }
            verdict.set(Some(v));
        })
    };
    let on_reveal = {
        let revealed = revealed.clone();
        Callback::from(move |_: MouseEvent| revealed.set(true))
    };
    let right = matches!(*verdict, Some(Ok(Verdict::Right)));
    let shown = props.reveal && (*revealed || (props.tries > 0 && *wrong >= props.tries));
    {
        let (cb, i) = (props.on_outcome.clone(), n - 1);
        use_effect_with((right, shown), move |&(right, shown)| match (right, shown) {
            (true, _) => cb.emit((i, Outcome::Right)),
            (false, true) => cb.emit((i, Outcome::Failed)),
            _ => {}
        });
    }
    let verdict_text = match &*verdict {
        None => String::new(),
        Some(Ok(v)) => v.text().to_string(),
        Some(Err(msg)) => msg.clone(),
    };
    let unit_text = if unit.is_empty() { String::new() } else { format!(" ({unit})") };
    let answer_text = match &props.answer {
        Some(Ok(v)) => format!("{} {unit}", format_sig(*v, 4)),
        Some(Err(msg)) => msg.clone(),
        None => "…".into(),
    };
    let tries_text = match (props.reveal, props.tries) {
        (false, _) => "Your instructor marks this one: the page checks, but shows no answer.".to_string(),
        (true, 0) => "The answer is shown on \"Reveal\".".to_string(),
        (true, t) => format!("The answer is shown after {t} wrong tries, or on \"Reveal\"."),
    };
    let id = |what: &str| format!("q{n}-{what}");
    let computing = props.answer.is_none();
    html! {
        <div class={classes!("question", right.then_some("right"))} id={id("card")}>
            <p class="ask" id={id("text")}>{ format!("{n}. What is {}{unit_text}? Answer {}.", q.quantity.label(), within(q)) }</p>
            <form class="answer-row" onsubmit={on_submit}>
                <label for={id("answer")}>{ "Answer" }</label>
                <input type="text" inputmode="decimal" id={id("answer")} autocomplete="off" value={(*text).clone()} oninput={on_input} />
                <span class="unit">{ unit }</span>
                // Until the model's answer is in (made on its worker: a bump run can take a while).
                <button type="submit" id={id("check")} disabled={computing}>{ if computing { "Computing…" } else { "Check" } }</button>
                if props.reveal && !shown {
                    <button type="button" class="small" id={id("reveal")} onclick={on_reveal} disabled={computing}>{ "Reveal" }</button>
                }
            </form>
            <p class={classes!("verdict", right.then_some("ok"))} id={id("verdict")} role="status" aria-live="polite">{ verdict_text }</p>
            <p class="note">{ format!("{tries_text} Wrong so far: {}.", *wrong) }</p>
            if let Some(hint) = q.hint.clone() {
                <details class="hint" id={id("hint")}><summary>{ "Hint" }</summary><p>{ hint }</p></details>
            }
            if shown {
                <div class="revealed" id={id("answer-shown")}>
                    <p><strong>{ "Answer: " }</strong><span id={id("value")}>{ answer_text }</span></p>
                    <p class="note">{ q.quantity.working() }</p>
                </div>
            }
        </div>
    }
}
