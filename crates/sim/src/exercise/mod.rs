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

pub mod predict;
pub mod quantity;
pub mod variants;

pub use predict::{Change, Direction, Outcome, Prediction};
pub use quantity::{Case, Quantity};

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
fn shows_hidden(panel: &str, hidden: &[&str]) -> Option<&'static str> {
    prints(panel).iter().copied().find(|k| hidden.contains(k))
}

/// How close an answer must be.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tolerance {
    /// A fraction of the answer (`2%` is 0.02).
    Relative(f64),
    /// An amount in the answer's unit.
    Absolute(f64),
}

impl Default for Tolerance {
    fn default() -> Self {
        Tolerance::Relative(0.02)
    }
}

impl Tolerance {
    /// Reads `2%` (relative) or `0.05` (absolute); the message says what is allowed.
    pub fn parse(text: &str) -> Result<Tolerance, String> {
        let t = text.trim();
        let bad =
            || format!("tolerance \"{}\": a percentage from 0.1% to 100% (2%) or a positive amount (0.05)", short(t));
        if let Some(pct) = t.strip_suffix('%') {
            let v: f64 = pct.trim().parse().map_err(|_| bad())?;
            if !(0.1..=100.0).contains(&v) {
                return Err(bad());
            }
            Ok(Tolerance::Relative(v / 100.0))
        } else {
            let v: f64 = t.parse().map_err(|_| bad())?;
            if !(v.is_finite() && v > 0.0) {
                return Err(bad());
            }
            Ok(Tolerance::Absolute(v))
        }
    }

    /// As a link writes it.
    pub fn text(self) -> String {
        match self {
            Tolerance::Relative(f) => format!("{}%", f * 100.0),
            Tolerance::Absolute(a) => format!("{a}"),
        }
    }

    /// The allowed distance from `truth`.
    pub fn allowed(self, truth: f64) -> f64 {
        match self {
            Tolerance::Relative(f) => f * truth.abs(),
            Tolerance::Absolute(a) => a,
        }
    }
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

/// How an answer compares with the model's value. A wrong answer says which way and roughly
/// how far, never by how much exactly (that would give the answer away).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Verdict {
    /// Within the tolerance.
    Right,
    /// Outside it.
    Wrong {
        /// The answer is above the model's value.
        high: bool,
        /// How far, in words' worth of bands.
        off: Off,
    },
}

/// How far off a wrong answer is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Off {
    /// Within twice the tolerance.
    Close,
    /// Within 25 %.
    Some,
    /// Within a factor of two.
    Far,
    /// More than a factor of two (or of the wrong sign).
    VeryFar,
}

impl Verdict {
    /// Words for the student.
    pub fn text(self) -> &'static str {
        match self {
            Verdict::Right => "✔ Right, within the tolerance.",
            Verdict::Wrong { high: true, off: Off::Close } => "✘ A little high: just outside the tolerance.",
            Verdict::Wrong { high: false, off: Off::Close } => "✘ A little low: just outside the tolerance.",
            Verdict::Wrong { high: true, off: Off::Some } => "✘ Too high, by less than 25 %.",
            Verdict::Wrong { high: false, off: Off::Some } => "✘ Too low, by less than 25 %.",
            Verdict::Wrong { high: true, off: Off::Far } => "✘ Too high, by 25 % or more (less than twice the value).",
            Verdict::Wrong { high: false, off: Off::Far } => "✘ Too low, by 25 % or more (more than half the value).",
            Verdict::Wrong { high: true, off: Off::VeryFar } => "✘ Far too high: more than twice the value.",
            Verdict::Wrong { high: false, off: Off::VeryFar } => "✘ Far too low: less than half the value.",
        }
    }
}

/// Compares `answer` with `truth` within `tol`.
pub fn check(answer: f64, truth: f64, tol: Tolerance) -> Verdict {
    let allowed = tol.allowed(truth);
    let d = answer - truth;
    // The edge of the tolerance counts as within it (to rounding: 2 % of 1.2 is 0.024, and
    // 1.224 − 1.2 is a hair above it in binary); a relative tolerance on a zero answer: only
    // zero is right.
    if d.abs() <= allowed * (1.0 + 1e-9) + 1e-12 * truth.abs() || (truth == 0.0 && answer.abs() <= 1e-12) {
        return Verdict::Right;
    }
    let high = d > 0.0;
    let off = if d.abs() <= 2.0 * allowed {
        Off::Close
    } else if truth != 0.0 && answer / truth > 0.0 {
        let r = answer / truth;
        if (0.75..=1.25).contains(&r) {
            Off::Some
        } else if (0.5..=2.0).contains(&r) {
            Off::Far
        } else {
            Off::VeryFar
        }
    } else {
        Off::VeryFar
    };
    Verdict::Wrong { high, off }
}

