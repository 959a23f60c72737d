//! Exercises on any model ([`Subject`]): a car and road, what is hidden, and questions the page
//! checks, all carried by a link (no server). Hidden values travel in the link base64url-encoded
//! (`hidden=`): out of sight, not secret (anyone who decodes the link can read them; the docs
//! say so).
//!
//! - [`subject`]: what a model supplies (its case, its quantities, its parameters, its panels).
//! - [`variants`]: one car per student, drawn from ranges with a seed.
//!
//! The link's keys (besides the model's own, written as its page writes them):
//!
//! ```text
//! model=exercise        the quarter car's exercise page (another model: model=KEY&exercise=1)
//! q1=KEY … q9=KEY       the questions (a quantity's key: body-bounce-hz, ms, …)
//! tol1=2%  tol1=0.05    each question's tolerance: relative (%) or absolute (the answer's unit)
//! hint1=TEXT            each question's hint (optional)
//! tries=3               wrong answers before the answer is shown (0: only on "Reveal")
//! reveal=0              no "Reveal" button and no answer shown (homework marked from the CSV)
//! hide=ms,ks            the parameters hidden (the quarter car's cs: both damper coefficients)
//! hidden=BASE64URL      their values, as a query (ms=290&ks=21000)
//! show=modes,bump       the panels shown (default: every panel that shows no hidden value)
//! title=TEXT            the exercise's heading (optional)
//! predict=KEY           predict, then reveal: the quantity whose change is predicted …
//! change=cr*2           … when this change is applied (cr*2, cs*0.5, ms:300)
//! ```

mod base64url;
pub mod check;
pub mod lms;
pub mod predict;
pub mod quarter_car;
pub mod subject;
pub mod variants;

pub use check::{Off, Tolerance, Verdict, check, parse_answer};
pub use predict::{Change, Direction, Outcome, Prediction};
pub use subject::{Printed, Quantity, Subject};

use crate::params::shortened;

/// Where an exercise's page shows a question's answer ([`Exercise::answers_on_screen`]).
#[derive(Debug, Clone, PartialEq)]
pub struct OnScreen<Q> {
    /// The question's quantity.
    pub quantity: Q,
    /// The panel that shows it (`params`: its slider).
    pub panel: &'static str,
    /// Where that panel prints another figure within the tolerance, the figure as printed.
    pub printed: Option<String>,
}

impl<Q> OnScreen<Q> {
    /// The warning, for an author: "body-bounce-hz: the equations panel prints ω1 = 8.65257
    /// rad/s, the answer within its tolerance" (the remedy is the caller's: a flag, a check box).
    pub fn text(&self, key: &str) -> String {
        match (&self.printed, self.panel) {
            (_, "params") => format!("{key}: its slider shows the answer"),
            (None, panel) => format!("{key}: the {panel} panel shows the answer"),
            (Some(figure), panel) => {
                format!("{key}: the {panel} panel prints {figure}, the answer within its tolerance")
            }
        }
    }
}

/// The most questions a link carries.
pub const MAX_QUESTIONS: usize = 9;

/// Wrong answers before the answer is shown, unless the link says.
pub const DEFAULT_TRIES: u32 = 3;

/// The first hidden parameter `panel` would show, if any.
pub fn shows_hidden<S: Subject>(panel: &str, hidden: &[&str]) -> Option<&'static str> {
    S::prints(panel).iter().copied().find(|k| hidden.contains(k))
}

/// One question.
#[derive(Debug)]
pub struct Question<S: Subject> {
    /// What is asked.
    pub quantity: S::Quantity,
    /// How close the answer must be.
    pub tolerance: Tolerance,
    /// A hint, shown on request.
    pub hint: Option<String>,
}

/// An exercise: the questions and what the student may not see (the car is the page's).
#[derive(Debug)]
pub struct Exercise<S: Subject> {
    /// Its heading.
    pub title: Option<String>,
    /// The questions, in order.
    pub questions: Vec<Question<S>>,
    /// Parameter keys hidden (each a parameter's own key: a key standing for several is stored
    /// as them).
    pub hidden: Vec<&'static str>,
    /// The panels shown (keys of [`Subject::panels`]), in page order.
    pub panels: Vec<&'static str>,
    /// Wrong answers before the answer is shown (0: only on "Reveal").
    pub tries: u32,
    /// Whether the answer can be shown at all.
    pub reveal: bool,
    /// Predict, then reveal (optional).
    pub predict: Option<Prediction<S>>,
}

// Clone and equality of any model's exercise, whatever the model's own type is (derived ones
// would ask it of the model's type).
impl<S: Subject> Clone for Question<S> {
    fn clone(&self) -> Self {
        Question { quantity: self.quantity, tolerance: self.tolerance, hint: self.hint.clone() }
    }
}

impl<S: Subject> PartialEq for Question<S> {
    fn eq(&self, o: &Self) -> bool {
        self.quantity == o.quantity && self.tolerance == o.tolerance && self.hint == o.hint
    }
}

