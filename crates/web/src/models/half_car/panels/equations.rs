//! The half car's equations of motion with the current numbers: [M] q̈ + [C] q̇ + [K] q = F(t) for
//! q = [z, θ, zuf, zur], the three 4 × 4 matrices from the simulation's linear form (the very
//! matrices its modes and frequency response use), and the road input, the rear's L/V later.

use qcar_sim::half_car::HalfCar;
use qcar_sim::half_car::linear::{Matrix4, matrices};
use yew::prelude::*;

use crate::components::export_bar::teaching_note;

use crate::export::kmh_text;

/// The generalised coordinates, in the matrices' order.
const COORDS: [&str; 4] = ["z", "θ", "zuf", "zur"];

fn matrix_table(id: &'static str, name: &'static str, what: &'static str, m: &Matrix4) -> Html {
    html! {
        <table class="matrix" {id}>
            <caption>{ format!("{name}: {what}") }</caption>
            <thead><tr><th scope="col"></th>{ for COORDS.iter().map(|c| html! { <th scope="col">{ *c }</th> }) }</tr></thead>
            <tbody>
                { for (0..4).map(|i| html! {
                    <tr><th scope="row">{ COORDS[i] }</th>
                        { for (0..4).map(|j| html! { <td class="num">{ qcar_plot::ticks::format_number(m[i][j]) }</td> }) }
                    </tr>
                }) }
            </tbody>
        </table>
    }
}

/// Properties of [`HalfCarMatrices`].
#[derive(Properties, PartialEq)]
struct MatricesProps {
    car: HalfCar,
}

/// [M], [C] and [K]: the car's alone, so that a road slider (the speed, in the delay below them)
/// does not lay the three tables out again.
#[function_component(HalfCarMatrices)]
fn half_car_matrices(props: &MatricesProps) -> Html {
    crate::perf::count_render("hc-matrices");
    let (m, c, k) = matrices(&props.car);
    html! {
        <div class="matrices" id="equations-math" tabindex="0" role="region" aria-label="The matrices [M], [C] and [K]">
            { matrix_table("hc-mass-matrix", "[M]", "mass (kg, kg·m²)", &m) }
            { matrix_table("hc-damping-matrix", "[C]", "damping (N·s/m and its moments)", &c) }
            { matrix_table("hc-stiffness-matrix", "[K]", "stiffness (N/m and its moments)", &k) }
        </div>
    }
}

/// Properties of [`HalfCarEquations`].
#[derive(Properties, PartialEq)]
pub struct HalfCarEquationsProps {
    /// The car.
    pub car: HalfCar,
    /// The speed (the rear input's delay).
    pub speed_m_per_s: f64,
}

/// The equations panel.
#[function_component(HalfCarEquations)]
pub fn half_car_equations(props: &HalfCarEquationsProps) -> Html {
    crate::perf::count_render("hc-equations-panel");
    let car = &props.car;
    let n = qcar_plot::ticks::format_number;
    let delay = car.wheelbase_m() / props.speed_m_per_s;
    html! {
        <section class="panel equations-panel" id="equations-panel" aria-label="Equations">
            <h2>{ "Equations of motion" }</h2>
            <p class="equation" id="hc-equation">{ "[M] q̈ + [C] q̇ + [K] q = F(t),  q = [z, θ, zuf, zur]" }</p>
            <p class="note">{ "z: the body's heave at the CG (up), θ: its pitch (nose up), zuf, zur: the wheels; [M] is the mass matrix, \
                M the body's mass, L = a + b the wheelbase. \
                Each axle's corner is the quarter car's: spring Ks, damper at the mean (Cc + Cr)/2 in these linear \
                equations, tire Kt and Ct in contact; the body's point above the front axle is z + a θ, above the rear z − b θ." }</p>
            <HalfCarMatrices car={*car} />
            <p class="equation" id="hc-road-input">{ format!(
                "F(t) = [0, 0, Ktf z0(t) + Ctf ż0(t), Ktr z0(t − L/V) + Ctr ż0(t − L/V)],  L/V = {} m / {} km/h = {} s",
                n(car.wheelbase_m()), kmh_text(props.speed_m_per_s), qcar_plot::ticks::format_number((delay * 1e4).round() / 1e4)
            ) }</p>
            <p class="note">{ format!(
                "Static loads on the tires: front {} N, rear {} N (M g b/L + Mu g, M g a/L + Mu g). The bump test's nonlinear run \
                 adds each damper's asymmetry and the tire leaving the road, as the quarter car's.",
                n(car.static_tire_load_n(qcar_sim::half_car::Axle::Front).round()),
                n(car.static_tire_load_n(qcar_sim::half_car::Axle::Rear).round())
            ) }</p>
            { teaching_note("Why is the rear input delayed?", "hc-equations") }
        </section>
    }
}
