//! A canvas that draws a [`Figure`] after mount and after every change, HiDPI-aware: the
//! backing store is sized by `devicePixelRatio` and fonts and lines are scaled with it. Never
//! draws inside `view`. On x–y charts a crosshair follows the pointer with the values of every
//! series at that x.

use std::cell::RefCell;
use std::rc::Rc;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use qcar_plot::ticks::format_sig;
use qcar_plot::{Figure, Geometry};
use web_sys::HtmlCanvasElement;
use yew::prelude::*;

use crate::viewport::{Idle, Observer};

/// Properties of [`ChartCanvas`].
#[derive(Properties, PartialEq)]
pub struct ChartCanvasProps {
    /// What to draw.
    pub figure: Rc<Figure>,
    /// DOM id of the canvas.
    pub id: AttrValue,
    /// Accessible description.
    #[prop_or_default]
    pub aria_label: AttrValue,
    /// Extra CSS class (e.g. a shorter chart).
    #[prop_or_default]
    pub class: Classes,
    /// A time cursor to show (x data units), drawn as an overlay: moving it never redraws.
    #[prop_or_default]
    pub cursor: Option<f64>,
    /// Called with the x value under the pointer while the user presses and drags on the chart.
    #[prop_or_default]
    pub on_pick: Option<Callback<f64>>,
}

fn device_pixel_ratio() -> f64 {
    web_sys::window().map_or(1.0, |w| w.device_pixel_ratio()).clamp(1.0, 4.0)
}

/// A canvas's drawing area at device resolution.
pub type CanvasArea = DrawingArea<CanvasBackend, Shift>;

/// A drawing area on `canvas` filling its CSS box `(w, h)` at device resolution, and the
/// device pixel ratio it is drawn at; `None` while the canvas is hidden or not laid out.
pub fn device_area(canvas: &HtmlCanvasElement, size: Option<(f64, f64)>) -> Result<Option<(CanvasArea, f64)>, String> {
    let dpr = device_pixel_ratio();
    let Some((w, h)) = size else { return Ok(None) };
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
    Ok(Some((backend.into_drawing_area(), dpr)))
}

/// Counts one more finished draw in the canvas's `data-draws` (what the tests wait for).
pub fn count_draw(canvas: &HtmlCanvasElement) {
    let n: u64 = canvas.get_attribute("data-draws").and_then(|s| s.parse().ok()).unwrap_or_default();
    canvas.set_attribute("data-draws", &(n + 1).to_string()).ok();
}

/// Draws `figure` on `canvas`, filling its CSS box `(w, h)` at device resolution.
pub fn draw_on_canvas(
    canvas: &HtmlCanvasElement,
    figure: &Figure,
    size: Option<(f64, f64)>,
) -> Result<Option<Geometry>, String> {
    let Some((root, dpr)) = device_area(canvas, size)? else { return Ok(None) };
    let geom = qcar_plot::draw_figure(&root, figure, dpr).map_err(|e| format!("chart drawing failed: {e}"))?;
    root.present().map_err(|e| format!("chart drawing failed: {e}"))?;
    Ok(geom)
}

/// A CSS size `(w, h)` and the resize tick it was measured at.
type Measured = (u32, (f64, f64));

/// What the crosshair shows: its CSS x position and the lines of text.
#[derive(Debug, Clone, PartialEq)]
struct Readout {
    x_css: f64,
    /// The middle of the plot area, CSS px: past it the read-out goes left of the crosshair.
    mid_css: f64,
    top_css: f64,
    bottom_css: f64,
    lines: Vec<String>,
}

/// The value of each series at data x (nearest point), as text lines.
fn readout_lines(figure: &Figure, x: f64) -> Vec<String> {
    let Figure::Xy(chart) = figure else { return Vec::new() };
    let mut lines = vec![format!("{} = {}", chart.x.label, format_sig(x, 4))];
    for se in &chart.series {
        if se.points.is_empty() {
            continue;
        }
        let i = se.points.partition_point(|p| p.0 < x).min(se.points.len() - 1);
        let j = if i > 0 && (se.points[i - 1].0 - x).abs() < (se.points[i].0 - x).abs() { i - 1 } else { i };
        let name = if se.label.is_empty() { chart.y.label.as_str() } else { se.label.as_str() };
        lines.push(format!("{name}: {}", format_sig(se.points[j].1, 4)));
    }
    lines
}

/// One draw of a figure on a canvas, with what it updates.
struct DrawJob {
    canvas: HtmlCanvasElement,
    figure: Rc<Figure>,
    tick: u32,
    geometry: Rc<RefCell<Option<Geometry>>>,
    measured: Rc<RefCell<Option<Measured>>>,
}

