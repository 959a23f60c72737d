//! The table of a model's modes named by shape: undamped f, damped fd and ζ, the model's own
//! column where it has one (the half car's centre of oscillation), the shape; with a pinned car,
//! its f and ζ beside each mode of the same name (the k-th mode of a name beside the pinned car's
//! k-th: a seat's occupant may have several). The half car's, the seat's and the full car's
//! modes panels draw it; the quarter car's keeps its two tables of ω and the complex shape.

use yew::prelude::*;

use crate::text::{fixed, sig3};

/// One mode's row.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeRow {
    /// Its name by shape (the row's `data-mode`, and how a pinned car's row is found).
    pub label: &'static str,
    /// The row's heading: the name, or more ("roll (with pitch)").
    pub heading: String,
    /// Undamped f, Hz.
    pub f_hz: f64,
    /// Damped fd (Hz) and ζ; `None`: overdamped.
    pub damped: Option<(f64, f64)>,
    /// The model's own column's text, when it has one.
    pub own: Option<String>,
    /// The shape, the largest 1.
    pub shape: Vec<f64>,
}

impl ModeRow {
    /// A mode headed by its name, with no column of the model's own (`damped` is filled by
    /// [`rows_of`]).
    pub fn named(label: &'static str, f_hz: f64, shape: Vec<f64>) -> Self {
        Self { label, heading: label.to_string(), f_hz, damped: None, own: None, shape }
    }
}

/// What [`modes_table`] draws.
pub struct ModesTable<'a> {
    /// The table's id.
    pub id: &'static str,
    /// What the table lists (its caption).
    pub caption: String,
    /// The model's own column (with [`ModeRow::own`]): its heading and its cells' `data-q`.
    pub own: Option<(&'static str, &'static str)>,
    /// This car's modes.
    pub rows: &'a [ModeRow],
    /// The pinned car's.
    pub pinned: Option<&'a [ModeRow]>,
}

/// The rows of a model's undamped modes (`undamped` makes each, its `damped` left `None`), each
/// given the damped mode of its name at its place among that name (`damped`: the name, fd in Hz
/// and ζ); a mode without one is overdamped.
pub fn rows_of<U, D>(
    undamped: &[U],
    damped: &[D],
    row: impl Fn(&U) -> ModeRow,
    damped_of: impl Fn(&D) -> (&'static str, f64, f64),
) -> Vec<ModeRow> {
    let damped: Vec<_> = damped.iter().map(damped_of).collect();
    let mut rows: Vec<ModeRow> = undamped.iter().map(row).collect();
    for i in 0..rows.len() {
        let (label, k) = place(&rows, i);
        rows[i].damped = damped.iter().filter(|d| d.0 == label).nth(k).map(|d| (d.1, d.2));
    }
    rows
}

fn f4(x: f64) -> String {
    qcar_plot::ticks::format_sig(x, 4)
}

/// `rows[i]`'s name and its place among the rows of that name (0 for the first).
fn place(rows: &[ModeRow], i: usize) -> (&'static str, usize) {
    let label = rows[i].label;
    (label, rows[..i].iter().filter(|r| r.label == label).count())
}

/// The pinned car's row for `rows[i]`: the same name, the same place among the rows of that name.
fn pinned_of<'a>(rows: &[ModeRow], i: usize, pinned: &'a [ModeRow]) -> Option<&'a ModeRow> {
    let (label, k) = place(rows, i);
    pinned.iter().filter(|r| r.label == label).nth(k)
}

/// The modes as a table in a scrolling region (a phone scrolls its shapes sideways).
pub fn modes_table(t: ModesTable<'_>) -> Html {
    let none = || "—".to_string();
    let rows = t.rows.iter().enumerate().map(|(i, r)| {
        let pinned = t.pinned.map(|p| {
            let b = pinned_of(t.rows, i, p);
            html! { <>
                <td class="num baseline" data-q="f-baseline">{ b.map_or_else(none, |b| f4(b.f_hz)) }</td>
                <td class="num baseline" data-q="zeta-baseline">{ b.and_then(|b| b.damped).map_or_else(none, |(_, z)| sig3(z)) }</td>
            </> }
        });
        html! {
            <tr data-mode={r.label}>
                <th scope="row">{ r.heading.clone() }</th>
                <td class="num" data-q="f">{ f4(r.f_hz) }</td>
                <td class="num" data-q="fd">{ r.damped.map_or("overdamped".to_string(), |(fd, _)| f4(fd)) }</td>
                <td class="num" data-q="zeta">{ r.damped.map_or_else(none, |(_, z)| sig3(z)) }</td>
                { for pinned }
                if let (Some(own), Some((_, q))) = (&r.own, t.own) { <td data-q={q}>{ own.clone() }</td> }
                <td class="num">{ r.shape.iter().map(|x| fixed(*x, 1.0, 3)).collect::<Vec<_>>().join(", ") }</td>
            </tr>
        }
    });
    html! {
        <div class="modal-table" tabindex="0" role="region" aria-label="The modes">
            <table id={t.id}>
                <caption>{ t.caption }</caption>
                <thead><tr><th scope="col">{ "Mode" }</th><th scope="col">{ "f (Hz)" }</th><th scope="col">{ "fd (Hz)" }</th>
                    <th scope="col">{ "ζ" }</th>
                    if t.pinned.is_some() { <th scope="col" class="baseline">{ "f pinned (Hz)" }</th><th scope="col" class="baseline">{ "ζ pinned" }</th> }
                    if let Some((own, _)) = t.own { <th scope="col">{ own }</th> }
                    <th scope="col">{ "Shape" }</th></tr></thead>
                <tbody>{ for rows }</tbody>
            </table>
        </div>
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(label: &'static str, f_hz: f64) -> ModeRow {
        ModeRow::named(label, f_hz, vec![])
    }

    #[test]
    fn a_pinned_mode_is_the_same_name_at_the_same_place_among_its_name() {
        let now = [row("body", 1.0), row("occupant", 4.0), row("occupant", 9.0)];
        let pinned = [row("occupant", 5.0), row("body", 1.2), row("occupant", 11.0)];
        assert_eq!(pinned_of(&now, 0, &pinned).map(|r| r.f_hz), Some(1.2));
        assert_eq!(pinned_of(&now, 1, &pinned).map(|r| r.f_hz), Some(5.0));
        assert_eq!(pinned_of(&now, 2, &pinned).map(|r| r.f_hz), Some(11.0));
        assert_eq!(pinned_of(&now, 2, &pinned[..2]), None, "the pinned car has one occupant mode fewer");
    }

    #[test]
    fn each_mode_gets_the_damped_mode_of_its_name_and_place() {
        let damped = [("occupant", 3.9, 0.2), ("body", 0.9, 0.3)];
        let rows = rows_of(&[("body", 1.0), ("occupant", 4.0), ("occupant", 9.0)], &damped, |u| row(u.0, u.1), |d| *d);
        assert_eq!(rows.iter().map(|r| r.damped).collect::<Vec<_>>(), [Some((0.9, 0.3)), Some((3.9, 0.2)), None]);
    }
}
