//! Draws charts on plotters' SVG backend and checks what a reader would look for: axis labels,
//! the title, one path per series, markers; and that geometry maps pixels back to data.

use plotters::prelude::*;
use qcar_plot::{FreqMark, FreqUnit, FrfView, draw, frf_chart};
use qcar_sim::{FrequencyGrid, FrfOutput, LinearModel, QuarterCar, frequency_response};

fn svg_of(chart: &qcar_plot::Chart) -> (String, qcar_plot::Geometry) {
    let mut out = String::new();
    let geom = {
        let root = SVGBackend::with_string(&mut out, (800, 500)).into_drawing_area();
        let g = draw(&root, chart, 1.0).expect("draws");
        root.present().expect("presents");
        g
    };
    (out, geom)
}

#[test]
fn frf_chart_has_labels_lines_and_markers() {
    let lin = LinearModel::from_car(&QuarterCar::report_car());
    let frf = frequency_response(&lin, &FrequencyGrid::default_hz());
    let marks = [FreqMark { label: "body 1.38 Hz".into(), freq_hz: 1.377 }];
    let chart = frf_chart(&frf, &FrfView::default(), &marks, Some(&frf));
    let (svg, geom) = svg_of(&chart);
    for needle in ["Frequency f (Hz)", "Body displacement |Zs/Z0| (m/m)", "body 1.38 Hz", "baseline", "current"] {
        assert!(svg.contains(needle), "SVG lacks '{needle}'");
    }
    // Decade labels on the log frequency axis.
    let texts: Vec<&str> = svg.lines().map(str::trim).collect();
    for tick in ["0.1", "1", "10", "100"] {
        assert!(texts.contains(&tick), "SVG lacks tick label {tick}");
    }
    assert!(svg.matches("<polyline").count() >= 2, "a line per series");
    // Pixel → data round trip at the plot centre.
    let (l, t, r, b) = geom.plot_px;
    let (x, y) = geom.pixel_to_data(((l + r) / 2) as f64, ((t + b) / 2) as f64).expect("inside");
    assert!((geom.x_to_pixel(x) - ((l + r) / 2) as f64).abs() < 1e-6);
    assert!((geom.y_to_pixel(y) - ((t + b) / 2) as f64).abs() < 1e-6);
    assert!(geom.pixel_to_data((l - 5) as f64, t as f64).is_none());
}

#[test]
fn report_view_is_in_rad_per_s_and_phase_is_linear() {
    let lin = LinearModel::from_car(&QuarterCar::report_car());
    let frf = frequency_response(&lin, &FrequencyGrid::log_rad_s(0.1, 100.0, 200).expect("grid"));
    let (svg, geom) = svg_of(&frf_chart(&frf, &FrfView::report(), &[], None));
    assert!(svg.contains("Angular frequency ω (rad/s)"));
    assert!(geom.x_log && geom.y_log);
    assert!((geom.x_range.0 - 0.1).abs() < 1e-9 && (geom.x_range.1 - 100.0).abs() < 1e-9, "{:?}", geom.x_range);
    let view = FrfView { phase: true, output: FrfOutput::TireForce, unit: FreqUnit::Hz, ..FrfView::default() };
    let (svg, geom) = svg_of(&frf_chart(&frf, &view, &[], None));
    assert!(svg.contains("Phase (°)"));
    assert!(!geom.y_log);
}

#[test]
fn empty_and_degenerate_data_still_draw() {
    let mut chart = frf_chart(
        &frequency_response(
            &LinearModel::from_car(&QuarterCar::report_car()),
            &FrequencyGrid::from_hz(vec![1.0]).expect("grid"),
        ),
        &FrfView::default(),
        &[],
        None,
    );
    let _ = svg_of(&chart);
    chart.series[0].points = vec![(f64::NAN, 1.0), (1.0, f64::INFINITY), (2.0, -1.0)];
    let (svg, _) = svg_of(&chart);
    assert!(!svg.contains("NaN"));
}
