//! The full car over the bump, animated from two sides at the time the bump chart's cursor
//! shows (the scrubber, a press on the chart, or play): from its left side (the body's left
//! edge pitching on the front-left and rear-left corners over the left track) and from behind
//! (the rear axle: the body rolling on the rear-left and rear-right corners over the two
//! tracks). Both are the beam picture the half car draws (`qcar_plot::draw_half_car`), read
//! from the run's channels.

use std::rc::Rc;

use qcar_plot::{Figure, FrameView, HalfCarFrame, exaggeration};
use qcar_sim::Traces;
use qcar_sim::full_car::{FullCarBumpInput, Wheel};
use qcar_sim::half_car::Axle;
use yew::prelude::*;

use super::bump::Run;
use crate::components::beam_canvas::{BeamCanvas, ROAD_MARGIN_M, side_road};
use crate::components::player::{played_chart, use_player};

/// From the left side, the front on the viewer's left (the picture's −x): the left edge's heave
/// at the CG and its pitch (the picture's angle is −θ: its +x is the car's rear).
const LEFT_SIDE: FrameView = FrameView {
    heave: "left side's heave",
    angle: "pitch",
    sense: "nose up +",
    angle_sign: -1.0,
    wheels: ["rear left", "front left"],
};

/// Channel `key` at sample `k` (0 where the run has no such sample).
fn at(t: &Traces, key: &str, k: usize) -> f64 {
    t.get(key).and_then(|v| v.get(k)).copied().unwrap_or(0.0)
}

/// Whether wheel `w`'s tire touches the road at sample `k`.
fn touching(t: &Traces, w: Wheel, k: usize) -> bool {
    at(t, &format!("in_contact_{}", w.key()), k) != 0.0
}

fn wheel_m(t: &Traces, w: Wheel, k: usize) -> f64 {
    at(t, &format!("zu_{}_m", w.key()), k)
}

/// The body's height above wheel `w` at sample `k`: z + x·θ + y·φ.
fn body_at(input: &FullCarBumpInput, t: &Traces, w: Wheel, k: usize) -> f64 {
    let (x, y) = input.car.position_m(w);
    at(t, "heave_m", k) + x * at(t, "pitch_rad", k) + y * at(t, "roll_rad", k)
}

/// The largest vertical motion of a run (the body above each wheel, the wheels, the bump), m.
pub fn largest_motion_m(input: &FullCarBumpInput, t: &Traces) -> f64 {
    (0..t.t_s.len())
        .flat_map(|k| Wheel::ALL.map(|w| body_at(input, t, w, k).abs().max(wheel_m(t, w, k).abs())))
        .fold(input.road.height_m.abs(), f64::max)
}

fn static_deflection_m(input: &FullCarBumpInput, axle: Axle) -> f64 {
    input.car.static_tire_load_n(axle) / input.car.corner(axle).tire_rate_n_per_m
}

/// The car from its left side at sample `k`: seen from there the car drives to the viewer's
/// left, so the picture is the side view mirrored (the picture's x is the car's −x).
pub fn side_frame(input: &FullCarBumpInput, t: &Traces, k: usize, ex: f64) -> HalfCarFrame {
    let car = &input.car;
    let (a, b) = (car.cg_to_front_m, car.cg_to_rear_m);
    let (front, rear) = (body_at(input, t, Wheel::Fl, k), body_at(input, t, Wheel::Rl, k));
    let pitch = (front - rear) / (a + b);
    let time = t.t_s.get(k).copied().unwrap_or(0.0);
    // The left track (flat when the bump is under the right side), from the car's x to the
    // picture's: x → −x, ascending again.
    let (xs, zs) = side_road((a, b), input.speed_m_per_s, time, |s| {
        if car.side.meets(true) { input.road.eval_on(input.road.segment_of(s), s).0 } else { 0.0 }
    });
    let road_x_m = xs.iter().rev().map(|x| -x).collect();
    let road_z_m = zs.into_iter().rev().collect();
    HalfCarFrame {
        view: LEFT_SIDE,
        t_s: time,
        heave_m: rear + b * pitch,
        pitch_rad: -pitch,
        wheel_m: [wheel_m(t, Wheel::Rl, k), wheel_m(t, Wheel::Fl, k)],
        in_contact: [touching(t, Wheel::Rl, k), touching(t, Wheel::Fl, k)],
        static_tire_deflection_m: [static_deflection_m(input, Axle::Rear), static_deflection_m(input, Axle::Front)],
        levers_m: (b, a),
        road_z_m,
        road_x_m,
        exaggeration: ex,
        node_x_m: None,
        title: None,
    }
}