impl DrawJob {
    fn run(self) {
        let Self { canvas, figure, tick, geometry, measured } = self;
        let cached = measured.borrow().filter(|(t, _)| *t == tick).map(|(_, s)| s);
        let size = cached.or_else(|| {
            let s = crate::dom::css_size(&canvas);
            if let Some(s) = s {
                *measured.borrow_mut() = Some((tick, s));
            }
            s
        });
        let perf = web_sys::window().and_then(|w| w.performance());
        let t0 = perf.as_ref().map_or(0.0, |p| p.now());
        match draw_on_canvas(&canvas, &figure, size) {
            Ok(geom) => {
                // How long this draw took, for the browser benchmark's per-chart table.
                let ms = perf.as_ref().map_or(0.0, |p| p.now()) - t0;
                canvas.set_attribute("data-draw-ms", &format!("{ms:.3}")).ok();
                *geometry.borrow_mut() = geom;
                count_draw(&canvas);
                canvas.remove_attribute("data-error").ok();
                crate::perf::stamp_frame_done();
            }
            Err(e) => {
                canvas.set_attribute("data-error", &e).ok();
                web_sys::console::warn_1(&e.into());
            }
        }
    }
}

/// A figure on a canvas; redraws when the figure or the window size changes.
#[function_component(ChartCanvas)]
pub fn chart_canvas(props: &ChartCanvasProps) -> Html {
    let canvas_ref = use_node_ref();
    let resize_tick = use_state(|| 0u32);
    let geometry: Rc<RefCell<Option<Geometry>>> = use_mut_ref(|| None);
    // CSS size, measured once per resize tick (layout reads are what make redraws slow).
    let measured: Rc<RefCell<Option<Measured>>> = use_mut_ref(|| None);
    let readout = use_state(|| None::<Readout>);
    {
        // One window listener per chart (gloo-events: removed when the chart goes).
        let resize_tick = resize_tick.clone();
        use_effect_with((), move |_| {
            let listener = web_sys::window().map(|w| {
                gloo_events::EventListener::new(&w, "resize", move |_| resize_tick.set(resize_tick.wrapping_add(1)))
            });
            move || drop(listener)
        });
    }
    // Whether the canvas is on screen (an IntersectionObserver, no layout reads): a change while
    // it is off screen is drawn at idle time instead of in the frame, so that dragging a slider
    // redraws only what can be seen; the rest catches up as soon as the page rests.
    let on_screen = use_mut_ref(|| true);
    let observer = use_mut_ref(|| None::<Observer>);
    {
        let (canvas_ref, on_screen, observer) = (canvas_ref.clone(), on_screen.clone(), observer.clone());
        use_effect_with((), move |_| {
            if let Some(canvas) = canvas_ref.cast::<HtmlCanvasElement>() {
                *observer.borrow_mut() = Observer::new(&canvas, "0px", move |seen| *on_screen.borrow_mut() = seen);
            }
            move || drop(observer.borrow_mut().take())
        });
    }
    let idle = use_mut_ref(|| None::<Idle>);
    {
        let canvas_ref = canvas_ref.clone();
        let geometry = geometry.clone();
        let measured = measured.clone();
        let (on_screen, idle) = (on_screen.clone(), idle.clone());
        use_effect_with((props.figure.clone(), *resize_tick), move |(figure, tick)| {
            // A newer figure replaces a pending idle draw (dropping it cancels it).
            idle.borrow_mut().take();
            if let Some(canvas) = canvas_ref.cast::<HtmlCanvasElement>() {
                let job = DrawJob { canvas, figure: figure.clone(), tick: *tick, geometry, measured };
                if *on_screen.borrow() {
                    job.run();
                } else {
                    *idle.borrow_mut() = Idle::schedule(move || job.run());
                }
            }
            || ()
        });
    }
    let on_move = {
        let geometry = geometry.clone();
        let readout = readout.clone();
        let figure = props.figure.clone();
        Callback::from(move |e: PointerEvent| {
            let dpr = device_pixel_ratio();
            let (cx, cy) = (f64::from(e.offset_x()), f64::from(e.offset_y()));
            let Some(g) = *geometry.borrow() else { return };
            match g.pixel_to_data(cx * dpr, cy * dpr) {
                Some((x, _)) => readout.set(Some(Readout {
                    x_css: cx,
                    mid_css: f64::from(g.plot_px.0 + g.plot_px.2) / 2.0 / dpr,
                    top_css: f64::from(g.plot_px.1) / dpr,
                    bottom_css: f64::from(g.plot_px.3) / dpr,
                    lines: readout_lines(&figure, x),
                })),
                None => readout.set(None),
            }
        })
    };
    let dragging = use_mut_ref(|| false);
    let pick_at = {
        let geometry = geometry.clone();
        let on_pick = props.on_pick.clone();
        move |e: &PointerEvent| {
            let Some(cb) = on_pick.as_ref() else { return };
            let dpr = device_pixel_ratio();
            let Some(g) = *geometry.borrow() else { return };
            if let Some((x, _)) = g.pixel_to_data(f64::from(e.offset_x()) * dpr, f64::from(e.offset_y()) * dpr) {
                cb.emit(x);
            }
        }
    };
    // Pointer events: mouse, pen and touch alike. A press shows the read-out (a mouse or pen
    // press on a chart that seeks also moves the time cursor); with `touch-action: pan-y` a
    // horizontal drag seeks while a vertical one still scrolls the page.
    // Where a finger went down, until its drag is known to be sideways (then `None`).
    let touch_from = use_mut_ref(|| None::<(i32, i32)>);
    let on_down = {
        let (dragging, pick_at, on_move, touch_from) =
            (dragging.clone(), pick_at.clone(), on_move.clone(), touch_from.clone());
        Callback::from(move |e: PointerEvent| {
            *dragging.borrow_mut() = true;
            *touch_from.borrow_mut() = (e.pointer_type() == "touch").then(|| (e.client_x(), e.client_y()));
            // A mouse or pen press seeks at once; a finger only once it moves sideways (a
            // vertical swipe is the browser's: it scrolls, and cancels the pointer).
            if e.pointer_type() != "touch" {
                pick_at(&e);
            }
            on_move.emit(e);
        })
    };
    let on_up = {
        let dragging = dragging.clone();
        Callback::from(move |_: PointerEvent| *dragging.borrow_mut() = false)
    };
    let on_move = {
        let dragging = dragging.clone();
        Callback::from(move |e: PointerEvent| {
            let sideways = match *touch_from.borrow() {
                // A finger seeks once it has moved at least 8 px, more across than down.
                Some((x0, y0)) => {
                    let (dx, dy) = ((e.client_x() - x0).abs(), (e.client_y() - y0).abs());
                    dx >= 8 && dx > dy
                }
                None => true,
            };
            if sideways {
                touch_from.borrow_mut().take();
            }
            if *dragging.borrow() && sideways && (e.buttons() & 1 == 1 || e.pointer_type() == "touch") {
                pick_at(&e);
            }
            on_move.emit(e);
        })
    };
    let on_leave = {
        let readout = readout.clone();
        Callback::from(move |_: PointerEvent| {
            *dragging.borrow_mut() = false;
            readout.set(None);
        })
    };
    let dpr = device_pixel_ratio();
    let cursor_style = match (props.cursor, *geometry.borrow()) {
        (Some(x), Some(g)) if x >= g.x_range.0 && x <= g.x_range.1 => Some(format!(
            "left:{}px;top:{}px;height:{}px",
            g.x_to_pixel(x) / dpr,
            f64::from(g.plot_px.1) / dpr,
            f64::from(g.plot_px.3 - g.plot_px.1) / dpr
        )),
        _ => None,
    };
    let n_series = match &*props.figure {
        Figure::Xy(c) => c.series.len(),
        Figure::Modes(..) | Figure::Car(_) | Figure::SeatCar(_) => 0,
    };
    // The overlay is always in the DOM (hidden when idle): a stable structure means the canvas
    // element is never re-created by the diff.
    let (line_style, tip_style, lines) = match readout.as_ref() {
        Some(r) => (
            format!("left:{}px;top:{}px;height:{}px", r.x_css, r.top_css, (r.bottom_css - r.top_css).max(0.0)),
            // Beside the crosshair on the side with more room, so it stays inside the chart.
            if r.x_css > r.mid_css {
                format!("left:{}px;top:{}px;transform:translateX(-100%)", r.x_css - 8.0, r.top_css + 4.0)
            } else {
                format!("left:{}px;top:{}px", r.x_css + 8.0, r.top_css + 4.0)
            },
            r.lines.clone(),
        ),
        None => (String::new(), String::new(), Vec::new()),
    };
    let idle = readout.is_none();
    html! {
        <div class="chart-wrap">
            <canvas ref={canvas_ref} id={props.id.clone()} class={classes!("chart", props.class.clone())} role="img"
                aria-label={props.aria_label.clone()} data-draws="0" data-series={n_series.to_string()}
                style={props.on_pick.is_some().then_some("touch-action: pan-y")}
                onpointermove={on_move} onpointerleave={on_leave.clone()} onpointercancel={on_leave}
                onpointerdown={on_down} onpointerup={on_up} />
            <div class="time-cursor" style={cursor_style.clone().unwrap_or_default()} hidden={cursor_style.is_none()}></div>
            <div class="crosshair" style={line_style} hidden={idle}></div>
            <div class="readout" style={tip_style} hidden={idle}>{ for lines.iter().map(|l| html! { <div>{ l }</div> }) }</div>
        </div>
    }
}
