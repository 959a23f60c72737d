//! Headless-browser component tests (wasm-bindgen-test in Chromium): the app mounts, a slider
//! input changes the results and redraws the chart, a bad typed value shows the message and
//! keeps the last good result.
#![cfg(target_arch = "wasm32")]

use std::time::Duration;

use qcar_web::App;
use wasm_bindgen_test::*;
use web_sys::{Element, HtmlCanvasElement, HtmlInputElement};

mod common;

use common::{find, fire};

wasm_bindgen_test_configure!(run_in_browser);

async fn settle() {
    yew::platform::time::sleep(Duration::from_millis(60)).await;
}

/// Waits until `done()` holds, at most 3 s: an off-screen chart redraws when the page is idle
/// (within a second), a slider change lands on the next animation frame.
async fn until(done: impl Fn() -> bool) {
    for _ in 0..60 {
        if done() {
            return;
        }
        yew::platform::time::sleep(Duration::from_millis(50)).await;
    }
}

/// Waits until the charts `canvases` have drawn and then not drawn again for 400 ms (at most
/// 4 s): a chart off screen draws at an idle moment, which a loaded machine delays.
async fn steady(canvases: &[&HtmlCanvasElement]) {
    let counts = || canvases.iter().map(|c| draws(c)).collect::<Vec<_>>();
    let mut last = counts();
    let mut still = 0;
    for _ in 0..80 {
        yew::platform::time::sleep(Duration::from_millis(50)).await;
        let now = counts();
        still = if now == last && now.iter().all(|&n| n >= 1) { still + 1 } else { 0 };
        if still >= 8 {
            return;
        }
        last = now;
    }
}

/// Mounts the app as if the page were opened with `query` (the app reads the URL at mount and
/// keeps it in step with its state).
async fn mount_with(query: &str) -> Element {
    // The apps of earlier tests stay mounted and write their state into the URL 250 ms after
    // their last change: let any such write land before this test sets the URL it starts from.
    yew::platform::time::sleep(Duration::from_millis(300)).await;
    let window = web_sys::window().expect("a window");
    let path = window.location().pathname().expect("a path");
    window
        .history()
        .expect("history")
        .replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&format!("{path}{query}")))
        .expect("replaceState");
    let doc = window.document().expect("a document");
    // These tests read every panel at once: off-screen panels do not wait (renders.rs tests that).
    qcar_web::hooks::set_deferring(false);
    let root = doc.create_element("div").expect("div");
    root.set_attribute("style", "width: 900px").expect("style");
    doc.body().expect("body").append_child(&root).expect("append");
    yew::Renderer::<App>::with_root(root.clone()).render();
    settle().await;
    // The bump run comes from the runs worker: here (no worker) from its fallback, once the
    // worker has failed to start.
    until(|| root.query_selector("#bump-metrics").ok().flatten().is_some()).await;
    root
}

async fn mount() -> Element {
    mount_with("").await
}

fn text(root: &Element, selector: &str) -> String {
    find::<Element>(root, selector).text_content().unwrap_or_default()
}

fn draws(canvas: &HtmlCanvasElement) -> u32 {
    canvas.get_attribute("data-draws").and_then(|s| s.parse().ok()).unwrap_or(0)
}

const BODY_HZ: &str = "#undamped-modes tr[data-mode='body bounce'] td[data-q='freq_hz']";

#[wasm_bindgen_test]
async fn slider_input_recomputes_and_redraws() {
    let root = mount().await;
    assert_eq!(text(&root, BODY_HZ), "1.3771");
    let canvas: HtmlCanvasElement = find(&root, "#frf-chart");
    let n0 = draws(&canvas);
    assert!(n0 >= 1, "chart drawn after mount");
    let before = canvas.to_data_url().expect("data url");

    // A logarithmic slider: position 594 of 1000 is Ks = 1000·500^0.594 ≈ 40 100 N/m.
    let slider: HtmlInputElement = find(&root, "#param-ks");
    slider.set_value("594");
    fire(&slider, "input");
    settle().await;
    until(|| draws(&canvas) > n0).await;

    let body: f64 = text(&root, BODY_HZ).parse().expect("a number");
    assert!(body > 1.8 && body < 2.0, "stiffer spring raises body bounce: {body}");
    assert!(draws(&canvas) > n0, "chart redrew");
    assert_ne!(canvas.to_data_url().expect("data url"), before, "chart pixels changed");
    assert!(canvas.get_attribute("data-error").is_none());
}

