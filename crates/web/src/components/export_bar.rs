//! Download buttons and the teaching notes' fold, shared by every panel.

use std::rc::Rc;

use qcar_plot::Figure;
use yew::prelude::*;

use crate::export;
use crate::worker::protocol::Export;

/// The type of a data file by its extension.
pub fn mime_of(file: &str) -> &'static str {
    if file.ends_with(".json") { "application/json" } else { "text/csv" }
}

/// One download button: its label, its name for screen readers ("Download Body acceleration
/// as PNG") and what it does.
pub type Button = (&'static str, String, Callback<MouseEvent>);

/// PNG (the figure shown on the canvas `canvas_id`, drawn again at twice its size or more) and
/// SVG (on plotters' SVG backend) buttons for the file name `file` (without extension); both
/// files carry `caption` (the car and road: [`export::caption`]) under the figure.
pub fn picture_buttons(canvas_id: &str, figure: &Rc<Figure>, file: &str, caption: String) -> Vec<Button> {
    let (id, png, svg) = (canvas_id.to_string(), format!("{file}.png"), format!("{file}.svg"));
    let (fig, fig_png) = (Rc::clone(figure), Rc::clone(figure));
    let caption_png = caption.clone();
    let what = match &**figure {
        Figure::Xy(c) => c.title.clone(),
        Figure::Modes(..) => "the mode shapes".to_string(),
        Figure::Car(_) => "the quarter-car schematic".to_string(),
        Figure::SeatCar(_) => "the seat car's schematic".to_string(),
    };
    vec![
        (
            "PNG",
            format!("Download {what} as PNG"),
            Callback::from(move |_| export::report(export::download_png(&id, &fig_png, &caption_png, &png))),
        ),
        ("SVG", format!("Download {what} as SVG"), Callback::from(move |_| export::download_svg(&fig, &caption, &svg))),
    ]
}

/// A button that downloads the data set `data()` names as `file` (CSV or JSON by its
/// extension), made by the worker from the inputs the page shows (`data` is called on the
/// click: a large profile is not copied for every render).
pub fn data_button(label: &'static str, file: String, data: impl Fn() -> Export + 'static) -> Button {
    let mime = mime_of(&file);
    let aria = format!("Download {file}");
    (label, aria, Callback::from(move |_| export::download_data(data(), &file, mime)))
}

/// A button that downloads the text `make()` makes when clicked, as `file` (CSV or JSON by its
/// extension): data made on the page from the simulation crate's exports (the CLI's keys),
/// where the data is small and the page has what it needs.
pub fn text_button(label: &'static str, file: String, make: Rc<dyn Fn() -> String>) -> Button {
    let mime = mime_of(&file);
    let aria = format!("Download {file}");
    let onclick = Callback::from(move |_: MouseEvent| {
        export::report(export::download_text(&file, mime, &make()));
    });
    (label, aria, onclick)
}

/// A row of download buttons (none where the page offers no download: an exercise's,
/// `crate::hidden`).
pub fn export_bar(id: &str, buttons: Vec<Button>) -> Html {
    if !crate::hidden::downloads() {
        return Html::default();
    }
    html! {
        <div class="export" id={id.to_string()}>
            <span class="export-label">{ "Download" }</span>
            { for buttons.into_iter().map(|(label, aria, onclick)| html! {
                <button type="button" class="small" data-export={label} aria-label={aria} {onclick}>{ label }</button>
            }) }
        </div>
    }
}

/// A folded teaching note.
/// A teaching note whose text lives in the page's HTML, not in the WebAssembly: `www/notes.html`,
/// inlined into `index.html` by Trunk, holds it as `<template id="note-KEY">`; the first render
/// reads it once (the notes are static), later renders reuse the text.
pub fn teaching_note(summary: &'static str, key: &'static str) -> Html {
    html! {
        <details class="teaching" data-note={key}>
            <summary>{ summary }</summary>
            { Html::from_html_unchecked(note_html(key)) }
        </details>
    }
}

/// A paragraph of static text from the page's HTML (`<template id="note-KEY">`, as
/// [`teaching_note`]): `<p id="KEY" class="CLASS">`.
pub fn static_note(key: &'static str, class: &'static str) -> Html {
    html! { <p id={key} class={class}>{ Html::from_html_unchecked(note_html(key)) }</p> }
}

/// The markup of note `key` from its template (empty where the page has none, as in the
/// component tests).
fn note_html(key: &'static str) -> AttrValue {
    thread_local! {
        static NOTES: std::cell::RefCell<Vec<(&'static str, AttrValue)>> = const { std::cell::RefCell::new(Vec::new()) };
    }
    NOTES.with(|notes| {
        if let Some((_, html)) = notes.borrow().iter().find(|(k, _)| *k == key) {
            return html.clone();
        }
        let html = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id(&format!("note-{key}")))
            .map(|t| AttrValue::from(t.inner_html()))
            .unwrap_or_default();
        notes.borrow_mut().push((key, html.clone()));
        html
    })
}

/// A teaching note built in code (for one that shows computed numbers).
pub fn teaching(summary: &'static str, body: Html) -> Html {
    html! {
        <details class="teaching">
            <summary>{ summary }</summary>
            { body }
        </details>
    }
}
