//! A Moodle XML question bank (`<quiz>`, as Moodle's `qformat_xml` reads it): one category
//! named after the exercise, then one question per variant, so that a quiz's "random question
//! from the category" gives each student one variant and Moodle marks it.
//!
//! - One asked quantity: a **numerical** question, its text the instructions and the variant's
//!   link, its answer at 100 % with Moodle's absolute `<tolerance>`, the unit stated (Moodle's
//!   default unit, multiplier 1, optional to type), a catch-all `*` answer whose feedback is the
//!   hint, the working as general feedback.
//! - Several: one **Cloze** (multianswer) question per variant, each quantity a NUMERICAL gap
//!   `{1:NUMERICAL:=answer:tolerance#…~*#hint}`. Not one numerical question per quantity: a
//!   random draw would then give a student the questions of different variants (other cars,
//!   other links); a Cloze keeps a variant's questions on its own car and marks each gap. Its
//!   gaps take no units, so the text states them.

use super::xml::{cdata, escape, html_text};
use super::{Asked, Bank, Variant, ask_text, number};

/// Moodle's default penalty per wrong try (interactive mode).
const PENALTY: &str = "0.3333333";

/// The bank as Moodle XML, its category `$course$/top/Quarter-Car Lab/TITLE`.
pub fn moodle_xml(bank: &Bank) -> String {
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<quiz>\n");
    s += &format!(
        "  <question type=\"category\">\n    <category><text>{}</text></category>\n    <info format=\"html\"><text>{}</text></info>\n  </question>\n",
        escape(&format!("$course$/top/Quarter-Car Lab/{}", category_name(&bank.title))),
        cdata(&format!(
            "<p>{} variants of the exercise \"{}\", made by Quarter-Car Lab (qcar exercise). Add one random question from this category to a quiz: each student gets one variant.</p>",
            bank.variants.len(),
            html_text(&bank.title)
        )),
    );
    for v in &bank.variants {
        s += &match v.questions.as_slice() {
            [one] => numerical(&bank.title, v, one),
            _ => cloze(&bank.title, v),
        };
    }
    s += "</quiz>\n";
    s
}

/// A category name: Moodle splits the path at `/` (a `//` in a name stands for a slash).
fn category_name(title: &str) -> String {
    title.replace('/', "//")
}

/// The variant's link and the instructions, as HTML.
fn intro(v: &Variant) -> String {
    format!(
        "<p>Open <a href=\"{}\" target=\"_blank\">your car in Quarter-Car Lab</a> (variant {}): the page shows the panels you work from. Answer here; the page can check your answer too.</p>",
        escape(&v.link),
        v.number
    )
}

fn working(v: &Variant) -> String {
    v.questions.iter().map(|a| format!("<p>{}</p>", html_text(a.working))).collect()
}

fn name(title: &str, v: &Variant) -> String {
    format!("    <name><text>{}</text></name>\n", escape(&format!("{title}, variant {}", v.number)))
}

fn hint_text(a: &Asked) -> String {
    a.hint.clone().unwrap_or_else(|| "Not within the tolerance: check your working against the page's panels.".into())
}

