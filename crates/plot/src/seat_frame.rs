//! The seat car's schematic: the quarter car's ([`crate::quarter_car`]) and on its body the seat
//! on its spring and damper, the occupant on the seat (rigid: one block moving with it; a lumped
//! body: its masses on their links, the last one the head), the seat's end stop in red while it
//! acts. Vertical motions exaggerated as the quarter car's.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::chart::PALETTE;
use crate::quarter_car::{CarFrame, OnBody, draw_quarter_car_with, zigzag};
use crate::ticks::format_sig;

/// One instant of the seat car: the quarter car's frame and the seat's.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SeatFrame {
    /// The car under the seat.
    pub car: CarFrame,
    /// The seat's displacement zt, m.
    pub zt_m: f64,
    /// The occupant's moving masses' displacements, m (none: rigid on the seat).
    pub occupant_m: Vec<f64>,
    /// The occupant's links: (mass, the other end: a mass or `None` for the seat).
    pub links: Vec<(usize, Option<usize>)>,
    /// The seat's end stops' force, N (positive: on the compression stop).
    pub seat_stop_force_n: f64,
}

/// World heights above the body's top, m (at static equilibrium).
const SEAT_Y: f64 = 0.3;
const OCCUPANT_STEP: f64 = 0.22;

/// Draws the seat car filling `root`; `scale` is the device pixel ratio.
pub fn draw_seat_car<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    f: &SeatFrame,
    scale: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let extra = SEAT_Y + OCCUPANT_STEP * (f.occupant_m.len().max(2) as f64) + 0.3;
    draw_quarter_car_with(root, &f.car, scale, extra, |cc, at: &OnBody| {
        let ink = RGBColor(40, 40, 40).stroke_width(at.lw);
        let base = at.top_y;
        let seat_y = base + SEAT_Y + (f.zt_m - f.car.zs_m) * at.ex;
        let half = 0.04;
        // The seat's spring (left) and damper (right) between the floor and the seat.
        cc.draw_series(std::iter::once(PathElement::new(zigzag(-0.12, base, seat_y - half, 3, 0.04), ink)))?;
        let mid = 0.5 * (base + seat_y - half);
        cc.draw_series(std::iter::once(Rectangle::new([(0.08, base), (0.16, mid + 0.015)], PALETTE[3].filled())))?;
        cc.draw_series(std::iter::once(PathElement::new(vec![(0.12, mid - 0.03), (0.12, seat_y - half)], ink)))?;
        let on_stop = f.seat_stop_force_n != 0.0;
        let seat_color = if on_stop { RGBColor(200, 30, 30) } else { PALETTE[1] };
        cc.draw_series(std::iter::once(Rectangle::new(
            [(-0.3, seat_y - half), (0.3, seat_y + half)],
            seat_color.filled(),
        )))?;
        // The occupant.
        let top = seat_y + half;
        if f.occupant_m.is_empty() {
            cc.draw_series(std::iter::once(Rectangle::new(
                [(-0.14, top), (0.14, top + 0.38)],
                PALETTE[2].mix(0.8).filled(),
            )))?;
            cc.draw_series(std::iter::once(Circle::new((0.0, top + 0.46), 9.0 * scale, PALETTE[2].filled())))?;
        } else {
            let n = f.occupant_m.len();
            let y_of = |i: usize| top + OCCUPANT_STEP * (i as f64 + 1.0) + (f.occupant_m[i] - f.zt_m) * at.ex;
            for (k, (i, j)) in f.links.iter().enumerate() {
                let (lo, hi) = (j.map_or(top, |j| y_of(j) + half), y_of(*i) - half);
                let x = -0.08 + 0.16 * (k % 2) as f64;
                cc.draw_series(std::iter::once(PathElement::new(zigzag(x, lo.min(hi), hi.max(lo), 2, 0.03), ink)))?;
            }
            for i in 0..n {
                let y = y_of(i);
                let color = if i + 1 == n { PALETTE[2].mix(1.0) } else { PALETTE[2].mix(0.6) };
                cc.draw_series(std::iter::once(Rectangle::new([(-0.13, y - half), (0.13, y + half)], color.filled())))?;
            }
        }
        Ok(if on_stop {
            let side = if f.seat_stop_force_n > 0.0 { "compression" } else { "rebound" };
            vec![format!("seat on its {side} stop: {} N", format_sig(f.seat_stop_force_n.abs(), 3))]
        } else {
            Vec::new()
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(occupant_m: Vec<f64>, links: Vec<(usize, Option<usize>)>, stop: f64) -> SeatFrame {
        SeatFrame {
            car: CarFrame {
                t_s: 0.1,
                zs_m: 0.01,
                zu_m: 0.0,
                damper_velocity_m_s: 0.1,
                damper_coeff_n_s_per_m: 500.0,
                in_contact: true,
                static_tire_deflection_m: 0.02,
                road_z_m: vec![0.0, 0.0],
                road_x_m: vec![-1.0, 1.0],
                exaggeration: 2.0,
                damper_high_speed: false,
                stop_gap_compression_m: None,
                stop_force_n: 0.0,
            },
            zt_m: 0.02,
            occupant_m,
            links,
            seat_stop_force_n: stop,
        }
    }

    #[test]
    fn every_occupant_draws_and_a_seat_on_its_stop_says_so() {
        for f in [
            frame(vec![], vec![], 0.0),
            frame(vec![0.03], vec![(0, None)], 120.0),
            frame(vec![0.03, 0.035], vec![(0, None), (1, Some(0))], -50.0),
        ] {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, (480, 640)).into_drawing_area();
                draw_seat_car(&root, &f, 1.0).expect("draws");
                root.present().expect("presents");
            }
            assert!(svg.contains("<svg"));
            assert_eq!(svg.contains("stop:"), f.seat_stop_force_n != 0.0, "{svg:.0}");
        }
    }
}
