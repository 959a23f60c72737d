//! Headless-browser component tests (wasm-bindgen-test in Chromium): the app mounts, a slider
//! input changes the results and redraws the chart, a bad typed value shows the message and
//! keeps the last good result.
#![cfg(target_arch = "wasm32")]

use std::time::Duration;

use qcar_web::App;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{Element, HtmlCanvasElement, HtmlInputElement};

wasm_bindgen_test_configure!(run_in_browser);

async fn settle() {
    yew::platform::time::sleep(Duration::from_millis(60)).await;
}

async fn mount() -> Element {
    let doc = web_sys::window().and_then(|w| w.document()).expect("a document");
    let root = doc.create_element("div").expect("div");
    root.set_attribute("style", "width: 900px").expect("style");
    doc.body().expect("body").append_child(&root).expect("append");
    yew::Renderer::<App>::with_root(root.clone()).render();
    settle().await;
    root
}

fn find<T: JsCast>(root: &Element, selector: &str) -> T {
    root.query_selector(selector)
        .ok()
        .flatten()
        .unwrap_or_else(|| panic!("no element matches {selector}"))
        .dyn_into::<T>()
        .unwrap_or_else(|_| panic!("{selector} has another type"))
}

fn text(root: &Element, selector: &str) -> String {
    find::<Element>(root, selector).text_content().unwrap_or_default()
}

fn draws(canvas: &HtmlCanvasElement) -> u32 {
    canvas.get_attribute("data-draws").and_then(|s| s.parse().ok()).unwrap_or(0)
}

fn fire(target: &HtmlInputElement, kind: &str) {
    let init = web_sys::EventInit::new();
    init.set_bubbles(true); // Yew listens at the root
    let ev = web_sys::Event::new_with_event_init_dict(kind, &init).expect("event");
    target.dispatch_event(&ev).expect("dispatch");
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

    let slider: HtmlInputElement = find(&root, "#param-ks");
    slider.set_value("40000");
    fire(&slider, "input");
    settle().await;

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
