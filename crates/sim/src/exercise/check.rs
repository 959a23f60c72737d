//! Checking an answer: the tolerance (relative or absolute), the verdict (which way and, in
//! bands, how far: never the distance, which would give the answer away) and the typed
//! answer's reader.

use crate::number::parse_number;
use crate::params::shortened;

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
        let bad = || {
            format!("tolerance \"{}\": a percentage from 0.1% to 100% (2%) or a positive amount (0.05)", shortened(t))
        };
        if let Some(pct) = t.strip_suffix('%') {
            let v = parse_number(pct.trim()).ok_or_else(bad)?;
            if !(0.1..=100.0).contains(&v) {
                return Err(bad());
            }
            Ok(Tolerance::Relative(v / 100.0))
        } else {
            let v = parse_number(t).ok_or_else(bad)?;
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
    match parse_number(&t) {
        Some(v) if v.is_finite() => Ok(v),
        _ => Err(if unit.is_empty() {
            "Answer: type a number, e.g. 0.25".to_string()
        } else {
            format!("Answer: type a number in {unit}, e.g. 1.25")
        }),
    }
}
