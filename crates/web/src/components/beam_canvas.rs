//! A body on two corners drawn as a beam (`qcar_plot::draw_half_car`): the half car from the
//! side, the full car from its left side and from behind, at one instant; drawn after each
//! change at the device's resolution. `data-t` and `data-pitch-mrad` say the instant drawn and
//! the beam's angle (the end-to-end tests read them; the picture itself is pixels).

use std::rc::Rc;

use qcar_plot::{HalfCarFrame, draw_half_car};
use web_sys::HtmlCanvasElement;
use yew::prelude::*;

use crate::components::chart_canvas::{count_draw, device_area};

/// How far the road is drawn beyond each wheel, m, and its sample spacing.
pub const ROAD_MARGIN_M: f64 = 0.8;
const ROAD_DX_M: f64 = 0.02;

/// The road seen from the side at time `t_s`, under a car with its axles `a` ahead of and `b`
/// behind the centre, the front axle reaching the profile's start at t = 0 at speed V: the
/// offsets from the centre (m, ascending) and the road's heights there (`road_at(s)` at the
/// road distance s = V t + (x − a)).
pub fn side_road(
    (a, b): (f64, f64),
    speed_m_per_s: f64,
    t_s: f64,
    road_at: impl Fn(f64) -> f64,
) -> (Vec<f64>, Vec<f64>) {
    let steps = ((a + b + 2.0 * ROAD_MARGIN_M) / ROAD_DX_M).ceil() as usize;
    let x: Vec<f64> = (0..=steps).map(|i| -b - ROAD_MARGIN_M + i as f64 * ROAD_DX_M).collect();
    let z = x.iter().map(|x| road_at(speed_m_per_s * t_s + (x - a))).collect();
    (x, z)
}

/// Properties of [`BeamCanvas`].
#[derive(Properties, PartialEq)]
pub struct BeamCanvasProps {
    /// What to draw.
    pub frame: Rc<HalfCarFrame>,
    /// The canvas's id.
    pub id: AttrValue,
    /// What it shows, for a screen reader.
    pub aria_label: AttrValue,
}

/// The schematic, drawn after each change at the device's resolution.
#[function_component(BeamCanvas)]
pub fn beam_canvas(props: &BeamCanvasProps) -> Html {
    let node = use_node_ref();
    {
        let node = node.clone();
        use_effect_with(Rc::clone(&props.frame), move |frame| {
            if let Some(canvas) = node.cast::<HtmlCanvasElement>() {
                draw(&canvas, frame);
            }
        });
    }
    html! {
        // The instant drawn, for the end-to-end tests (the picture itself is pixels).
        <canvas ref={node} id={props.id.clone()} class="chart car" role="img"
            data-t={format!("{:.4}", props.frame.t_s)} data-pitch-mrad={format!("{:.3}", props.frame.pitch_rad * 1000.0)}
            aria-label={props.aria_label.clone()} />
    }
}

fn draw(canvas: &HtmlCanvasElement, frame: &HalfCarFrame) {
    let drawn = device_area(canvas, crate::dom::css_size(canvas)).and_then(|area| match area {
        Some((root, dpr)) => draw_half_car(&root, frame, dpr)
            .and_then(|()| root.present())
            .map(|()| count_draw(canvas))
            .map_err(|e| format!("the car's picture could not be drawn: {e}")),
        None => Ok(()),
    });
    if drawn.is_err() {
        crate::export::report(drawn);
    }
}
