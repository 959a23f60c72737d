//! A body on two corners drawn as a beam: the road under both wheels, each tire and suspension
//! spring, the two wheels, and the body that heaves and turns, at one instant of a bump time
//! history. Seen from the side ([`FrameView::SIDE`], the half car) the car drives to the right
//! (+x, the front axle at x = a ahead of the CG, the rear at −b); a view is any two wheels on a
//! line, its words its own ([`FrameView`]): from behind ([`FrameView::BEHIND`], a full car's
//! rear axle) the left wheel is on the left; a full car's left side is the side view mirrored.
//! Vertical motions, the angle included, are drawn `exaggeration` times their size (stated on
//! the picture); lengths are to scale otherwise (metres).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::chart::PALETTE;
use crate::quarter_car::{draw_road, zigzag};
use crate::ticks::format_sig;

/// What a picture of the beam is a view of: its words for the body's motions and the wheels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameView {
    /// The beam's vertical motion at its centre ("heave").
    pub heave: &'static str,
    /// Its angle ("pitch", "roll").
    pub angle: &'static str,
    /// Which way the angle is positive, in words ("nose up +").
    pub sense: &'static str,
    /// The angle in the picture is this times the body's (−1: the picture's right side up is
    /// the body's negative roll).
    pub angle_sign: f64,
    /// The wheels at +x and at −x of the picture.
    pub wheels: [&'static str; 2],
}

impl FrameView {
    /// From the left side: the front wheel at +x.
    pub const SIDE: FrameView =
        FrameView { heave: "heave", angle: "pitch", sense: "nose up +", angle_sign: 1.0, wheels: ["front", "rear"] };
    /// From behind: the right wheel at +x, roll left side up positive.
    pub const BEHIND: FrameView = FrameView {
        heave: "heave at the rear axle",
        angle: "roll",
        sense: "left side up +",
        angle_sign: -1.0,
        wheels: ["right", "left"],
    };
}

/// One instant of the beam, all SI, coordinates from static equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfCarFrame {
    /// What it is a view of.
    pub view: FrameView,
    /// Time, s.
    pub t_s: f64,
    /// Heave z at the CG, m (up).
    pub heave_m: f64,
    /// The picture's angle, rad: the beam rises by it per metre of +x (pitch θ nose up seen from
    /// the side; −φ from behind).
    pub pitch_rad: f64,
    /// The wheels' displacements [+x, −x] ([front, rear] from the side), m.
    pub wheel_m: [f64; 2],
    /// Whether each tire [+x, −x] touches the road.
    pub in_contact: [bool; 2],
    /// Each tire's static deflection [+x, −x], m (the free length of a tire off the road).
    pub static_tire_deflection_m: [f64; 2],
    /// The centre to the wheel at +x and to the wheel at −x, m (a and b from the side).
    pub levers_m: (f64, f64),
    /// Road heights (m) at the offsets `road_x_m` from the CG.
    pub road_z_m: Vec<f64>,
    /// Offsets from the CG, m, ascending (+x ahead).
    pub road_x_m: Vec<f64>,
    /// Vertical exaggeration factor (≥ 1).
    pub exaggeration: f64,
    /// A body point to mark, m ahead of the CG: a mode's centre of oscillation (`None`: none).
    pub node_x_m: Option<f64>,
    /// The first line of the picture's text (`None`: the time).
    pub title: Option<String>,
}

/// Wheel centre and body heights at rest, m (the picture's layout).
const WHEEL_Y: f64 = 0.35;
const BODY_Y: f64 = 1.0;
const HUB_H: f64 = 0.08;
const BODY_H: f64 = 0.1;
/// A centre of oscillation up to this far from the CG widens the picture to be drawn where it
/// is, m; one farther out (a nearly pure heave) is an arrow at the picture's edge with its
/// distance.
pub const NODE_DRAWN_WITHIN_M: f64 = 8.0;

