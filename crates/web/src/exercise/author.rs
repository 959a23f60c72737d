//! "Make an exercise": the car is the one on the sliders; pick what to ask (from the
//! quantities' list, each with its tolerance and hint), what to hide (the car's parameters) and
//! which panels the student sees (a panel that would print a hidden value cannot be chosen),
//! see the answers, copy the link or the embed code, or open it as a student. The link is
//! built and checked by the simulation's own reader, as `qcar exercise` builds it.

use qcar_plot::ticks::format_sig;
use qcar_sim::exercise::{DEFAULT_TRIES, Exercise, MAX_QUESTIONS, Quantity, Subject, shows_hidden};
use yew::prelude::*;

use super::ExercisePage;
use crate::dom::{checked, copy_to_clipboard, input_value, page_url, select_value};
use crate::hooks::use_worker_run;
use crate::page::PanelKind;

/// One question as the form holds it (text, checked when the link is built).
#[derive(Debug, Clone, PartialEq)]
struct Draft {
    key: &'static str,
    tolerance: String,
    hint: String,
}

impl Draft {
    /// A question asking the model's first quantity.
    fn first<S: Subject>() -> Self {
        let key = S::Quantity::all().first().map_or("", |q| q.key());
        Draft { key, tolerance: "2%".into(), hint: String::new() }
    }
}

/// The form.
#[derive(Debug, Clone, PartialEq)]
struct Form {
    title: String,
    questions: Vec<Draft>,
    hidden: Vec<&'static str>,
    shown: Vec<&'static str>,
    tries: u32,
    reveal: bool,
    /// Predict, then see: the quantity (none: no prediction) and the change as typed.
    predict: Option<&'static str>,
    change: String,
}

impl Form {
    /// An empty form for a model `S`.
    fn new<S: Subject>() -> Self {
        Form {
            title: String::new(),
            questions: vec![Draft::first::<S>()],
            hidden: Vec::new(),
            shown: S::panels().to_vec(),
            tries: DEFAULT_TRIES,
            reveal: true,
            predict: None,
            change: String::new(),
        }
    }

    /// The panels that can be shown with what is hidden.
    fn allowed<S: Subject>(&self, panel: &str) -> bool {
        shows_hidden::<S>(panel, &self.hidden).is_none()
    }

    /// The link's own pairs, read back by the simulation's reader.
    fn exercise<S: Subject>(&self) -> Result<Exercise<S>, String> {
        let mut pairs: Vec<(String, String)> = Vec::new();
        for (i, q) in self.questions.iter().enumerate() {
            let n = i + 1;
            pairs.push((format!("q{n}"), q.key.into()));
            pairs.push((format!("tol{n}"), q.tolerance.clone()));
            if !q.hint.trim().is_empty() {
                pairs.push((format!("hint{n}"), q.hint.clone()));
            }
        }
        pairs.push(("hide".into(), self.hidden.join(",")));
        let shown: Vec<&str> = self.shown.iter().copied().filter(|p| self.allowed::<S>(p)).collect();
        pairs.push(("show".into(), shown.join(",")));
        pairs.push(("tries".into(), self.tries.to_string()));
        pairs.push(("reveal".into(), if self.reveal { "1" } else { "0" }.into()));
        if !self.title.trim().is_empty() {
            pairs.push(("title".into(), self.title.clone()));
        }
        if let Some(q) = self.predict {
            pairs.push(("predict".into(), q.into()));
            pairs.push(("change".into(), self.change.clone()));
        }
        Exercise::<S>::from_pairs(&pairs)?.ok_or_else(|| "Ask at least one question.".to_string())
    }
}

/// The link of `ex` on `case` at this page's address.
fn link<S: Subject>(ex: &Exercise<S>, case: &S::Case) -> String {
    let query = form_urlencoded::Serializer::new(String::new()).extend_pairs(ex.to_pairs(case)).finish();
    format!("{}?{query}", page_url())
}

