//! The exercise, a mode of any model's page (`page::layer::Mode`): the link read once at start
//! (its hidden values merged back, the car read by the model's own link reader), the questions
//! beside the parameters, the sliders and panels it leaves the student, "Back to the exercise's
//! car"; with no question, "Make an exercise" of the car on the sliders.

use std::cell::Cell;
use std::rc::Rc;

use qcar_sim::exercise::{Exercise, Subject, hidden_pairs};
use yew::prelude::*;

use super::ExercisePage;
use super::author::Author;
use super::predict::PredictCard;
use super::questions::QuestionCard;
use super::scorm::Lms;
use super::served;
use crate::components::param_slider::Locked;
use crate::hooks::use_worker_run;
use crate::page::layer::Mode;
use crate::page::link::{decode, query, query_pairs};
use crate::page::{PageAction, PageState, PanelKind};
use qcar_sim::exercise::Outcome;
use qcar_sim::exercise::lms::scorm::Outcome as LmsOutcome;

/// What the link gives: the exercise (none when it is malformed: then the notice says why and
/// the page is the car without it) and the page as handed out.
pub struct Opened<P: ExercisePage> {
    /// The exercise.
    pub exercise: Option<Exercise<P::S>>,
    /// The car and road as handed out (the link's notices in its notice).
    pub page: PageState<P>,
}

/// Reads an exercise link's query.
pub fn open<P: ExercisePage>(q: &str) -> Opened<P> {
    let (mut pairs, mut notices) = query_pairs(q);
    let blob = pairs.iter().find(|(k, _)| k == "hidden").map(|(_, v)| v.clone());
    let exercise = Exercise::<P::S>::from_pairs(&pairs).and_then(|ex| {
        match (&ex, blob) {
            (Some(e), Some(b)) if !e.hidden.is_empty() => {
                let hidden = hidden_pairs(&b)?;
                // Only the keys the exercise hides (a tampered blob cannot set others).
                pairs.retain(|(k, _)| !e.hidden.contains(&k.as_str()));
                pairs.extend(hidden.into_iter().filter(|(k, _)| e.hidden.contains(&k.as_str())));
            }
            (Some(e), None) if !e.hidden.is_empty() => {
                return Err("hidden: the link hides values but does not carry them (copy the whole link again)".into());
            }
            _ => {}
        }
        Ok(ex)
    });
    let exercise = match exercise {
        Ok(ex) => ex,
        Err(msg) => {
            notices
                .push(format!("This exercise link is damaged ({msg}); the page shows the car without the exercise."));
            None
        }
    };
    // The car's own keys, read as the model's page reads them (no embed: an exercise is the
    // whole page).
    pairs.retain(|(k, _)| k != "embed" && k != "controls");
    let (mut page, _, more) = decode::<P>(&query(&pairs));
    notices.extend(more);
    if !notices.is_empty() {
        page.notice = Some(notices.join(" · "));
    }
    Opened { exercise, page }
}

/// The panels shown, in page order.
pub fn panels<P: ExercisePage>(exercise: Option<&Exercise<P::S>>) -> Vec<P::Panel> {
    let keys: Vec<&str> = match exercise {
        Some(e) => e.panels.clone(),
        None => P::S::panels().to_vec(),
    };
    P::Panel::ALL.iter().copied().filter(|p| keys.contains(&p.key())).collect()
}

/// The exercise as a mode of its page (no tool that could print a hidden value).
pub struct ExerciseLayer<P: ExercisePage> {
    /// The exercise (none: "Make an exercise").
    pub exercise: Option<Exercise<P::S>>,
    /// The page as handed out (what "Back to the exercise's car" restores).
    pub handed_out: PageState<P>,
    /// Whether its prediction has been committed (shared with the questions, which commit it).
    committed: Rc<Cell<bool>>,
    /// The controls a prediction not yet committed locks: those of the parameters its change
    /// sets (`cs` for the quarter car's `cr`, which moves both), so that moving them cannot show
    /// the result before the prediction is made.
    lock: Rc<dyn Fn(&str) -> bool>,
}

impl<P: ExercisePage> ExerciseLayer<P> {
    /// The mode of `exercise` on the page as handed out.
    pub fn new(exercise: Option<Exercise<P::S>>, handed_out: PageState<P>) -> Self {
        let changed: Vec<&'static str> = exercise
            .as_ref()
            .and_then(|e| e.predict)
            .and_then(|p| P::S::params(p.change.key))
            .map_or_else(Vec::new, |(_, keys)| keys.to_vec());
        let lock = Rc::new(move |key: &str| {
            P::S::params(key).is_some_and(|(_, keys)| keys.iter().any(|k| changed.contains(k)))
        });
        Self { exercise, handed_out, committed: Rc::new(Cell::new(false)), lock }
    }
}

impl<P: ExercisePage> Mode<P> for ExerciseLayer<P> {
    const TOOLS: bool = false;

    fn heading(&self) -> String {
        format!("{} · exercise", P::HEADING)
    }

    fn above(&self, page: &PageState<P>, dispatch: &UseReducerDispatcher<PageState<P>>) -> Html {
        match &self.exercise {
            Some(e) => html! {
                <Questions<P> exercise={e.clone()} handed_out={self.handed_out.clone()} dispatch={dispatch.clone()}
                    committed={self.committed.clone()} />
            },
            None => html! { <Author<P> case={P::case(&page.model)} /> },
        }
    }