#[wasm_bindgen_test]
async fn out_of_range_number_shows_message_and_keeps_result() {
    let root = mount().await;
    let number: HtmlInputElement = find(&root, "input.param-number[data-key='mu']");
    number.set_value("0");
    fire(&number, "change");
    settle().await;
    let notice = text(&root, "#notice");
    assert!(notice.contains("Unsprung mass (mu)") && notice.contains("allowed 5 to 500 kg"), "{notice}");
    assert_eq!(text(&root, BODY_HZ), "1.3771", "last good result stays");

    number.set_value("60");
    fire(&number, "change");
    settle().await;
    assert!(root.query_selector("#notice").ok().flatten().is_none(), "notice cleared by a good value");
    assert_ne!(text(&root, BODY_HZ), "1.3771");
}

#[wasm_bindgen_test]
async fn a_number_being_typed_survives_a_rerender() {
    // Keys typed into a parameter's box stay there until Enter or leaving the box, even when
    // the panel re-renders meanwhile (here: another slider moves).
    let root = mount().await;
    let number: HtmlInputElement = find(&root, "input.param-number[data-key='mu']");
    number.set_value("6");
    fire(&number, "input");
    let ks: HtmlInputElement = find(&root, "#param-ks");
    ks.set_value("600");
    fire(&ks, "input");
    settle().await;
    until(|| text(&root, BODY_HZ) != "1.3771").await;
    assert_ne!(text(&root, BODY_HZ), "1.3771", "the Ks move re-rendered the panel");
    assert_eq!(number.value(), "6", "the typed text stays");
    number.set_value("61");
    fire(&number, "input");
    fire(&number, "change");
    settle().await;
    assert_eq!(number.value(), "61");
    let wheel = text(&root, "#undamped-modes tr[data-mode='wheel hop'] td[data-q='freq_hz']");
    assert!(wheel.parse::<f64>().expect("a number") < 10.0, "Mu = 61 kg lowers the wheel hop: {wheel}");
}

#[wasm_bindgen_test]
async fn every_panel_renders() {
    let root = mount().await;
    // The MathML lands one tick after the first paint.
    until(|| root.query_selector("#equations-math math").ok().flatten().is_some()).await;
    assert!(root.query_selector("#equations-math math").ok().flatten().is_some(), "MathML equations");
    assert!(text(&root, "#equations-math").contains("20\u{2009}000"), "equations carry the numbers (Ks)");
    assert_eq!(text(&root, "#damped-modes tr[data-mode='wheel hop'] td[data-q='zeta']"), "0.1237");
    for id in ["#frf-chart", "#modes-chart", "#bump-displacement", "#bump-sprung-accel", "#bump-tire-force"] {
        let c: HtmlCanvasElement = find(&root, id);
        assert!(draws(&c) >= 1, "{id} drawn");
        assert!(c.get_attribute("data-error").is_none(), "{id} drew without error");
    }
    assert_eq!(text(&root, "#bump-metrics td[data-q='n_liftoffs']"), "1");
    assert_eq!(text(&root, "#bump-metrics td[data-q='peak_sprung_accel']"), "7.456");
    assert!(text(&root, "#damper-convention").contains("v = żs − żu"));
    // ISO 2631-1 Annex C: between 0.63 and 0.8 m/s² the only band is "fairly uncomfortable";
    // the default car on class C at 36 km/h lies there (docs/model.md, "Random road").
    let weighted = text(&root, "#random-rms td[data-q='weighted']");
    let aw: f64 = weighted.split(' ').next().and_then(|n| n.parse().ok()).expect("a number first");
    assert!(aw > 0.63 && aw < 0.8, "{weighted}");
    assert!(weighted.ends_with("(fairly uncomfortable)"), "ISO 2631 wording: {weighted}");
    let map: HtmlCanvasElement = find(&root, "#design-map");
    assert!(draws(&map) >= 1, "design map drawn");
}

#[wasm_bindgen_test]
async fn bump_speed_reruns_the_bump_but_not_the_frf() {
    let root = mount().await;
    let frf: HtmlCanvasElement = find(&root, "#frf-chart");
    let bump: HtmlCanvasElement = find(&root, "#bump-sprung-accel");
    steady(&[&frf, &bump]).await;
    let (f0, b0) = (draws(&frf), draws(&bump));
    let speed: HtmlInputElement = find(&root, "#param-speed");
    speed.set_value("54"); // km/h
    fire(&speed, "input");
    settle().await;
    until(|| draws(&bump) > b0).await;
    assert!(draws(&bump) > b0, "bump charts redrew");
    assert_eq!(draws(&frf), f0, "the FRF does not depend on the speed: not redrawn");
    assert_ne!(text(&root, "#bump-metrics td[data-q='peak_sprung_accel']"), "7.456");
}

