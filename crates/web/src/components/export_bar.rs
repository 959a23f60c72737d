//! Download buttons and the teaching notes' fold, shared by every panel.

use std::rc::Rc;

use qcar_plot::Figure;
use yew::prelude::*;

use crate::export;

/// One download button: its label and what it does.
pub type Button = (&'static str, Callback<MouseEvent>);

/// PNG (the canvas `canvas_id`) and SVG (the same figure on plotters' SVG backend) buttons for
/// the file name `file` (without extension).
pub fn picture_buttons(canvas_id: &str, figure: &Rc<Figure>, file: &str) -> Vec<Button> {
    let (id, png, svg, fig) = (canvas_id.to_string(), format!("{file}.png"), format!("{file}.svg"), Rc::clone(figure));
    vec![
        ("PNG", Callback::from(move |_| export::report(export::download_png(&id, &png)))),
        ("SVG", Callback::from(move |_| export::report(export::download_svg(&fig, &svg)))),
    ]
}

/// A button that downloads `text()` as `file` of type `mime`.
pub fn text_button(
    label: &'static str,
    file: String,
    mime: &'static str,
    text: impl Fn() -> String + 'static,
) -> Button {
    (label, Callback::from(move |_| export::report(export::download_text(&file, mime, &text()))))
}

/// A row of download buttons.
pub fn export_bar(id: &str, buttons: Vec<Button>) -> Html {
    html! {
        <div class="export" id={id.to_string()}>
            <span class="export-label">{ "Download" }</span>
            { for buttons.into_iter().map(|(label, onclick)| html! {
                <button type="button" class="small" data-export={label} {onclick}>{ label }</button>
            }) }
        </div>
    }
}

/// A folded teaching note.
pub fn teaching(summary: &'static str, body: Html) -> Html {
    html! {
        <details class="teaching">
            <summary>{ summary }</summary>
            { body }
        </details>
    }
}