/// Reads a typed answer: a number, a decimal comma allowed, the quantity's unit allowed after
/// it; the message says what was expected.
pub fn parse_answer(text: &str, unit: &str) -> Result<f64, String> {
    let t = text.trim();
    let t = if unit.is_empty() { t } else { t.strip_suffix(unit).unwrap_or(t).trim_end() };
    let t = if t.contains('.') { t.to_string() } else { t.replacen(',', ".", 1) };
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(if unit.is_empty() {
            "Answer: type a number, e.g. 0.25".to_string()
        } else {
            format!("Answer: type a number in {unit}, e.g. 1.25")
        }),
    }
}

fn short(s: &str) -> String {
    let mut t: String = s.chars().take(24).collect();
    if s.chars().count() > 24 {
        t.push('…');
    }
    t
}

/// A parameter key an exercise can hide: a car parameter's, or `cs` (both damper
/// coefficients). The road's are not: the panels name the bump and the speed in their words.
fn hideable(key: &str) -> Option<Vec<&'static str>> {
    if key == "cs" {
        return Some(vec![CarParam::CompressionDamping.spec().key, CarParam::ReboundDamping.spec().key]);
    }
    CarParam::ALL.iter().map(|p| p.spec().key).find(|k| *k == key).map(|k| vec![k])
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
                format!("q{i} \"{}\": not a quantity an exercise can ask (e.g. body-bounce-hz, wheel-hop-hz, peak-body-accel, ms)", short(key))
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
                    .ok_or_else(|| format!("predict \"{}\": a computed quantity (e.g. peak-body-accel, body-bounce-hz), not a parameter", short(q)))?;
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
                format!("tries \"{}\": a whole number from 0 to 20 (0: the answer only on \"Reveal\")", short(t))
            })?;
        }
        if let Some(r) = get("reveal") {
            ex.reveal = match r.trim() {
                "0" | "no" => false,
                "1" | "yes" => true,
                other => return Err(format!("reveal \"{}\": 0 or 1", short(other))),
            };
        }
        if let Some(list) = get("hide") {
            for key in list.split(',').map(str::trim).filter(|k| !k.is_empty()) {
                let keys = hideable(key).ok_or_else(|| {
                    format!("hide \"{}\": a car parameter's key (ms, mu, ks, kt, ct, cc, cr, cs)", short(key))
                })?;
                for k in keys {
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
                        .ok_or_else(|| format!("show \"{}\": panels from {}", short(key), PANELS.join(", ")))?;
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

/// Base64 with the URL-safe alphabet and no padding (RFC 4648 §5), tested against the RFC's
/// vectors: thirty lines, where the `base64` crate would be a new dependency for two functions.
mod base64url {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

    pub fn encode(bytes: &[u8]) -> String {
        let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
        for chunk in bytes.chunks(3) {
            let n = chunk.iter().enumerate().fold(0u32, |n, (i, b)| n | u32::from(*b) << (16 - 8 * i));
            for i in 0..=chunk.len() {
                out.push(char::from(ALPHABET[(n >> (18 - 6 * i) & 63) as usize]));
            }
        }
        out
    }

    pub fn decode(text: &str) -> Option<Vec<u8>> {
        let mut out = Vec::with_capacity(text.len() * 3 / 4);
        for chunk in text.as_bytes().chunks(4) {
            if chunk.len() == 1 {
                return None;
            }
            let mut n = 0u32;
            for (i, c) in chunk.iter().enumerate() {
                let v = ALPHABET.iter().position(|a| a == c)? as u32;
                n |= v << (18 - 6 * i);
            }
            for i in 0..chunk.len() - 1 {
                out.push((n >> (16 - 8 * i)) as u8);
            }
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests;