/// The picture's horizontal extent, m: the car and 0.7 m of road either side, widened to a
/// centre of oscillation `node` (and 0.4 m beyond it) within [`NODE_DRAWN_WITHIN_M`].
pub fn x_extent((a, b): (f64, f64), node: Option<f64>) -> (f64, f64) {
    let (lo, hi) = (-b - 0.7, a + 0.7);
    match node.filter(|x| x.is_finite() && x.abs() <= NODE_DRAWN_WITHIN_M) {
        Some(x) => (lo.min(x - 0.4), hi.max(x + 0.4)),
        None => (lo, hi),
    }
}

/// Draws the schematic filling `root`; `scale` is the device pixel ratio.
pub fn draw_half_car<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    f: &HalfCarFrame,
    scale: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let (w_px, h_px) = root.dim_in_pixel();
    let aspect = (w_px as f64 / h_px.max(1) as f64).max(0.3);
    let (a, b) = f.levers_m;
    // The car and some road either side (and its centre of oscillation), same scale both
    // ways: the taller of what the length and the layout's height need.
    let node = f.node_x_m.filter(|x| x.is_finite());
    let (x_lo, x_hi) = x_extent((a, b), node);
    let y_lo = -0.35;
    let y_span = ((x_hi - x_lo) / aspect).max(1.75);
    let x_mid = 0.5 * (x_lo + x_hi);
    let half_w = 0.5 * y_span * aspect;
    let mut cc = ChartBuilder::on(root)
        .margin((4.0 * scale) as u32)
        .build_cartesian_2d(x_mid - half_w..x_mid + half_w, y_lo..y_lo + y_span)?;
    let ex = f.exaggeration.max(1.0);
    let lw = (1.6 * scale).max(1.0) as u32;
    let ink = RGBColor(40, 40, 40);

    draw_road(&mut cc, (&f.road_x_m, &f.road_z_m), ex, y_lo, ink.stroke_width(lw))?;
    let road_at = |x: f64| {
        let i = f.road_x_m.partition_point(|r| *r < x).min(f.road_z_m.len().saturating_sub(1));
        f.road_z_m.get(i).copied().unwrap_or(0.0) * ex
    };

    // The body's centre line: y(x) = BODY_Y + (z + θ x)·ex.
    let body_y = |x: f64| BODY_Y + (f.heave_m + f.pitch_rad * x) * ex;
    for (i, x) in [a, -b].into_iter().enumerate() {
        let y_u = WHEEL_Y + f.wheel_m[i] * ex;
        let tire_top = y_u - HUB_H;
        let tire_bottom = if f.in_contact[i] {
            road_at(x)
        } else {
            tire_top - (WHEEL_Y - HUB_H + f.static_tire_deflection_m[i] * ex)
        };
        cc.draw_series(std::iter::once(PathElement::new(
            zigzag(x, tire_bottom, tire_top, 3, 0.05),
            ink.stroke_width(lw),
        )))?;
        cc.draw_series(std::iter::once(Rectangle::new(
            [(x - 0.2, y_u - HUB_H), (x + 0.2, y_u + HUB_H)],
            PALETTE[1].filled(),
        )))?;
        let spring_top = body_y(x) - BODY_H;
        cc.draw_series(std::iter::once(PathElement::new(
            zigzag(x, y_u + HUB_H, spring_top, 5, 0.045),
            ink.stroke_width(lw),
        )))?;
    }
    let (x0, x1) = (-b - 0.35, a + 0.35);
    cc.draw_series(std::iter::once(Polygon::new(
        vec![
            (x0, body_y(x0) - BODY_H),
            (x1, body_y(x1) - BODY_H),
            (x1, body_y(x1) + BODY_H),
            (x0, body_y(x0) + BODY_H),
        ],
        PALETTE[0].mix(0.85).filled(),
    )))?;
    cc.draw_series(std::iter::once(Circle::new((0.0, body_y(0.0)), (4.0 * scale) as u32, WHITE.filled())))?;
    // The centre of oscillation, where it is: under the body, or beyond it on the body's line
    // drawn on (thin) to it, marked at the body's static height where that line passes; one
    // beyond the picture is an arrow at its edge, its distance said in the text.
    let (edge_lo, edge_hi) = (x_mid - half_w + 0.1, x_mid + half_w - 0.1);
    // Whether the centre is drawn where it is (the caption says the same).
    let in_view = node.is_some_and(|x| (edge_lo..=edge_hi).contains(&x));
    if let Some(x) = node {
        let mark = |cc: &mut ChartContext<DB, _>, x: f64, y: f64| {
            cc.draw_series(std::iter::once(Polygon::new(
                vec![(x, y + 0.05), (x - 0.06, y - 0.05), (x + 0.06, y - 0.05)],
                BLACK.filled(),
            )))
            .map(|_| ())
        };
        if (x0..=x1).contains(&x) {
            mark(&mut cc, x, body_y(x) - BODY_H - 0.06)?;
        } else if in_view {
            let end = if x < x0 { x0 } else { x1 };
            let thin = RGBColor(120, 120, 120).stroke_width((scale as u32).max(1));
            cc.draw_series(std::iter::once(PathElement::new(vec![(end, body_y(end)), (x, body_y(x))], thin)))?;
            mark(&mut cc, x, body_y(x) - 0.08)?;
        } else {
            // An arrow at the edge pointing out to it.
            let (tip, back) = if x < 0.0 { (edge_lo, edge_lo + 0.25) } else { (edge_hi, edge_hi - 0.25) };
            let y = BODY_Y - BODY_H - 0.1;
            cc.draw_series(std::iter::once(Polygon::new(
                vec![(tip, y), (back, y + 0.06), (back, y - 0.06)],
                BLACK.filled(),
            )))?;
        }
    }

    let size = 12.0 * scale;
    let left = Pos::new(HPos::Left, VPos::Top);
    let style = (FontFamily::SansSerif, size).into_font().color(&BLACK).pos(left);
    let mut lines = vec![
        f.title.clone().unwrap_or_else(|| format!("t = {} s", format_sig(f.t_s, 3))),
        format!("vertical motion and {} ×{}", f.view.angle, format_sig(ex, 2)),
        format!("{} {} mm", f.view.heave, format_sig(f.heave_m * 1000.0, 3)),
        format!("{} {} mrad ({})", f.view.angle, format_sig(f.view.angle_sign * f.pitch_rad * 1000.0, 3), f.view.sense),
    ];
    if let Some(x) = node {
        let side = if x >= 0.0 { "ahead of" } else { "behind" };
        let (glyph, beyond) = match (in_view, x >= 0.0) {
            (true, _) => ("▲", ""),
            (false, true) => ("▶", ", beyond the picture"),
            (false, false) => ("◀", ", beyond the picture"),
        };
        lines.push(format!("{glyph} centre of oscillation {} m {side} the CG{beyond}", format_sig(x.abs(), 3)));
    }
    for (i, wheel) in f.view.wheels.into_iter().enumerate() {
        if !f.in_contact[i] {
            lines.push(format!("{wheel} wheel airborne: tire force 0"));
        }
    }
    for (i, text) in lines.iter().enumerate() {
        root.draw(&Text::new(
            text.clone(),
            ((6.0 * scale) as i32, ((6.0 + 16.0 * i as f64) * scale) as i32),
            style.clone(),
        ))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(pitch_rad: f64) -> HalfCarFrame {
        HalfCarFrame {
            view: FrameView::SIDE,
            t_s: 0.1,
            heave_m: 0.01,
            pitch_rad,
            wheel_m: [0.02, 0.0],
            in_contact: [false, true],
            static_tire_deflection_m: [0.015, 0.014],
            levers_m: (1.4, 1.47),
            road_x_m: (0..=50).map(|i| -2.5 + 0.1 * i as f64).collect(),
            road_z_m: (0..=50).map(|i| if (20..30).contains(&i) { 0.05 } else { 0.0 }).collect(),
            exaggeration: 3.0,
            node_x_m: None,
            title: None,
        }
    }

    #[test]
    fn the_frame_draws_and_says_which_wheel_is_off_the_road() {
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (600, 300)).into_drawing_area();
            draw_half_car(&root, &frame(0.02), 1.0).expect("draws");
            root.present().expect("presents");
        }
        assert!(
            svg.contains("front wheel airborne") && !svg.contains("rear wheel airborne"),
            "{}",
            &svg[..200.min(svg.len())]
        );
        assert!(svg.contains("pitch 20"), "{}", svg.split("heave").nth(1).unwrap_or(""));
    }

    #[test]
    fn from_behind_the_words_are_rolls_and_the_wheels_left_and_right() {
        let mut svg = String::new();
        let f = HalfCarFrame { view: FrameView::BEHIND, levers_m: (0.8, 0.8), ..frame(0.02) };
        {
            let root = SVGBackend::with_string(&mut svg, (600, 300)).into_drawing_area();
            draw_half_car(&root, &f, 1.0).expect("draws");
            root.present().expect("presents");
        }
        // The picture's right side up is the body's left side down: roll −20 mrad.
        assert!(svg.contains("roll -20.0 mrad (left side up +)"), "{svg}");
        assert!(svg.contains("right wheel airborne") && svg.contains("heave at the rear axle"));
    }

    #[test]
    fn a_centre_outside_the_wheelbase_is_drawn_where_it_is() {
        // A lecturer's note: Jazar's bounce centre, 3.94 m behind the CG, was drawn at ~2.07 m,
        // clamped to the picture's edge. The picture now reaches it; one past 8 m is an arrow.
        let levers = (1.47, 1.4);
        let (lo, hi) = x_extent(levers, Some(-3.94));
        assert!(lo < -3.94 - 0.3 && hi >= 1.47 + 0.7, "{lo}..{hi}");
        assert_eq!(x_extent(levers, Some(0.33)), (-1.4 - 0.7, 1.47 + 0.7), "a centre on the body keeps the view");
        assert_eq!(x_extent(levers, Some(-40.0)), x_extent(levers, None));
        let text = |node: f64| {
            let mut svg = String::new();
            let f = HalfCarFrame { node_x_m: Some(node), levers_m: levers, ..frame(0.02) };
            {
                let root = SVGBackend::with_string(&mut svg, (600, 300)).into_drawing_area();
                draw_half_car(&root, &f, 1.0).expect("draws");
                root.present().expect("presents");
            }
            svg
        };
        let near = text(-3.94);
        assert!(near.contains("▲ centre of oscillation 3.94 m behind the CG") && !near.contains("beyond the picture"));
        assert!(text(-40.0).contains("◀ centre of oscillation 40.0 m behind the CG, beyond the picture"));
        // Drawn on the body's line carried on past its end: one more path than a centre on it.
        let paths = |svg: &str| svg.matches("<polyline").count();
        assert_eq!(paths(&text(-3.94)), paths(&text(0.33)) + 1);
    }

    #[test]
    fn a_mode_frame_marks_its_centre_and_says_where_it_is() {
        let mut svg = String::new();
        let f = HalfCarFrame { node_x_m: Some(-4.2), title: Some("Pitch 1.4 Hz".into()), ..frame(0.02) };
        {
            let root = SVGBackend::with_string(&mut svg, (600, 300)).into_drawing_area();
            draw_half_car(&root, &f, 1.0).expect("draws");
            root.present().expect("presents");
        }
        assert!(svg.contains("Pitch 1.4 Hz") && !svg.contains("t = 0.1"), "the title replaces the time");
        assert!(
            svg.contains("centre of oscillation 4.20 m behind the CG"),
            "{}",
            svg.split("centre").nth(1).unwrap_or("none")
        );
    }
}
