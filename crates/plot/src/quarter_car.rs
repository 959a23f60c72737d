//! The animated schematic: road scrolling under the wheel, the tire spring, the wheel, the
//! suspension spring and the damper, and the body, at one instant of a bump time history.
//! Vertical motions are drawn `exaggeration` times their size (stated on the picture); the
//! layout is to scale otherwise (metres).

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::chart::PALETTE;
use crate::ticks::{format_number, format_sig};

/// One instant of the car, all SI, coordinates from static equilibrium.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CarFrame {
    /// Time, s.
    pub t_s: f64,
    /// Body displacement zs, m.
    pub zs_m: f64,
    /// Wheel displacement zu, m.
    pub zu_m: f64,
    /// Damper velocity żs − żu, m/s.
    pub damper_velocity_m_s: f64,
    /// Acting damper coefficient, N·s/m (NaN: not to be shown, the label names the side only).
    pub damper_coeff_n_s_per_m: f64,
    /// Whether the tire touches the road.
    pub in_contact: bool,
    /// Static tire deflection Fst/Kt, m.
    pub static_tire_deflection_m: f64,
    /// Road heights (m) at the horizontal offsets `road_x_m` from the wheel.
    pub road_z_m: Vec<f64>,
    /// Horizontal offsets from the wheel centre, m (ascending; the car drives to +x).
    pub road_x_m: Vec<f64>,
    /// Vertical exaggeration factor (≥ 1).
    pub exaggeration: f64,
    /// Whether the damper works above its knee (the high-speed coefficient acts).
    pub damper_high_speed: bool,
    /// The bump-stop gap gc, m (`None`: no bump stop drawn).
    pub stop_gap_compression_m: Option<f64>,
    /// The stop force, N (positive: on the bump stop; negative: on the rebound stop).
    pub stop_force_n: f64,
}

/// The vertical exaggeration of a car's picture over a run whose largest vertical motion is
/// `largest_m`: that motion drawn some 0.12 m tall, 1× to 10× (whole numbers).
pub fn exaggeration(largest_m: f64) -> f64 {
    if largest_m > 0.0 { (0.12 / largest_m).clamp(1.0, 10.0).round() } else { 1.0 }
}

/// A spring drawn as a zigzag of `coils` coils from (x, y0) to (x, y1), with straight leads.
pub(crate) fn zigzag(x: f64, y0: f64, y1: f64, coils: usize, half_width: f64) -> Vec<(f64, f64)> {
    let mut pts = vec![(x, y0)];
    let lead = 0.15 * (y1 - y0);
    let (a, b) = (y0 + lead, y1 - lead);
    pts.push((x, a));
    let n = 2 * coils;
    for i in 1..n {
        let y = a + (b - a) * i as f64 / n as f64;
        pts.push((x + if i % 2 == 1 { half_width } else { -half_width }, y));
    }
    pts.push((x, b));
    pts.push((x, y1));
    pts
}

/// The road of a schematic: the profile `(x, z)` (m; heights drawn `ex` times their size) as a
/// line over grey ground down to `y_lo`.
pub(crate) fn draw_road<DB: DrawingBackend>(
    cc: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    (x_m, z_m): (&[f64], &[f64]),
    ex: f64,
    y_lo: f64,
    line: ShapeStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let road: Vec<(f64, f64)> = x_m.iter().zip(z_m).map(|(x, z)| (*x, z * ex)).collect();
    let mut ground = road.clone();
    if let (Some(first), Some(last)) = (road.first().copied(), road.last().copied()) {
        ground.push((last.0, y_lo));
        ground.push((first.0, y_lo));
    }
    cc.draw_series(std::iter::once(Polygon::new(ground, RGBColor(225, 225, 225).filled())))?;
    cc.draw_series(std::iter::once(PathElement::new(road, line)))?;
    Ok(())
}

/// Draws the schematic filling `root`; `scale` is the device pixel ratio.
pub fn draw_quarter_car<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    f: &CarFrame,
    scale: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    draw_quarter_car_with(root, f, scale, 0.0, |_, _| Ok(Vec::new()))
}