/// Puts `key` in `list` or takes it out.
fn toggle(list: &mut Vec<&'static str>, key: &'static str, on: bool) {
    list.retain(|k| *k != key);
    if on {
        list.push(key);
    }
}

/// A callback that edits the form with `f` (and forgets what was copied: it is stale).
fn editor<E: 'static>(
    form: &UseStateHandle<Form>,
    copied: &UseStateHandle<Option<&'static str>>,
    f: impl Fn(&mut Form, E) + 'static,
) -> Callback<E> {
    let (form, copied) = (form.clone(), copied.clone());
    Callback::from(move |e: E| {
        let mut next = (*form).clone();
        f(&mut next, e);
        form.set(next);
        copied.set(None);
    })
}

/// Properties of [`Author`].
#[derive(Properties)]
pub struct AuthorProps<P: ExercisePage> {
    /// The car and road on the sliders: the exercise's.
    pub case: <P::S as Subject>::Case,
}

impl<P: ExercisePage> PartialEq for AuthorProps<P> {
    fn eq(&self, o: &Self) -> bool {
        self.case == o.case
    }
}

/// "Make an exercise".
#[function_component(Author)]
pub fn author<P: ExercisePage>(props: &AuthorProps<P>) -> Html {
    let form = use_state(Form::new::<P::S>);
    let copied = use_state(|| None::<&'static str>);
    let edit = |f: fn(&mut Form, Event)| editor(&form, &copied, f);
    let on_title = editor(&form, &copied, |f, e: InputEvent| f.title = input_value(&e).chars().take(120).collect());
    let on_tries = edit(|f, e| f.tries = input_value(&e).trim().parse::<u32>().map_or(f.tries, |n| n.min(20)));
    let on_reveal = edit(|f, e| f.reveal = checked(&e));
    let on_add = editor(&form, &copied, |f, _: MouseEvent| {
        if f.questions.len() < MAX_QUESTIONS {
            f.questions.push(Draft::first::<P::S>());
        }
    });
    let on_predict = edit(|f, e| f.predict = <P::S as Subject>::Quantity::from_key(&select_value(&e)).map(|q| q.key()));
    let on_change = editor(&form, &copied, |f, e: InputEvent| f.change = input_value(&e).chars().take(40).collect());
    let predictable: Vec<<P::S as Subject>::Quantity> =
        <P::S as Subject>::Quantity::all().into_iter().filter(|q| q.params().is_empty()).collect();
    let exercise = form.exercise::<P::S>();
    // The answers on screen once per exercise and car (an asked frequency computes a frequency
    // response), not on every render (each keystroke in a hint).
    let warnings = use_memo((exercise.as_ref().ok().cloned(), props.case.clone()), |(ex, case)| {
        ex.as_ref().map_or_else(Vec::new, |ex| {
            ex.answers_on_screen(case)
                .into_iter()
                .map(|o| {
                    let key = o.quantity.key();
                    if o.panel == "params" { format!("{} (hide it)", o.text(key)) } else { o.text(key) }
                })
                .collect::<Vec<String>>()
        })
    });
    // The answers once the sliders rest (a bump run, a design map: not on every move).
    let settled = crate::hooks::use_debounced(props.case.clone(), 200);
    let asked = exercise.as_ref().ok().map(|e| super::served::asked(e, &settled));
    let job = use_worker_run(asked.clone(), P::RUNS, super::served::ANSWERS, |_, a: Vec<Result<f64, String>>| a);
    let answers: Vec<Result<f64, String>> = match (&job.shown, &job.error) {
        (_, Some((q, msg))) if Some(q) == asked.as_ref() => vec![Err(msg.clone()); form.questions.len()],
        (Some((q, a)), _) if Some(q) == asked.as_ref() => (**a).clone(),
        _ => Vec::new(),
    };
    let question_row = |i: usize, q: &Draft| {
        // An edit of question i's draft.
        let draft = |f: fn(&mut Draft, String)| {
            editor(&form, &copied, move |form: &mut Form, text: String| {
                if let Some(d) = form.questions.get_mut(i) {
                    f(d, text);
                }
            })
        };
        let on_key = draft(|d, key| {
            if let Some(q) = <P::S as Subject>::Quantity::from_key(&key) {
                d.key = q.key();
            }
        })
        .reform(|e: Event| select_value(&e));
        let on_tol = draft(|d, t| d.tolerance = t).reform(|e: InputEvent| input_value(&e));
        let on_hint = draft(|d, t| d.hint = t.chars().take(300).collect()).reform(|e: InputEvent| input_value(&e));
        let on_remove = editor(&form, &copied, move |f, _: MouseEvent| {
            if f.questions.len() > 1 {
                f.questions.remove(i);
            }
        });
        let n = i + 1;
        let answer = match answers.get(i) {
            Some(Ok(v)) => {
                let unit = <P::S as Subject>::Quantity::from_key(q.key).map_or("", |q| q.unit());
                format!("answer {} {unit}", format_sig(*v, 4))
            }
            Some(Err(msg)) => msg.clone(),
            None => String::new(),
        };
        html! {
            <fieldset class="author-question" key={n}>
                <legend>{ format!("Question {n}") }</legend>
                <label class="row">{ "Ask " }
                    <select id={format!("author-q{n}")} onchange={on_key}>
                        { for <P::S as Subject>::Quantity::all().into_iter().map(|x| html! {
                            <option value={x.key()} selected={x.key() == q.key}>{ format!("{} ({})", x.label(), if x.unit().is_empty() { "ratio" } else { x.unit() }) }</option>
                        }) }
                    </select>
                </label>
                <label class="row">{ "Tolerance " }
                    <input type="text" id={format!("author-tol{n}")} value={q.tolerance.clone()} oninput={on_tol} placeholder="2% or 0.05" />
                </label>
                <label class="row">{ "Hint " }
                    <input type="text" id={format!("author-hint{n}")} value={q.hint.clone()} oninput={on_hint} placeholder="optional" />
                </label>
                <p class="note" id={format!("author-answer{n}")}>{ answer }</p>
                <button type="button" class="small" onclick={on_remove} disabled={form.questions.len() == 1}>{ "Remove" }</button>
            </fieldset>
        }
    };
    let hide_box = |key: &'static str| {
        let on = editor(&form, &copied, move |f, e: Event| toggle(&mut f.hidden, key, checked(&e)));
        let symbol = <P::S as Subject>::spec(key).map_or(key, |s| s.symbol);
        html! {
            <label class="check" key={key}><input type="checkbox" id={format!("author-hide-{key}")} checked={form.hidden.contains(&key)} onchange={on} />
                { format!(" {symbol}") }</label>
        }
    };
    let show_box = |panel: &'static str| {
        let allowed = form.allowed::<P::S>(panel);
        let on = editor(&form, &copied, move |f, e: Event| toggle(&mut f.shown, panel, checked(&e)));
        let title = P::Panel::from_key(panel).map_or(panel, |p| p.title());
        html! {
            <label class="check" key={panel}><input type="checkbox" id={format!("author-show-{panel}")}
                checked={allowed && form.shown.contains(&panel)} disabled={!allowed} onchange={on} />
                { format!(" {title}") }{ if allowed { "" } else { " (prints a hidden value)" } }</label>
        }
    };
    let (result, on_copy, on_embed, preview) = match &exercise {
        Ok(ex) => {
            let url = link(ex, &props.case);
            let warnings = (*warnings).clone();
            let on_copy = {
                let (url, copied) = (url.clone(), copied.clone());
                Callback::from(move |_: MouseEvent| {
                    copy_to_clipboard(&url);
                    copied.set(Some("link"));
                })
            };
            // The embed sizes itself, as every page's does (the resize script after the iframe).
            let code = crate::publish::iframe_code(&url, "exercise", 900);
            let on_embed = {
                let (code, copied) = (code.clone(), copied.clone());
                Callback::from(move |_: MouseEvent| {
                    copy_to_clipboard(&code);
                    copied.set(Some("embed"));
                })
            };
            let result = html! {
                <>
                    { for warnings.into_iter().map(|w| html! { <p class="note warn">{ format!("Note: {w} (a reading exercise may want that).") }</p> }) }
                    <label class="row">{ "Link " }<input type="text" id="author-link" readonly=true value={url.clone()} /></label>
                    if *copied == Some("embed") {
                        <textarea id="author-embed" readonly=true rows="3" value={code} />
                    }
                </>
            };
            (result, Some(on_copy), Some(on_embed), Some(url))
        }
        Err(msg) => {
            (html! { <div class="notice" role="alert" id="author-error">{ msg.clone() }</div> }, None, None, None)
        }
    };
    html! {
        <section class="panel author" id="author-panel" aria-label="Make an exercise">
            <h2>{ "Make an exercise" }</h2>
            <p class="note">{ "The car is the one on the sliders. The student sees the questions, the panels and sliders you leave, and checks each answer on the page; hidden values travel in the link encoded, out of sight but not secret. For one variant per student: qcar exercise --variants (docs/instructors.md)." }</p>
            <label class="row">{ "Title " }<input type="text" id="author-title" value={form.title.clone()} oninput={on_title} placeholder="optional" /></label>
            { for form.questions.iter().enumerate().map(|(i, q)| question_row(i, q)) }
            <button type="button" class="small" id="author-add" onclick={on_add} disabled={form.questions.len() >= MAX_QUESTIONS}>{ "Add a question" }</button>
            <h3>{ "Predict, then see (optional)" }</h3>
            <label class="row">{ "Predict the change of " }
                <select id="author-predict" onchange={on_predict}>
                    <option value="" selected={form.predict.is_none()}>{ "(no prediction)" }</option>
                    { for predictable.into_iter().map(|q| html! { <option value={q.key()} selected={form.predict == Some(q.key())}>{ q.label() }</option> }) }
                </select>
            </label>
            if form.predict.is_some() {
                <label class="row">{ "when " }<input type="text" id="author-change" value={form.change.clone()} oninput={on_change}
                    placeholder={format!("a parameter (KEY*FACTOR or KEY:VALUE): {}", <P::S as Subject>::param_keys())} /></label>
            }
            <h3>{ "Hide" }</h3>
            <div class="checks">{ for <P::S as Subject>::hideable().into_iter().map(hide_box) }</div>
            <h3>{ "Panels the student sees" }</h3>
            <div class="checks">{ for <P::S as Subject>::panels().iter().copied().map(show_box) }</div>
            <label class="row">{ "Wrong tries before the answer is shown (0: only on Reveal) " }
                <input type="number" id="author-tries" min="0" max="20" step="1" value={form.tries.to_string()} onchange={on_tries} /></label>
            <label class="check"><input type="checkbox" id="author-reveal" checked={form.reveal} onchange={on_reveal} />{ " the student can see the answers" }</label>
            { result }
            <div class="buttons">
                <button type="button" id="author-copy" onclick={on_copy.unwrap_or_default()} disabled={preview.is_none()}>{ "Copy link" }</button>
                <button type="button" id="author-copy-embed" onclick={on_embed.unwrap_or_default()} disabled={preview.is_none()}>{ "Copy embed code" }</button>
                if let Some(url) = preview {
                    <a class="button" id="author-preview" href={url} target="_blank" rel="noopener">{ "Open as a student ↗" }</a>
                }
                <span class="copied" role="status" aria-live="polite">{ match *copied { Some("link") => "Link copied", Some(_) => "Embed code copied", None => "" } }</span>
            </div>
        </section>
    }
}
