//! Exercises: a car and road, what is hidden, and questions the page checks, all carried by a
//! link (no server). Hidden values travel in the link base64url-encoded (`hidden=`): out of
//! sight, not secret (anyone who decodes the link can read them; the docs say so).
//!
//! - [`quantity`]: what can be asked, each computed by the function its panel uses.
//! - [`variants`]: one car per student, drawn from ranges with a seed.
//!
//! The link's keys (besides the car's and the road's own, written as the page writes them):
//!
//! ```text
//! model=exercise        the exercise page
//! q1=KEY … q9=KEY       the questions (a quantity's key: body-bounce-hz, ms, …)
//! tol1=2%  tol1=0.05    each question's tolerance: relative (%) or absolute (the answer's unit)
//! hint1=TEXT            each question's hint (optional)
//! tries=3               wrong answers before the answer is shown (0: only on "Reveal")
//! reveal=0              no "Reveal" button and no answer shown (homework marked from the CSV)
//! hide=ms,ks            the parameters hidden (cs: both damper coefficients)
//! hidden=BASE64URL      their values, as a query (ms=290&ks=21000)
//! show=modes,bump       the panels shown (default: every panel that shows no hidden value)
//! title=TEXT            the exercise's heading (optional)
//! predict=KEY           predict, then reveal: the quantity whose change is predicted …
//! change=cr*2           … when this change is applied (cr*2, cs*0.5, ms:300)
//! ```

mod base64url;
pub mod check;
pub mod predict;
pub mod quantity;
pub mod variants;

pub use check::{Off, Tolerance, Verdict, check, parse_answer};
pub use predict::{Change, Direction, Outcome, Prediction};
pub use quantity::{Case, Quantity};

use crate::params::shortened;
use crate::quarter_car::CarParam;

/// The most questions a link carries.
pub const MAX_QUESTIONS: usize = 9;

/// Wrong answers before the answer is shown, unless the link says.
pub const DEFAULT_TRIES: u32 = 3;

/// The panels an exercise page can show, in page order.
pub const PANELS: [&str; 5] = ["equations", "modes", "frf", "bump", "random"];

/// The parameters a panel prints or plots as they are: it is left out while one of them is
/// hidden. The equations print every one; the modes' table names the mean damper Cs; the
/// random road's design map marks the current Cs and Ks. (The bump panel's damper-coefficient
/// and force–velocity charts and its schematic's label are left out by the page itself.)
pub fn prints(panel: &str) -> &'static [&'static str] {
    match panel {
        "equations" => &["ms", "mu", "ks", "kt", "ct", "cc", "cr"],
        "modes" => &["cc", "cr"],
        "random" => &["ks", "cc", "cr"],
        _ => &[],
    }
}

/// The first hidden parameter `panel` would show, if any.
pub fn shows_hidden(panel: &str, hidden: &[&str]) -> Option<&'static str> {
    prints(panel).iter().copied().find(|k| hidden.contains(k))
}

/// One question.
#[derive(Debug, Clone, PartialEq)]
pub struct Question {
    /// What is asked.
    pub quantity: Quantity,
    /// How close the answer must be.
    pub tolerance: Tolerance,
    /// A hint, shown on request.
    pub hint: Option<String>,
}

/// An exercise: the questions and what the student may not see (the car is the page's).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Exercise {
    /// Its heading.
    pub title: Option<String>,
    /// The questions, in order.
    pub questions: Vec<Question>,
    /// Parameter keys hidden (never `cs`: it is stored as `cc` and `cr`).
    pub hidden: Vec<&'static str>,
    /// The panels shown (keys of [`PANELS`]), in page order.
    pub panels: Vec<&'static str>,
    /// Wrong answers before the answer is shown (0: only on "Reveal").
    pub tries: u32,
    /// Whether the answer can be shown at all.
    pub reveal: bool,
    /// Predict, then reveal (optional).
    pub predict: Option<Prediction>,
}

static CAR_PARAMS: [CarParam; 7] = CarParam::ALL;
static DAMPER: [CarParam; 2] = [CarParam::CompressionDamping, CarParam::ReboundDamping];

/// The car parameters a key names: a car parameter's own key, or `cs` (both damper
/// coefficients): what an exercise can hide, vary and change. The road's cannot be hidden:
/// the panels name the bump and the speed in their words.
pub fn car_params(key: &str) -> Option<&'static [CarParam]> {
    if key == "cs" {
        return Some(&DAMPER);
    }
    CAR_PARAMS.iter().position(|p| p.spec().key == key).map(|i| std::slice::from_ref(&CAR_PARAMS[i]))
}