/// The rear axle from behind at sample `k`: the left wheel on the picture's left (−x), the road
/// across drawn straight between the two tracks' heights under the wheels.
pub fn behind_frame(input: &FullCarBumpInput, t: &Traces, k: usize, ex: f64) -> HalfCarFrame {
    let half = 0.5 * input.car.track_rear_m;
    let (zl, zr) = (at(t, "z0_rl_m", k), at(t, "z0_rr_m", k));
    let road_x_m: Vec<f64> =
        (0..=80).map(|i| -half - ROAD_MARGIN_M + f64::from(i) * (half + ROAD_MARGIN_M) / 40.0).collect();
    let road_z_m = road_x_m.iter().map(|x| zl + (zr - zl) * ((x + half) / (2.0 * half)).clamp(0.0, 1.0)).collect();
    let deflection = static_deflection_m(input, Axle::Rear);
    HalfCarFrame {
        view: FrameView::BEHIND,
        t_s: t.t_s.get(k).copied().unwrap_or(0.0),
        heave_m: at(t, "heave_m", k) - input.car.cg_to_rear_m * at(t, "pitch_rad", k),
        // The picture's +x is the car's right (−y): the beam rises to the right by −φ.
        pitch_rad: -at(t, "roll_rad", k),
        wheel_m: [wheel_m(t, Wheel::Rr, k), wheel_m(t, Wheel::Rl, k)],
        in_contact: [touching(t, Wheel::Rr, k), touching(t, Wheel::Rl, k)],
        static_tire_deflection_m: [deflection, deflection],
        levers_m: (half, half),
        road_z_m,
        road_x_m,
        exaggeration: ex,
        node_x_m: None,
        title: None,
    }
}

/// Properties of [`FullCarPlayback`].
#[derive(Properties)]
pub struct FullCarPlaybackProps {
    /// The bump test run.
    pub input: FullCarBumpInput,
    /// Its run.
    pub run: Rc<Run>,
    /// The bump chart.
    pub figure: Rc<Figure>,
}

impl PartialEq for FullCarPlaybackProps {
    fn eq(&self, other: &Self) -> bool {
        self.input == other.input && Rc::ptr_eq(&self.run, &other.run) && Rc::ptr_eq(&self.figure, &other.figure)
    }
}

/// The bump chart with its time cursor, the player and the car from both sides at that time:
/// a frame of play re-renders this component alone (the chart draws only its cursor).
#[function_component(FullCarPlayback)]
pub fn full_car_playback(props: &FullCarPlaybackProps) -> Html {
    crate::perf::count_render("fc-playback");
    let input = props.input;
    let traces = &props.run.traces;
    let playback = use_player(traces.t_s.last().copied().unwrap_or(0.0));
    let t = playback.t_s;
    let ex = {
        let run = Rc::clone(&props.run);
        *use_memo(Rc::clone(&props.run), move |_| exaggeration(largest_motion_m(&input, &run.traces)))
    };
    let k = traces.t_s.partition_point(|x| *x < t).min(traces.t_s.len().saturating_sub(1));
    let frames = {
        let run = Rc::clone(&props.run);
        use_memo((Rc::clone(&props.run), k, ex.to_bits()), move |_| {
            (Rc::new(side_frame(&input, &run.traces, k, ex)), Rc::new(behind_frame(&input, &run.traces, k, ex)))
        })
    };
    html! {
        <>
            { played_chart(("fc-", "fc-bump-chart-canvas"), &props.figure, &playback, "The bump response over time") }
            <div class="car-views">
                <BeamCanvas frame={Rc::clone(&frames.0)} id="fc-car-side"
                    aria_label="The full car from its left side: the body's left edge on the front-left and rear-left corners" />
                <BeamCanvas frame={Rc::clone(&frames.1)} id="fc-car-behind"
                    aria_label="The full car from behind: the rear axle, the body rolling on its two rear corners over the two tracks" />
            </div>
        </>
    }
}

