//! Tables that compare this car with the pinned one: a row of a quantity with this car's value
//! and, when a car is pinned, the pinned car's beside it (`data-q` the quantity's key,
//! `{q}-baseline` the pinned car's cell), and the header that names the two columns. Every
//! model's tables use these.

use yew::prelude::*;

/// This car's value cell and, when pinned, the pinned car's beside it.
pub fn cells(q: &'static str, now: String, base: Option<String>) -> Html {
    html! {
        <>
            <td class="num" data-q={q}>{ now }</td>
            if let Some(b) = base { <td class="num baseline" data-q={format!("{q}-baseline")}>{ b }</td> }
        </>
    }
}

/// A row: the quantity's `label`, [`cells`].
pub fn row(label: &str, q: &'static str, now: String, base: Option<String>) -> Html {
    html! { <tr><th scope="row">{ label.to_owned() }</th>{ cells(q, now, base) }</tr> }
}

/// A row maker of one result type: the label, the quantity's key, the value of a result.
pub type RowOf<'a, R> = dyn Fn(&str, &'static str, &dyn Fn(&R) -> String) -> Html + 'a;

/// The rows of one result type: `f` of this car's `now` and of the pinned car's `base`.
pub fn rows_of<'a, R>(now: &'a R, base: Option<&'a R>) -> Box<RowOf<'a, R>> {
    Box::new(move |label, q, f| row(label, q, f(now), base.map(f)))
}

/// The header naming this car's column and the pinned car's (none when nothing is pinned).
pub fn head(pinned: bool) -> Html {
    if !pinned {
        return html! {};
    }
    html! {
        <thead><tr><th scope="col"></th><th scope="col">{ "This car" }</th><th scope="col" class="baseline">{ "Pinned" }</th></tr></thead>
    }
}