impl Exercise {
    /// The panels shown when a link names none: every one that shows no hidden value.
    pub fn default_panels(hidden: &[&str]) -> Vec<&'static str> {
        PANELS.into_iter().filter(|p| shows_hidden(p, hidden).is_none()).collect()
    }

    /// Reads an exercise from a link's pairs (the car's own keys are left to the caller).
    /// `Ok(None)`: the link asks nothing (not an exercise). An error names the key and what it
    /// allows: the page then shows its notice and the ordinary page.
    pub fn from_pairs(pairs: &[(String, String)]) -> Result<Option<Exercise>, String> {
        let get = |k: &str| pairs.iter().find(|(key, _)| key == k).map(|(_, v)| v.as_str());
        let mut ex = Exercise { tries: DEFAULT_TRIES, reveal: true, ..Exercise::default() };
        for i in 1..=MAX_QUESTIONS {
            let Some(key) = get(&format!("q{i}")) else { continue };
            let quantity = Quantity::from_key(key.trim()).ok_or_else(|| {
                format!("q{i} \"{}\": not a quantity an exercise can ask (e.g. body-bounce-hz, wheel-hop-hz, peak-body-accel, ms)", shortened(key))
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
                let quantity = Quantity::from_key(q.trim())
                    .filter(|q| !matches!(q, Quantity::Param(_) | Quantity::MeanDamping))
                    .ok_or_else(|| format!("predict \"{}\": a computed quantity (e.g. peak-body-accel, body-bounce-hz), not a parameter", shortened(q)))?;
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
                let params = car_params(key).ok_or_else(|| {
                    format!("hide \"{}\": a car parameter's key (ms, mu, ks, kt, ct, cc, cr, cs)", shortened(key))
                })?;
                for k in params.iter().map(|p| p.spec().key) {
                    if !ex.hidden.contains(&k) {
                        ex.hidden.push(k);
                    }
                }
            }
        }
        ex.panels = match get("show") {
            None => Exercise::default_panels(&ex.hidden),
            Some(list) => {
                let mut shown = Vec::new();
                for key in list.split(',').map(str::trim).filter(|k| !k.is_empty()) {
                    let p = PANELS
                        .into_iter()
                        .find(|p| *p == key)
                        .ok_or_else(|| format!("show \"{}\": panels from {}", shortened(key), PANELS.join(", ")))?;
                    if let Some(k) = shows_hidden(p, &ex.hidden) {
                        return Err(format!(
                            "show: the {p} panel shows {k}, which the exercise hides (leave one of them out)"
                        ));
                    }
                    shown.push(p);
                }
                PANELS.into_iter().filter(|p| shown.contains(p)).collect()
            }
        };
        ex.title = get("title").map(|t| t.chars().take(120).collect::<String>()).filter(|t| !t.trim().is_empty());
        Ok(Some(ex))
    }

    /// The link's pairs for this exercise on `case` (the car's and road's keys included, the
    /// hidden ones in `hidden=`), in the order the page writes them.
    pub fn to_pairs(&self, case: &Case) -> Vec<(String, String)> {
        let mut out = vec![("model".to_string(), "exercise".to_string())];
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
        if self.panels != Exercise::default_panels(&self.hidden) {
            out.push(("show".into(), self.panels.join(",")));
        }
        let (hidden, shown): (Vec<_>, Vec<_>) =
            case_pairs(case).into_iter().partition(|(k, _)| self.hidden.contains(&k.as_str()));
        out.extend(shown);
        if !self.hidden.is_empty() {
            out.push(("hide".into(), self.hidden.join(",")));
            let query: Vec<String> = hidden.iter().map(|(k, v)| format!("{k}={v}")).collect();
            out.push(("hidden".into(), base64url::encode(query.join("&").as_bytes())));
        }
        out
    }

    /// The answers on `case`, in question order (a message where the model has none).
    pub fn answers(&self, case: &Case, settings: &crate::SolverSettings) -> Vec<Result<f64, String>> {
        self.questions.iter().map(|q| q.quantity.value(case, settings)).collect()
    }

    /// The questions whose answer a shown panel (or a visible slider) prints: an author's
    /// warning, since the student could read the answer off the page.
    pub fn answers_on_screen(&self) -> Vec<Quantity> {
        self.questions
            .iter()
            .map(|q| q.quantity)
            .filter(|q| match q {
                Quantity::Param(p) => !self.hidden.contains(&p.spec().key),
                Quantity::MeanDamping => !(self.hidden.contains(&"cc") && self.hidden.contains(&"cr")),
                q => self.panels.contains(&q.panel()),
            })
            .collect()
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

/// The car's and the road's pairs as the page writes them (shortest round-trip numbers).
pub fn case_pairs(case: &Case) -> Vec<(String, String)> {
    let mut out = Vec::new();
    case.input.link_pairs("", &mut out);
    out.push(("class".into(), case.class.key().into()));
    out
}

#[cfg(test)]
mod tests;
