//! The half car over the bump, animated: the body pitching on its two corners as first the
//! front and then the rear wheel meets the bump, at the time the bump chart's cursor shows
//! (the scrubber, a press on the chart, or play: four times slower than real).

use qcar_plot::HalfCarFrame;
use qcar_sim::half_car::Axle;
use qcar_sim::half_car::{HalfCarBumpInput, HalfCarResponse};

use crate::components::beam_canvas::side_road;

/// The largest vertical motion of a run (the body's points, the wheels, the road), m: what the
/// drawing's exaggeration is chosen from.
pub fn largest_motion_m(input: &HalfCarBumpInput, r: &HalfCarResponse) -> f64 {
    let (a, b) = (input.car.cg_to_front_m, input.car.cg_to_rear_m);
    let body =
        r.record.y.iter().map(|y| (y[0] + a * y[1]).abs().max((y[0] - b * y[1]).abs()).max(y[2].abs()).max(y[3].abs()));
    body.fold(input.road.height_m.abs(), f64::max)
}

/// The car at time `t_s` of the run `r` of `input`.
pub fn frame_at(input: &HalfCarBumpInput, r: &HalfCarResponse, t_s: f64, exaggeration: f64) -> HalfCarFrame {
    let car = &input.car;
    let n = r.record.len();
    let k = r.record.t_s.partition_point(|x| *x < t_s).min(n.saturating_sub(1));
    let y = r.record.y.get(k).copied().unwrap_or([0.0; 8]);
    let t = r.record.t_s.get(k).copied().unwrap_or(0.0);
    let flying = |axle: Axle| {
        qcar_sim::corner::airborne_intervals(&r.events, axle.part(), r.duration_s())
            .iter()
            .any(|(t0, t1)| (*t0..*t1).contains(&t))
    };
    let (a, b) = (car.cg_to_front_m, car.cg_to_rear_m);
    let (road_x_m, road_z_m) =
        side_road((a, b), input.speed_m_per_s, t, |s| input.road.eval_on(input.road.segment_of(s), s).0);
    let static_deflection = |axle: Axle| car.static_tire_load_n(axle) / car.corner(axle).tire_rate_n_per_m;
    HalfCarFrame {
        view: qcar_plot::FrameView::SIDE,
        t_s: t,
        heave_m: y[0],
        pitch_rad: y[1],
        wheel_m: [y[2], y[3]],
        in_contact: [!flying(Axle::Front), !flying(Axle::Rear)],
        static_tire_deflection_m: [static_deflection(Axle::Front), static_deflection(Axle::Rear)],
        levers_m: (a, b),
        road_z_m,
        road_x_m,
        exaggeration,
        node_x_m: None,
        title: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_front_meets_the_bump_first_and_the_picture_follows_the_record() {
        let input = HalfCarBumpInput::default();
        let r = qcar_sim::half_car::simulate(&input).expect("runs");
        let ex = qcar_plot::exaggeration(largest_motion_m(&input, &r));
        assert!((1.0..=10.0).contains(&ex));
        // Just after the front wheel reaches the bump, the road under it has risen, the rear's not.
        let t = 0.3 * input.road.length_m / input.speed_m_per_s;
        let f = frame_at(&input, &r, t, ex);
        let under = |x: f64| f.road_z_m[f.road_x_m.partition_point(|r| *r < x)];
        assert!(under(input.car.cg_to_front_m) > 0.0 && under(-input.car.cg_to_rear_m) == 0.0);
        let k = r.record.t_s.partition_point(|x| *x < t);
        assert_eq!((f.heave_m, f.pitch_rad), (r.record.y[k][0], r.record.y[k][1]));
    }
}