impl<S: Subject> Clone for Exercise<S> {
    fn clone(&self) -> Self {
        Exercise {
            title: self.title.clone(),
            questions: self.questions.clone(),
            hidden: self.hidden.clone(),
            panels: self.panels.clone(),
            tries: self.tries,
            reveal: self.reveal,
            predict: self.predict,
        }
    }
}

impl<S: Subject> PartialEq for Exercise<S> {
    fn eq(&self, o: &Self) -> bool {
        self.title == o.title
            && self.questions == o.questions
            && self.hidden == o.hidden
            && self.panels == o.panels
            && self.tries == o.tries
            && self.reveal == o.reveal
            && self.predict == o.predict
    }
}

impl<S: Subject> Default for Exercise<S> {
    fn default() -> Self {
        Exercise {
            title: None,
            questions: Vec::new(),
            hidden: Vec::new(),
            panels: Vec::new(),
            tries: DEFAULT_TRIES,
            reveal: true,
            predict: None,
        }
    }
}

/// A few of a model's quantities' keys, for a message.
fn examples<S: Subject>() -> String {
    let keys: Vec<&str> = S::Quantity::all().into_iter().take(4).map(|q| q.key()).collect();
    keys.join(", ")
}

impl<S: Subject> Exercise<S> {
    /// The panels shown when a link names none: every one that shows no hidden value.
    pub fn default_panels(hidden: &[&str]) -> Vec<&'static str> {
        S::panels().iter().copied().filter(|p| shows_hidden::<S>(p, hidden).is_none()).collect()
    }

    /// Reads an exercise from a link's pairs (the car's own keys are left to the caller).
    /// `Ok(None)`: the link asks nothing (not an exercise). An error names the key and what it
    /// allows: the page then shows its notice and the ordinary page.
    pub fn from_pairs(pairs: &[(String, String)]) -> Result<Option<Exercise<S>>, String> {
        let get = |k: &str| pairs.iter().find(|(key, _)| key == k).map(|(_, v)| v.as_str());
        let mut ex = Exercise::<S>::default();
        for i in 1..=MAX_QUESTIONS {
            let Some(key) = get(&format!("q{i}")) else { continue };
            let quantity = S::Quantity::from_key(key.trim()).ok_or_else(|| {
                format!("q{i} \"{}\": not a quantity an exercise can ask (e.g. {})", shortened(key), examples::<S>())
            })?;
            let tolerance = match get(&format!("tol{i}")) {
                Some(t) => Tolerance::parse(t).map_err(|e| format!("tol{i}: {e}"))?,
                None => Tolerance::default(),
            };
            let hint = get(&format!("hint{i}"))
                .map(|h| h.chars().take(300).collect::<String>())
                .filter(|h| !h.trim().is_empty());
            ex.questions.push(Question { quantity, tolerance, hint });
        }
        ex.predict = match (get("predict"), get("change")) {
            (None, None) => None,
            (Some(q), Some(c)) => {
                let quantity = S::Quantity::from_key(q.trim()).filter(|q| q.params().is_empty()).ok_or_else(|| {
                    format!(
                        "predict \"{}\": a computed quantity (e.g. {}), not a parameter",
                        shortened(q),
                        examples::<S>()
                    )
                })?;
                Some(Prediction { change: Change::parse(c)?, quantity })
            }
            (Some(_), None) => return Err("predict: give the change too (change=cr*2)".into()),
            (None, Some(_)) => return Err("change: give the quantity to predict too (predict=peak-body-accel)".into()),
        };
        if ex.questions.is_empty() && ex.predict.is_none() {
            return Ok(None);
        }
        if let Some(t) = get("tries") {
            ex.tries = t.trim().parse::<u32>().ok().filter(|n| *n <= 20).ok_or_else(|| {
                format!("tries \"{}\": a whole number from 0 to 20 (0: the answer only on \"Reveal\")", shortened(t))
            })?;
        }
        if let Some(r) = get("reveal") {
            ex.reveal = match r.trim() {
                "0" | "no" => false,
                "1" | "yes" => true,
                other => return Err(format!("reveal \"{}\": 0 or 1", shortened(other))),
            };
        }
        if let Some(list) = get("hide") {
            for key in list.split(',').map(str::trim).filter(|k| !k.is_empty()) {
                let (_, params) = S::params(key)
                    .ok_or_else(|| format!("hide \"{}\": a parameter's key ({})", shortened(key), S::param_keys()))?;
                for k in params {
                    if !ex.hidden.contains(k) {
                        ex.hidden.push(k);
                    }
                }
            }
        }
        ex.panels = match get("show") {
            None => Exercise::<S>::default_panels(&ex.hidden),
            Some(list) => {
                let mut shown = Vec::new();
                for key in list.split(',').map(str::trim).filter(|k| !k.is_empty()) {
                    let p = S::panels().iter().copied().find(|p| *p == key).ok_or_else(|| {
                        format!("show \"{}\": panels from {}", shortened(key), S::panels().join(", "))
                    })?;
                    if let Some(k) = shows_hidden::<S>(p, &ex.hidden) {
                        return Err(format!(
                            "show: the {p} panel shows {k}, which the exercise hides (leave one of them out)"
                        ));
                    }
                    shown.push(p);
                }
                S::panels().iter().copied().filter(|p| shown.contains(p)).collect()
            }
        };
        ex.title = get("title").map(|t| t.chars().take(120).collect::<String>()).filter(|t| !t.trim().is_empty());
        Ok(Some(ex))
    }

    /// The link's pairs for this exercise on `case` (the car's and road's keys included, the
    /// hidden ones in `hidden=`), in the order the page writes them.
    pub fn to_pairs(&self, case: &S::Case) -> Vec<(String, String)> {
        let mut out: Vec<(String, String)> = S::LINK.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect();
        if let Some(t) = &self.title {
            out.push(("title".into(), t.clone()));
        }
        for (i, q) in self.questions.iter().enumerate() {
            let n = i + 1;
            out.push((format!("q{n}"), q.quantity.key().into()));
            out.push((format!("tol{n}"), q.tolerance.text()));
            if let Some(h) = &q.hint {
                out.push((format!("hint{n}"), h.clone()));
            }
        }
        if let Some(p) = &self.predict {
            out.push(("predict".into(), p.quantity.key().into()));
            out.push(("change".into(), p.change.text()));
        }
        if self.tries != DEFAULT_TRIES {
            out.push(("tries".into(), self.tries.to_string()));
        }
        if !self.reveal {
            out.push(("reveal".into(), "0".into()));
        }
        if self.panels != Exercise::<S>::default_panels(&self.hidden) {
            out.push(("show".into(), self.panels.join(",")));
        }
        let (hidden, shown): (Vec<_>, Vec<_>) =
            S::case_pairs(case).into_iter().partition(|(k, _)| self.hidden.contains(&k.as_str()));
        out.extend(shown);
        if !self.hidden.is_empty() {
            out.push(("hide".into(), self.hidden.join(",")));
            let query: Vec<String> = hidden.iter().map(|(k, v)| format!("{k}={v}")).collect();
            out.push(("hidden".into(), base64url::encode(query.join("&").as_bytes())));
        }
        out
    }

    /// The answers on `case`, in question order (a message where the model has none).
    pub fn answers(&self, case: &S::Case, settings: &crate::SolverSettings) -> Vec<Result<f64, String>> {
        self.questions.iter().map(|q| q.quantity.value(case, settings)).collect()
    }

    /// The questions whose answer a shown panel (or a visible slider) prints, or a figure
    /// within the question's tolerance of it (the answer in another unit, a resonance beside an
    /// undamped frequency) for `case`: an author's warning, since the student could read the
    /// answer off the page.
    pub fn answers_on_screen(&self, case: &S::Case) -> Vec<OnScreen<S::Quantity>> {
        let mut out = Vec::new();
        for q in &self.questions {
            let quantity = q.quantity;
            match quantity.params() {
                [] => {
                    if let Some(panel) = self.panel_showing(quantity) {
                        out.push(OnScreen { quantity, panel, printed: None });
                        continue;
                    }
                }
                keys => {
                    if !keys.iter().all(|k| self.hidden.contains(k)) {
                        out.push(OnScreen { quantity, panel: "params", printed: None });
                    }
                    continue;
                }
            }
            let Some((truth, printed)) = quantity.printed(case) else { continue };
            let mut shown = printed.into_iter().filter(|p| self.panels.contains(&p.panel));
            if let Some(p) = shown.find(|p| check(p.value, truth, q.tolerance) == Verdict::Right) {
                out.push(OnScreen { quantity, panel: p.panel, printed: Some(p.text) });
            }
        }
        out
    }

    /// The first of the exercise's panels that prints a computed quantity's value, if any.
    pub fn panel_showing(&self, q: S::Quantity) -> Option<&'static str> {
        std::iter::once(q.panel()).chain(q.also_shown_in().iter().copied()).find(|p| self.panels.contains(p))
    }
}

/// The hidden values of a link: its `hidden=` blob read back as pairs; a message when it is
/// not one this page wrote.
pub fn hidden_pairs(blob: &str) -> Result<Vec<(String, String)>, String> {
    let bad = || "hidden: the link's hidden values are damaged (copy the whole link again)".to_string();
    let bytes = base64url::decode(blob.trim()).ok_or_else(bad)?;
    let text = String::from_utf8(bytes).map_err(|_| bad())?;
    text.split('&')
        .filter(|p| !p.is_empty())
        .map(|p| p.split_once('=').map(|(k, v)| (k.to_string(), v.to_string())).ok_or_else(bad))
        .collect()
}

#[cfg(test)]
mod tests;
