//! Exercises into a course's learning management system without a server: a bank of variants
//! (each variant its link and its questions' answers) written as a Moodle XML question bank
//! ([`moodle`]), a QTI 1.2 question bank that Canvas imports ([`qti`]), and the manifest of a
//! SCORM 1.2 package whose one SCO is the exercise's page ([`scorm`]). Text only: the command
//! line zips the files.
//!
//! Tolerances are absolute, in the question's unit (Moodle's numerical questions and Canvas's
//! exact answers with a margin both are): a relative tolerance is taken of each variant's own
//! answer, so the LMS accepts exactly what the page's own check accepts.

pub mod moodle;
pub mod qti;
pub mod scorm;
mod xml;

use super::{Exercise, Quantity, Subject};

/// One question of a variant, as an LMS asks it.
#[derive(Debug, Clone, PartialEq)]
pub struct Asked {
    /// What is asked ("the body-bounce frequency").
    pub label: String,
    /// Its key (`body-bounce-hz`).
    pub key: &'static str,
    /// The unit the answer is typed in ("" for a ratio).
    pub unit: &'static str,
    /// The model's answer.
    pub answer: f64,
    /// Accepted within answer ± this, in the unit.
    pub tolerance: f64,
    /// The author's hint.
    pub hint: Option<String>,
    /// The working shown with the answer.
    pub working: &'static str,
}

/// One variant: its link and its questions.
#[derive(Debug, Clone, PartialEq)]
pub struct Variant {
    /// Its number, from 1.
    pub number: usize,
    /// Its absolute link (the page's address and the exercise's query).
    pub link: String,
    /// Its questions, in the exercise's order.
    pub questions: Vec<Asked>,
}

/// A bank of variants of one exercise.
#[derive(Debug, Clone, PartialEq)]
pub struct Bank {
    /// Its title (the exercise's, or a default).
    pub title: String,
    /// Its variants.
    pub variants: Vec<Variant>,
}

impl<S: Subject> Exercise<S> {
    /// The variant `number` with link `link` and the model's `answers` (in question order).
    pub fn variant(&self, number: usize, link: String, answers: &[f64]) -> Variant {
        let questions = self
            .questions
            .iter()
            .zip(answers)
            .map(|(q, &answer)| Asked {
                label: q.quantity.label(),
                key: q.quantity.key(),
                unit: q.quantity.unit(),
                answer,
                tolerance: q.tolerance.allowed(answer),
                hint: q.hint.clone(),
                working: q.quantity.working(),
            })
            .collect();
        Variant { number, link, questions }
    }
}

/// Whether `url` is an absolute http(s) address an LMS can link to; the message names why not.
pub fn check_base_url(url: &str) -> Result<(), String> {
    let bad = |why: &str| format!("\"{}\": {why} (an absolute address, e.g. https://example.org/qcar/)", url);
    let rest =
        url.strip_prefix("https://").or_else(|| url.strip_prefix("http://")).ok_or_else(|| bad("not http(s)"))?;
    let host = rest.split(['/', '?', '#']).next().unwrap_or("");
    if host.is_empty() {
        return Err(bad("no host"));
    }
    if url.contains('?') || url.contains('#') {
        return Err(bad("the page's address only: the exercise adds its query"));
    }
    if url.chars().any(|c| c.is_whitespace() || c.is_control() || c == '"' || c == '<' || c == '>') {
        return Err(bad("it has spaces or quotes"));
    }
    Ok(())
}

/// A number as Moodle and Canvas read it: a dot for the decimal point, no thousands separator,
/// no exponent (Rust's shortest round-trip decimal).
pub fn number(x: f64) -> String {
    let s = format!("{x}");
    if s == "-0" { "0".into() } else { s }
}

/// The question's text (plain): what is asked, in which unit, within what.
pub fn ask_text(a: &Asked) -> String {
    let unit = if a.unit.is_empty() { String::new() } else { format!(" in {}", a.unit) };
    format!(
        "What is {}{unit}? (accepted within ±{}{})",
        a.label,
        number(round_sig(a.tolerance, 3)),
        unit_suffix(a.unit)
    )
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() { String::new() } else { format!(" {unit}") }
}

/// `x` to `n` significant digits (for text only; the answer and tolerance keep every digit).
fn round_sig(x: f64, n: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let p = 10f64.powi(n - 1 - x.abs().log10().floor() as i32);
    (x * p).round() / p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_a_dot_and_no_exponent() {
        assert_eq!(number(1.5), "1.5");
        assert_eq!(number(1e-7), "0.0000001");
        assert_eq!(number(123456789.0), "123456789");
        assert_eq!(number(-0.0), "0");
    }

    #[test]
    fn a_base_url_is_absolute_http() {
        assert!(check_base_url("https://example.org/qcar/").is_ok());
        assert!(check_base_url("http://localhost:8080").is_ok());
        for (bad, why) in [
            ("example.org/qcar", "not http(s)"),
            ("https://", "no host"),
            ("https://x.org/?a=1", "address only"),
            ("https://x.org/a b", "spaces"),
            ("ftp://x.org", "not http(s)"),
        ] {
            let e = check_base_url(bad).expect_err(bad);
            assert!(e.contains(why), "{bad}: {e}");
        }
    }
}
