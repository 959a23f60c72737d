//! One of the half car's four modes drawn as the body on its two corners, its centre of
//! oscillation marked under the body, and animated at its own frequency (five times slower
//! than real, as the quarter car's): bounce with its centre far from the CG, pitch about a point
//! near it, each wheel hopping under a body that hardly moves.

use std::rc::Rc;

use qcar_plot::HalfCarFrame;
use qcar_sim::half_car::Axle;
use qcar_sim::half_car::{HalfCar, HalfCarModes, HalfCarUndamped};
use yew::prelude::*;

use crate::components::beam_canvas::BeamCanvas;
use crate::dom::select_value;
use crate::hooks::MODE_SLOWDOWN;
use crate::hooks::{use_animation_clock, use_throttled};

/// How often, at most, the picture follows a changing car, ms (the table beside it follows
/// every move): a drag's frame redraws the charts, not this too.
const PICTURE_EVERY_MS: u32 = 100;

/// The largest motion drawn, m (the body's ends and the wheels: the picture's scale is true).
const AMPLITUDE_M: f64 = 0.08;

/// The frame of mode `u` of `car` at phase `sin(ω t)` = `s`.
fn mode_frame(car: &HalfCar, u: &HalfCarUndamped, s: f64, t_s: f64) -> HalfCarFrame {
    let (a, b) = (car.cg_to_front_m, car.cg_to_rear_m);
    let [z, th, zf, zr] = u.shape;
    let largest = [z + a * th, z - b * th, zf, zr].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let k = if largest > 0.0 { AMPLITUDE_M / largest * s } else { 0.0 };
    let deflection = |axle: Axle| car.static_tire_load_n(axle) / car.corner(axle).tire_rate_n_per_m;
    HalfCarFrame {
        view: qcar_plot::FrameView::SIDE,
        t_s,
        heave_m: k * z,
        pitch_rad: k * th,
        wheel_m: [k * zf, k * zr],
        in_contact: [true, true],
        static_tire_deflection_m: [deflection(Axle::Front), deflection(Axle::Rear)],
        levers_m: (a, b),
        // The road under the picture, as wide as it is (a centre beyond the car widens it).
        road_x_m: {
            let (lo, hi) = qcar_plot::half_car_frame::x_extent((a, b), u.node_m);
            vec![lo.min(-b - 2.0) - 1.0, hi.max(a + 2.0) + 1.0]
        },
        road_z_m: vec![0.0, 0.0],
        exaggeration: 1.0,
        node_x_m: u.node_m,
        title: Some(format!("{} mode, {} Hz", u.mode.label(), qcar_plot::ticks::format_sig(u.freq_hz, 3))),
    }
}

/// Properties of [`HalfCarModePicture`].
#[derive(Properties, PartialEq)]
pub struct ModePictureProps {
    /// The car.
    pub car: HalfCar,
    /// Its modes.
    pub modes: Rc<HalfCarModes>,
}

/// The mode picture with its choice of mode and its animation.
#[function_component(HalfCarModePicture)]
pub fn half_car_mode_picture(props: &ModePictureProps) -> Html {
    crate::perf::count_render("hc-mode-picture");
    let chosen = use_state(|| 0usize);
    let animate = use_state(|| false);
    let t = use_animation_clock(*animate, MODE_SLOWDOWN);
    let (car, modes) = use_throttled((props.car, Rc::clone(&props.modes)), PICTURE_EVERY_MS);
    let undamped = &modes.undamped;
    let i = (*chosen).min(undamped.len().saturating_sub(1));
    let frame = undamped.get(i).map(|u| {
        // At rest the shape at its largest; animated, sin(ω t).
        let s = if *animate { (u.omega_rad_s * t).sin() } else { 1.0 };
        Rc::new(mode_frame(&car, u, s, t))
    });
    let on_mode = {
        let chosen = chosen.clone();
        Callback::from(move |e: Event| {
            if let Ok(k) = select_value(&e).parse::<usize>() {
                chosen.set(k);
            }
        })
    };
    let on_animate = {
        let animate = animate.clone();
        Callback::from(move |_: MouseEvent| animate.set(!*animate))
    };
    html! {
        <div class="hc-mode-picture">
            <div class="row">
                <label>{ "Mode " }
                    <select id="hc-mode-choice" onchange={on_mode}>
                        { for undamped.iter().enumerate().map(|(k, u)| html! {
                            <option value={k.to_string()} selected={k == i}>{ u.mode.label() }</option>
                        }) }
                    </select>
                </label>
                <button type="button" id="hc-animate-modes" aria-pressed={if *animate { "true" } else { "false" }} onclick={on_animate}>
                    { if *animate { "Stop" } else { "Animate" } }
                </button>
            </div>
            { for frame.map(|frame| html! {
                <BeamCanvas {frame} id="hc-mode-chart"
                    aria_label="The chosen mode: the body on its two corners, its centre of oscillation marked under it" />
            }) }
        </div>
    }
}