fn numerical(title: &str, v: &Variant, a: &Asked) -> String {
    let mut s = String::from("  <question type=\"numerical\">\n");
    s += &name(title, v);
    s += &format!(
        "    <questiontext format=\"html\"><text>{}</text></questiontext>\n",
        cdata(&format!("{}<p>{}</p>", intro(v), html_text(&ask_text(a))))
    );
    s += &format!("    <generalfeedback format=\"html\"><text>{}</text></generalfeedback>\n", cdata(&working(v)));
    s += &format!("    <defaultgrade>1</defaultgrade>\n    <penalty>{PENALTY}</penalty>\n");
    s += &format!(
        "    <answer fraction=\"100\" format=\"moodle_auto_format\">\n      <text>{}</text>\n      <tolerance>{}</tolerance>\n      <feedback format=\"html\"><text>{}</text></feedback>\n    </answer>\n",
        number(a.answer),
        number(a.tolerance),
        cdata("<p>Right.</p>")
    );
    s += &format!(
        "    <answer fraction=\"0\" format=\"moodle_auto_format\">\n      <text>*</text>\n      <tolerance>0</tolerance>\n      <feedback format=\"html\"><text>{}</text></feedback>\n    </answer>\n",
        cdata(&format!("<p>{}</p>", html_text(&hint_text(a))))
    );
    if a.unit.is_empty() {
        s += "    <showunits>3</showunits>\n";
    } else {
        s += &format!(
            "    <units>\n      <unit>\n        <multiplier>1</multiplier>\n        <unit_name>{}</unit_name>\n      </unit>\n    </units>\n    <showunits>0</showunits>\n    <unitsleft>0</unitsleft>\n",
            escape(a.unit)
        );
    }
    if let Some(h) = &a.hint {
        s += &format!("    <hint format=\"html\"><text>{}</text></hint>\n", cdata(&format!("<p>{}</p>", html_text(h))));
    }
    s += "  </question>\n";
    s
}

/// `s` with Cloze's special characters escaped (`}`, `#`, `~`, `/`, `"`, `\`).
fn cloze_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if matches!(c, '}' | '#' | '~' | '/' | '"' | '\\') {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

fn cloze(title: &str, v: &Variant) -> String {
    let gaps: String = v
        .questions
        .iter()
        .enumerate()
        .map(|(i, a)| {
            format!(
                "<p>{}. {} {{1:NUMERICAL:={}:{}#{}~*#{}}}{}</p>",
                i + 1,
                html_text(&ask_text(a)),
                number(a.answer),
                number(a.tolerance),
                cloze_escape("Right."),
                cloze_escape(&html_text(&hint_text(a))),
                if a.unit.is_empty() { String::new() } else { format!(" {}", html_text(a.unit)) }
            )
        })
        .collect();
    let mut s = String::from("  <question type=\"cloze\">\n");
    s += &name(title, v);
    s += &format!(
        "    <questiontext format=\"html\"><text>{}</text></questiontext>\n",
        cdata(&format!("{}{gaps}", intro(v)))
    );
    s += &format!("    <generalfeedback format=\"html\"><text>{}</text></generalfeedback>\n", cdata(&working(v)));
    s += &format!("    <penalty>{PENALTY}</penalty>\n");
    let hints: Vec<String> = v
        .questions
        .iter()
        .enumerate()
        .filter_map(|(i, a)| a.hint.as_ref().map(|h| format!("{}. {h}", i + 1)))
        .collect();
    if !hints.is_empty() {
        s += &format!(
            "    <hint format=\"html\"><text>{}</text></hint>\n",
            cdata(&format!("<p>{}</p>", html_text(&hints.join(" "))))
        );
    }
    s += "  </question>\n";
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn asked(key: &'static str, answer: f64, tolerance: f64, unit: &'static str) -> Asked {
        Asked {
            label: format!("the {key}"),
            key,
            unit,
            answer,
            tolerance,
            hint: Some("f = √(k/m)/2π & <check>".into()),
            working: "The modes panel.",
        }
    }

    #[test]
    fn a_cloze_gap_escapes_its_feedback() {
        assert_eq!(cloze_escape(r#"a}b#c~d/e"f\g"#), r#"a\}b\#c\~d\/e\"f\\g"#);
        let v = Variant {
            number: 2,
            link: "https://x.org/?q1=a&q2=b".into(),
            questions: vec![asked("a", 1.5, 0.03, "Hz"), asked("b", 70.25, 1.405, "%")],
        };
        let s = cloze("T", &v);
        assert!(s.contains("{1:NUMERICAL:=1.5:0.03#Right.~*#f = √(k\\/m)\\/2π &amp; &lt;check&gt;}"), "{s}");
        assert!(s.contains("href=\"https://x.org/?q1=a&amp;q2=b\""), "{s}");
    }
}
