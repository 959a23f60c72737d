//! A canvas that draws a [`Chart`] after mount and after every change, HiDPI-aware: the backing
//! store is sized by `devicePixelRatio` and fonts and lines are scaled with it. Never draws
//! inside `view`.

use std::rc::Rc;

use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use qcar_plot::{Chart, Geometry};
use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;
use web_sys::HtmlCanvasElement;
use yew::prelude::*;

/// Properties of [`ChartCanvas`].
#[derive(Properties, PartialEq)]
pub struct ChartCanvasProps {
    /// What to draw.
    pub chart: Rc<Chart>,
    /// DOM id of the canvas.
    pub id: AttrValue,
    /// Accessible description.
    #[prop_or_default]
    pub aria_label: AttrValue,
}

/// Draws `chart` on `canvas`, filling its CSS box at device resolution.
pub fn draw_chart(canvas: &HtmlCanvasElement, chart: &Chart) -> Result<Option<Geometry>, String> {
    let dpr = web_sys::window().map_or(1.0, |w| w.device_pixel_ratio()).clamp(1.0, 4.0);
    let rect = canvas.get_bounding_client_rect();
    let (w, h) = (rect.width(), rect.height());
    if w < 20.0 || h < 20.0 {
        return Ok(None); // hidden or not laid out yet
    }
    let (pw, ph) = ((w * dpr).round() as u32, (h * dpr).round() as u32);
    if canvas.width() != pw {
        canvas.set_width(pw);
    }
    if canvas.height() != ph {
        canvas.set_height(ph);
    }
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("canvas has no 2d context")?;
    let root = backend.into_drawing_area();
    let geom = qcar_plot::draw(&root, chart, dpr).map_err(|e| format!("chart drawing failed: {e}"))?;
    root.present().map_err(|e| format!("chart drawing failed: {e}"))?;
    Ok(Some(geom))
}

/// A chart on a canvas; redraws when the chart data or the window size changes.
#[function_component(ChartCanvas)]
pub fn chart_canvas(props: &ChartCanvasProps) -> Html {
    let canvas_ref = use_node_ref();
    let resize_tick = use_state(|| 0u32);
    {
        let resize_tick = resize_tick.clone();
        use_effect_with((), move |_| {
            let listener = web_sys::window().map(|w| {
                let cb = Closure::<dyn Fn()>::new(move || resize_tick.set(resize_tick.wrapping_add(1)));
                w.add_event_listener_with_callback("resize", cb.as_ref().unchecked_ref()).ok();
                (w, cb)
            });
            move || {
                if let Some((w, cb)) = listener {
                    w.remove_event_listener_with_callback("resize", cb.as_ref().unchecked_ref()).ok();
                }
            }
        });
    }
    {
        let canvas_ref = canvas_ref.clone();
        use_effect_with((props.chart.clone(), *resize_tick), move |(chart, _)| {
            if let Some(canvas) = canvas_ref.cast::<HtmlCanvasElement>() {
                match draw_chart(&canvas, chart) {
                    Ok(Some(_)) => {
                        let n: u64 =
                            canvas.get_attribute("data-draws").and_then(|s| s.parse().ok()).unwrap_or_default();
                        canvas.set_attribute("data-draws", &(n + 1).to_string()).ok();
                    }
                    Ok(None) => {}
                    Err(e) => {
                        canvas.set_attribute("data-error", &e).ok();
                        web_sys::console::warn_1(&e.into());
                    }
                }
            }
            || ()
        });
    }
    html! {
        <canvas ref={canvas_ref} id={props.id.clone()} class="chart" role="img"
            aria-label={props.aria_label.clone()} data-draws="0" />
    }
}