#[cfg(test)]
mod tests {
    use qcar_sim::full_car::{FullCar, Side};

    use super::*;

    fn run(side: Side) -> (FullCarBumpInput, Traces) {
        let input = FullCarBumpInput { car: FullCar { side, ..FullCar::default() }, ..FullCarBumpInput::default() };
        let r = qcar_sim::model::simulate(&input).expect("runs");
        let traces = r.traces(&input);
        (input, traces)
    }

    #[test]
    fn the_pictures_follow_the_record_from_both_sides() {
        let (input, t) = run(Side::Left);
        let ex = exaggeration(largest_motion_m(&input, &t));
        assert!((1.0..=10.0).contains(&ex));
        // Mid-bump under the front-left wheel: the left track has risen under it, not under the rear.
        let k = t.t_s.partition_point(|x| *x < 0.5 * input.road.length_m / input.speed_m_per_s);
        let side = side_frame(&input, &t, k, ex);
        let under = |f: &HalfCarFrame, x: f64| f.road_z_m[f.road_x_m.partition_point(|r| *r < x)];
        // Seen from the left the front is on the picture's left (−x): the bump is there.
        let (a, b) = (input.car.cg_to_front_m, input.car.cg_to_rear_m);
        assert!(under(&side, -a) > 0.0 && under(&side, b) == 0.0);
        assert!(side.road_x_m.windows(2).all(|w| w[0] < w[1]));
        // The side view's beam passes through the body above the front-left and rear-left wheels.
        let beam = |f: &HalfCarFrame, x: f64| f.heave_m + f.pitch_rad * x;
        assert!((beam(&side, -a) - body_at(&input, &t, Wheel::Fl, k)).abs() < 1e-15);
        assert!((beam(&side, b) - body_at(&input, &t, Wheel::Rl, k)).abs() < 1e-15);
        assert_eq!(side.wheel_m, [wheel_m(&t, Wheel::Rl, k), wheel_m(&t, Wheel::Fl, k)]);
        // Later, when the rear wheels are on the bump: from behind the left track is up, the
        // right flat, and the beam is the body above the rear wheels (the right at +x).
        let k = t.t_s.partition_point(|x| *x < (a + b + 0.5 * input.road.length_m) / input.speed_m_per_s);
        let behind = behind_frame(&input, &t, k, ex);
        let half = 0.5 * input.car.track_rear_m;
        assert!(under(&behind, -half) > 0.0 && under(&behind, half + 0.1) == 0.0);
        assert!((beam(&behind, half) - body_at(&input, &t, Wheel::Rr, k)).abs() < 1e-12);
        assert!((beam(&behind, -half) - body_at(&input, &t, Wheel::Rl, k)).abs() < 1e-12);
        assert_eq!(behind.wheel_m, [wheel_m(&t, Wheel::Rr, k), wheel_m(&t, Wheel::Rl, k)]);
        // The bump under the right side leaves the left track flat in the side view.
        let (input, t) = run(Side::Right);
        let side = side_frame(&input, &t, k, ex);
        assert!(side.road_z_m.iter().all(|z| *z == 0.0));
    }
}