    fn buttons(&self, dispatch: &UseReducerDispatcher<PageState<P>>) -> Html {
        let (d, back) = (dispatch.clone(), self.handed_out.linked());
        let onclick = Callback::from(move |_: MouseEvent| d.dispatch(PageAction::Load(Box::new(back.clone()))));
        html! { <button type="button" id="back-to-exercise" {onclick}>{ "Back to the exercise's car" }</button> }
    }

    fn panels(&self) -> Vec<P::Panel> {
        panels::<P>(self.exercise.as_ref())
    }

    fn hidden(&self) -> Vec<&'static str> {
        self.exercise.as_ref().map(|e| e.hidden.clone()).unwrap_or_default()
    }

    fn class(&self) -> Option<&'static str> {
        Some("exercise-page")
    }

    fn locked(&self) -> Locked {
        let pending = self.exercise.as_ref().is_some_and(|e| e.predict.is_some()) && !self.committed.get();
        Locked { pending, test: self.lock.clone(), why: "Locked until you commit your prediction below" }
    }
}

/// Properties of [`Questions`].
#[derive(Properties)]
struct QuestionsProps<P: ExercisePage> {
    exercise: Exercise<P::S>,
    handed_out: PageState<P>,
    dispatch: UseReducerDispatcher<PageState<P>>,
    /// Set when the prediction is committed (the mode's lock lifts).
    committed: Rc<Cell<bool>>,
}

impl<P: ExercisePage> PartialEq for QuestionsProps<P> {
    fn eq(&self, o: &Self) -> bool {
        self.exercise == o.exercise
            && self.handed_out == o.handed_out
            && self.dispatch == o.dispatch
            && Rc::ptr_eq(&self.committed, &o.committed)
    }
}

/// The questions: the answers computed once for the car as handed out, each card with its own
/// tries; predict, then see (committed: the changed car on the page, the car handed out pinned).
#[function_component(Questions)]
fn questions<P: ExercisePage>(props: &QuestionsProps<P>) -> Html {
    let e = &props.exercise;
    let case = P::case(&props.handed_out.model);
    // The answers and the prediction's two runs on the model's runs worker, for the exercise's
    // own link on the car as handed out.
    let asked = served::asked(e, &case);
    let answers = use_worker_run(Some(asked.clone()), P::RUNS, served::ANSWERS, |_, a: Vec<Result<f64, String>>| a);
    let answer = |i: usize| match (&answers.shown, &answers.error) {
        (_, Some((q, msg))) if *q == asked => Some(Err(msg.clone())),
        (Some((q, a)), _) if *q == asked => a.get(i).cloned(),
        _ => None,
    };
    let committed = use_state(|| false);
    let prediction = e.predict;
    // Its two runs only once committed: nothing is shown before, and the start stays light.
    let outcome = use_worker_run(
        prediction.filter(|_| *committed).map(|_| asked.clone()),
        P::RUNS,
        served::OUTCOME,
        |_, o: Result<Outcome, String>| o,
    );
    let outcome = match (&outcome.shown, &outcome.error) {
        (_, Some((_, msg))) => Some(Err(msg.clone())),
        (Some((_, o)), _) => Some((**o).clone()),
        _ => None,
    };
    let on_commit = {
        let (committed, d, handed_out) = (committed.clone(), props.dispatch.clone(), props.handed_out.clone());
        let shared = props.committed.clone();
        Callback::from(move |()| {
            committed.set(true);
            shared.set(true);
            if let Some(changed) = prediction.and_then(|p| p.change.apply(&P::case(&handed_out.model)).ok()) {
                let model = P::with_case(&handed_out.model, &changed);
                let page = PageState { model, baseline: Some(P::pin(&handed_out.model)), ..handed_out.linked() };
                d.dispatch(PageAction::Load(Box::new(page)));
            }
        })
    };
    // Inside an LMS's SCORM player: the score as the student checks answers, finished on leaving.
    let lms = use_memo((), |_| Lms::start().map(Rc::new));
    let outcomes = use_mut_ref(|| vec![LmsOutcome::Open; e.questions.len()]);
    let on_outcome = {
        let (lms, outcomes) = (lms.clone(), outcomes.clone());
        Callback::from(move |(i, o): (usize, LmsOutcome)| {
            let mut all = outcomes.borrow_mut();
            let Some(was) = all.get(i).copied() else { return };
            all[i] = was.then(o);
            if all[i] != was {
                if let Some(l) = &*lms {
                    l.report(&all);
                }
            }
        })
    };
    {
        let lms = lms.clone();
        use_effect_with((), move |_| {
            let listener = (*lms)
                .clone()
                .zip(web_sys::window())
                .map(|(l, w)| gloo_events::EventListener::new(&w, "pagehide", move |_| l.finish()));
            move || drop(listener)
        });
    }
    let title = e.title.clone().unwrap_or_else(|| "Exercise".into());
    html! {
        <section class="panel exercise" id="exercise-panel" aria-label="Questions">
            <h2>{ title }</h2>
            { for e.questions.iter().enumerate().map(|(i, q)| html! {
                <QuestionCard<P::S> key={i} index={i + 1} question={q.clone()} answer={answer(i)}
                    tries={e.tries} reveal={e.reveal} on_outcome={on_outcome.clone()} />
            }) }
            if let Some(p) = prediction {
                <PredictCard<P::S> prediction={p} committed={*committed} {outcome} {on_commit} />
            }
            <p class="note">{ "The answers are the model's for the car as handed out: move the sliders to explore, then \"Back to the exercise's car\". Hidden values travel in the link encoded, out of sight but not secret." }</p>
        </section>
    }
}