/// What a schematic draws on the body (a seat and its occupant): given the chart and where it
/// stands, it draws and returns its lines of text for the picture's corner (red ones first
/// marked by a leading `!`).
pub(crate) struct OnBody {
    /// The body's top, world m.
    pub top_y: f64,
    /// The vertical exaggeration.
    pub ex: f64,
    /// The line width, px.
    pub lw: u32,
}

/// [`draw_quarter_car`] with `extra_m` more world height above the body and `on_body` drawn on it.
pub(crate) fn draw_quarter_car_with<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    f: &CarFrame,
    scale: f64,
    extra_m: f64,
    on_body: impl FnOnce(
        &mut ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
        &OnBody,
    ) -> Result<Vec<String>, DrawingAreaErrorKind<DB::ErrorType>>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let (w_px, h_px) = root.dim_in_pixel();
    let aspect = w_px as f64 / h_px.max(1) as f64;
    // World: 1.7 m tall (more on narrow screens, to leave the text room above the body), width
    // from the aspect ratio (same scale both ways).
    let y_lo = -0.35;
    let y_hi = if aspect < 2.0 { 1.85 } else { 1.35 } + extra_m;
    let half_w = 0.5 * (y_hi - y_lo) * aspect;
    let mut cc = ChartBuilder::on(root).margin((4.0 * scale) as u32).build_cartesian_2d(-half_w..half_w, y_lo..y_hi)?;
    let ex = f.exaggeration.max(1.0);
    let lw = (1.6 * scale).max(1.0) as u32;
    let ink = RGBColor(40, 40, 40);

    // Road (scrolls under the wheel as the car drives to the right).
    draw_road(&mut cc, (&f.road_x_m, &f.road_z_m), ex, y_lo, ink.stroke_width(lw))?;
    let road_here = f.road_x_m.iter().position(|x| *x >= 0.0).map_or(0.0, |i| f.road_z_m[i] * ex);

    // Wheel (unsprung mass) and tire spring.
    let (hub_h, body_h) = (0.08, 0.13);
    let y_u = 0.35 + f.zu_m * ex;
    let y_s = 1.0 + f.zs_m * ex;
    let tire_top = y_u - hub_h;
    let tire_bottom = if f.in_contact {
        road_here
    } else {
        // Free length: the static length plus the static deflection, both exaggerated alike.
        tire_top - (0.35 - hub_h + f.static_tire_deflection_m * ex)
    };
    cc.draw_series(std::iter::once(PathElement::new(
        zigzag(0.0, tire_bottom, tire_top, 3, 0.05),
        ink.stroke_width(lw),
    )))?;
    cc.draw_series(std::iter::once(Rectangle::new([(-0.2, y_u - hub_h), (0.2, y_u + hub_h)], PALETTE[1].filled())))?;

    // Suspension spring (left) and damper (right).
    let (lo, hi) = (y_u + hub_h, y_s - body_h);
    cc.draw_series(std::iter::once(PathElement::new(zigzag(-0.1, lo, hi, 5, 0.045), ink.stroke_width(lw))))?;
    let v = f.damper_velocity_m_s;
    let (side, symbol) = match (v > 0.0, f.damper_high_speed) {
        (true, false) => ("rebound", "Cr"),
        (true, true) => ("rebound above the knee", "Crh"),
        (false, false) => ("compression", "Cc"),
        (false, true) => ("compression above the knee", "Cch"),
    };
    let damper_color = if v > 0.0 { PALETTE[0] } else { PALETTE[3] };
    let acting = if f.damper_coeff_n_s_per_m.is_finite() {
        format!("{side}: {symbol} = {} N·s/m acts", format_number(f.damper_coeff_n_s_per_m))
    } else {
        format!("{side}: {symbol} acts")
    };
    let mid = 0.5 * (lo + hi);
    cc.draw_series(std::iter::once(Rectangle::new([(0.07, lo), (0.17, mid + 0.02)], damper_color.filled())))?;
    cc.draw_series(std::iter::once(PathElement::new(vec![(0.12, mid - 0.04), (0.12, hi)], ink.stroke_width(lw))))?;
    cc.draw_series(std::iter::once(PathElement::new(
        vec![(0.09, mid - 0.04), (0.15, mid - 0.04)],
        ink.stroke_width(lw),
    )))?;

    // Bump stop (left of the spring): a rubber block under the body over a pedestal on the
    // wheel, sized so that they touch when the compression reaches gc (exaggerated like the rest).
    if let Some(gc) = f.stop_gap_compression_m {
        let open_at_rest = ((1.0 - 0.35) - body_h - hub_h - gc * ex).max(0.02);
        let pedestal_top = (lo + 0.45 * open_at_rest).min(hi);
        // The block hangs from the body; on contact it is squeezed against the pedestal.
        let block_bottom = (hi - 0.55 * open_at_rest).max(pedestal_top).min(hi);
        let engaged = f.stop_force_n > 0.0;
        let block_color = if engaged { RGBColor(200, 30, 30) } else { RGBColor(70, 70, 70) };
        cc.draw_series(std::iter::once(Rectangle::new(
            [(-0.33, lo), (-0.25, pedestal_top)],
            RGBColor(120, 120, 120).filled(),
        )))?;
        cc.draw_series(std::iter::once(Rectangle::new([(-0.34, block_bottom), (-0.24, hi)], block_color.filled())))?;
    }

    // Body (sprung mass).
    cc.draw_series(std::iter::once(Rectangle::new(
        [(-0.45, y_s - body_h), (0.45, y_s + body_h)],
        PALETTE[0].mix(0.85).filled(),
    )))?;
    let extra = on_body(&mut cc, &OnBody { top_y: y_s + body_h, ex, lw })?;

    let size = 12.0 * scale;
    let left = Pos::new(HPos::Left, VPos::Top);
    let style = (FontFamily::SansSerif, size).into_font().color(&BLACK).pos(left);
    let lines = [format!("t = {} s", format_sig(f.t_s, 3)), format!("vertical motion ×{}", format_sig(ex, 2)), acting];
    for (i, text) in lines.iter().enumerate() {
        root.draw(&Text::new(
            text.clone(),
            ((6.0 * scale) as i32, ((6.0 + 16.0 * i as f64) * scale) as i32),
            style.clone(),
        ))?;
    }
    let mut row = 3.0;
    if f.stop_force_n != 0.0 {
        let stop = if f.stop_force_n > 0.0 { "on the bump stop" } else { "on the rebound stop" };
        let warn = (FontFamily::SansSerif, 14.0 * scale).into_font().color(&RGBColor(200, 30, 30)).pos(left);
        root.draw(&Text::new(
            format!("{stop}: {} N", format_sig(f.stop_force_n.abs(), 3)),
            ((6.0 * scale) as i32, ((6.0 + 16.0 * row) * scale) as i32),
            warn,
        ))?;
        row += 1.0;
    }
    let mut warnings: Vec<String> = Vec::new();
    if !f.in_contact {
        warnings.push("airborne: tire force 0".to_string());
    }
    warnings.extend(extra);
    for text in warnings {
        let warn = (FontFamily::SansSerif, 14.0 * scale).into_font().color(&RGBColor(200, 30, 30)).pos(left);
        root.draw(&Text::new(text, ((6.0 * scale) as i32, ((6.0 + 16.0 * row) * scale) as i32), warn))?;
        row += 1.0;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zigzag_spans_its_ends() {
        let z = zigzag(0.0, 0.0, 1.0, 4, 0.1);
        assert_eq!(z[0], (0.0, 0.0));
        assert_eq!(*z.last().expect("points"), (0.0, 1.0));
        assert!(z.iter().all(|p| p.1 >= 0.0 && p.1 <= 1.0));
    }
}