#[wasm_bindgen_test]
async fn pin_as_baseline_overlays_every_chart_and_table() {
    let root = mount().await;
    let frf: HtmlCanvasElement = find(&root, "#frf-chart");
    steady(&[&frf]).await;
    assert_eq!(frf.get_attribute("data-series").as_deref(), Some("1"));
    find::<web_sys::HtmlElement>(&root, "#pin").click();
    settle().await;
    // Position 627 of the logarithmic damper slider: Cs ≈ 1500 N·s/m.
    let slider: HtmlInputElement = find(&root, "#param-cs");
    slider.set_value("627");
    fire(&slider, "input");
    settle().await;
    let travel: HtmlCanvasElement = find(&root, "#bump-travel");
    until(|| {
        travel.get_attribute("data-series").as_deref() == Some("2")
            && frf.get_attribute("data-series").as_deref() == Some("2")
    })
    .await;
    assert_eq!(frf.get_attribute("data-series").as_deref(), Some("2"), "baseline overlaid on the FRF");
    assert_eq!(travel.get_attribute("data-series").as_deref(), Some("2"), "and on the bump charts");
    assert_eq!(text(&root, "#bump-metrics td[data-q='peak_sprung_accel-baseline']"), "7.456");
    assert_ne!(text(&root, "#bump-metrics td[data-q='peak_sprung_accel']"), "7.456");
    assert!(root.query_selector("#undamped-modes td[data-q='freq_hz-baseline']").ok().flatten().is_some());
    find::<web_sys::HtmlElement>(&root, "#unpin").click();
    settle().await;
    until(|| frf.get_attribute("data-series").as_deref() == Some("1")).await;
    assert_eq!(frf.get_attribute("data-series").as_deref(), Some("1"));
}

#[wasm_bindgen_test]
async fn a_bad_url_parameter_shows_a_notice_and_the_default() {
    let root = mount_with("?ms=abc&kt=250000&zz=1").await;
    let notice = text(&root, "#notice");
    assert!(notice.contains("URL parameter ms=abc: not a number; using the default 240 kg"), "{notice}");
    // Independent reference: the lower root of det(K − ω²M) = 0 for the report car with
    // Kt = 250 000 N/m (docs/model.md, "Undamped modes"), shown to 5 significant digits.
    let (ms, mu, ks, kt) = (240.0f64, 42.0f64, 20_000.0f64, 250_000.0f64);
    let (a, b, c) = (ms * mu, ms * (ks + kt) + mu * ks, ks * kt);
    let omega_sq = 2.0 * c / (b + (b * b - 4.0 * a * c).sqrt());
    let want = format!("{:.4}", omega_sq.sqrt() / std::f64::consts::TAU);
    assert_eq!(text(&root, BODY_HZ), want, "kt=250000 from the link applies, ms falls back to 240");
    yew::platform::time::sleep(Duration::from_millis(400)).await; // the URL follows after 250 ms
    let search = web_sys::window().expect("window").location().search().expect("search");
    assert!(search.contains("ms=240") && search.contains("kt=250000"), "the URL now carries the state: {search}");
}

#[wasm_bindgen_test]
async fn scrubbing_into_the_flight_shows_airborne() {
    let root = mount().await;
    let scrubber: HtmlInputElement = find(&root, "#time-scrubber");
    let state = || find::<Element>(&root, "#contact-state").get_attribute("data-contact").unwrap_or_default();
    assert_eq!(state(), "in contact");
    // docs/model.md default bump: the wheel is airborne from 0.256 s to 0.269 s.
    scrubber.set_value("0.262");
    fire(&scrubber, "input");
    settle().await;
    assert_eq!(state(), "airborne");
    let car: HtmlCanvasElement = find(&root, "#car-chart");
    until(|| draws(&car) >= 2).await;
    assert!(draws(&car) >= 2, "the schematic redrew");
    scrubber.set_value("0.5");
    fire(&scrubber, "input");
    settle().await;
    assert_eq!(state(), "in contact");
}

/// In the browser a number's text is read by JavaScript's parser (`qcar_sim::number`): the same
/// texts accepted as Rust's `str::parse::<f64>` and the same value, bit for bit, on edge cases
/// and on 20 000 shortest and scientific texts of pseudo-random doubles.
#[wasm_bindgen_test]
fn numbers_read_in_the_browser_as_rust_reads_them() {
    use qcar_sim::number::parse_number;
    let same = |text: &str| {
        let rust = text.parse::<f64>().ok();
        let js = parse_number(text);
        let equal = match (rust, js) {
            (Some(a), Some(b)) => a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
            (None, None) => true,
            _ => false,
        };
        assert!(equal, "{text:?}: Rust {rust:?}, the page {js:?}");
    };
    for t in qcar_sim::number::TRICKY_TEXTS {
        same(t);
    }
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    for _ in 0..20_000 {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        let x = f64::from_bits(seed);
        same(&format!("{x}"));
        same(&format!("{x:e}"));
    }
}
