//! Re-render only what changed (wasm-bindgen-test in Chromium): each panel counts its renders
//! (`qcar_web::perf::render_count`), and a change must re-render only the panels whose inputs
//! it changes.
#![cfg(target_arch = "wasm32")]

use qcar_web::App;
use qcar_web::perf::render_count;
use wasm_bindgen_test::*;
use web_sys::{Element, HtmlElement, HtmlInputElement};

mod common;

use common::{find, fire, mount_wide, rerendered, wait};

wasm_bindgen_test_configure!(run_in_browser);

async fn mount() -> Element {
    // The render-isolation checks read every panel: off-screen panels do not wait at first (the
    // last part of the test turns the deferral on).
    let root = mount_wide::<App>();
    quiet().await;
    root
}

/// Waits until no component has rendered for 300 ms (the first render and the design map's
/// debounce are over).
async fn quiet() {
    common::quiet(&PANELS).await;
}

/// Every component that counts its renders (`qcar_web::perf::count_render`), panels and the
/// pieces that tick.
const PANELS: [&str; 17] = [
    "app",
    "compute-linear",
    "compute-bump",
    "params-panel",
    "equations-panel",
    "modes-panel",
    "modes-picture",
    "frf-panel",
    "bump-panel",
    "bump-playback",
    "random-panel",
    "random-time-domain",
    "real-road-panel",
    "profile-source",
    "iri-report",
    "road-ride",
    "ride-playback",
];

/// The index of a component in [`PANELS`].
fn at(name: &str) -> usize {
    PANELS.iter().position(|p| *p == name).expect("a counted component")
}

fn counts() -> Vec<(&'static str, u32)> {
    common::counts(&PANELS)
}

// One test, one app, the checks in sequence: the counts are per component name, so no other
// app may render meanwhile.
#[wasm_bindgen_test]
async fn each_change_rerenders_only_what_it_changes() {
    let root = mount().await;

    // A time-scrubber move, then playback ticks: the playback component only.
    let scrubber: HtmlInputElement = find(&root, "#time-scrubber");
    let before = counts();
    scrubber.set_value("0.3");
    fire(&scrubber, "input");
    wait(60).await;
    assert_eq!(rerendered(&before), ["bump-playback"], "scrubber");
    // The ride's scrubber (the second playback on the page): that playback only.
    let ride_scrubber: HtmlInputElement = find(&root, "#ride-time-scrubber");
    let before = counts();
    ride_scrubber.set_value("1.5");
    fire(&ride_scrubber, "input");
    wait(60).await;
    assert_eq!(rerendered(&before), ["ride-playback"], "the ride's scrubber");
    find::<HtmlElement>(&root, "#play").click();
    wait(60).await;
    let before = counts();
    wait(300).await; // some 18 frames of playback
    assert!(render_count("bump-playback") > before[at("bump-playback")].1 + 3, "playback ticks");
    assert_eq!(rerendered(&before), ["bump-playback"], "playback");
    find::<HtmlElement>(&root, "#play").click();
    wait(60).await;

    // A frame of the mode animation: the picture only.
    find::<HtmlElement>(&root, "#animate-modes").click();
    wait(60).await;
    let before = counts();
    wait(300).await;
    assert!(render_count("modes-picture") > before[at("modes-picture")].1 + 3, "the picture moves");
    assert_eq!(rerendered(&before), ["modes-picture"], "mode animation");
    find::<HtmlElement>(&root, "#animate-modes").click();
    wait(60).await;

    // A road slider: none of the linear panels.
    let speed: HtmlInputElement = find(&root, "#param-speed");
    let before = counts();
    speed.set_value("54");
    fire(&speed, "input");
    wait(100).await;
    let changed = rerendered(&before);
    for untouched in [
        "equations-panel",
        "modes-panel",
        "modes-picture",
        "frf-panel",
        "real-road-panel",
        "profile-source",
        "iri-report",
        "road-ride",
        "ride-playback",
    ] {
        assert!(!changed.contains(&untouched), "road slider: {untouched} re-rendered: {changed:?}");
    }
    assert!(changed.contains(&"bump-panel") && changed.contains(&"random-panel"), "{changed:?}");
    quiet().await; // the design map's debounce

    // A car slider after a time-domain run: not the run's table (the run is marked as stale).
    find::<HtmlElement>(&root, "#run-random").click();
    wait(100).await;
    assert!(root.query_selector("#random-time-domain").ok().flatten().is_some(), "the run's table");
    let before = counts();
    let ms: HtmlInputElement = find(&root, "#param-ms");
    ms.set_value("300");
    fire(&ms, "input");
    wait(100).await;
    let changed = rerendered(&before);
    assert!(!changed.contains(&"random-time-domain"), "car slider: {changed:?}");
    // The real road: the ride's controls follow the car; the profile, its IRI and the shown
    // ride (run with the car it had, until the sliders rest) do not.
    for untouched in ["profile-source", "iri-report", "ride-playback"] {
        assert!(!changed.contains(&untouched), "car slider: {untouched} re-rendered: {changed:?}");
    }
    assert!(changed.contains(&"road-ride"), "{changed:?}");
    assert!(changed.contains(&"random-panel") && changed.contains(&"frf-panel"), "{changed:?}");
    assert!(root.query_selector("#random-stale").ok().flatten().is_some(), "the old run is marked as such");
    quiet().await;

    // A car slider dragged (a move every 15 ms for 180 ms): the equations follow at most every
    // 120 ms (their MathML is laid out again each time), the modal table every move, and the
    // equations end on the last value (the one the number box shows).
    let before = render_count("equations");
    let modes_before = render_count("modes-panel");
    let start = qcar_web::perf::now_ms();
    for position in (251..=317).step_by(6) {
        ms.set_value(&position.to_string());
        fire(&ms, "input");
        wait(15).await;
    }
    let elapsed = qcar_web::perf::now_ms() - start;
    let during = render_count("equations") - before;
    // At once, then once per 120 ms at most (a slow machine stretches the drag: so the bound).
    let most = 1 + (elapsed / 120.0).floor() as u32;
    assert!((1..=most).contains(&during), "the equations rendered {during} times in a 12-move drag of {elapsed} ms");
    assert!(render_count("modes-panel") - modes_before >= 6, "the modal table follows every move");
    wait(300).await;
    let math = find::<Element>(&root, "#equations-math").inner_html();
    let shown = find::<HtmlInputElement>(&root, "input.param-number[data-key='ms']").value();
    assert!(math.contains(&format!("<mn>{shown}</mn>")), "the equations end on Ms = {shown} kg: {}", &math[..200]);

    // Work in proportion to what is on screen: with the equations in view (this page has no
    // style sheet: the panels stack, the bump panel far below), a car slider dragged moves the
    // panels in view only; the bump panel neither simulates nor renders until the slider
    // rests, then catches up once; in view, it follows every move.
    qcar_web::hooks::set_deferring(true);
    find::<Element>(&root, "#equations-panel").scroll_into_view();
    wait(300).await;
    let bump_panel = find::<Element>(&root, "#bump-panel");
    let top = bump_panel.get_bounding_client_rect().top();
    let height = web_sys::window().and_then(|w| w.inner_height().ok()).and_then(|h| h.as_f64()).unwrap_or(0.0);
    assert!(top > height + 250.0, "the bump panel is off screen: top {top} px, viewport {height} px");
    let before = counts();
    for position in (300..=340).step_by(4) {
        ms.set_value(&position.to_string());
        fire(&ms, "input");
        wait(20).await;
    }
    let changed = rerendered(&before);
    for deferred in ["compute-bump", "bump-panel", "bump-playback", "random-panel", "real-road-panel", "road-ride"] {
        assert!(!changed.contains(&deferred), "off screen, {deferred} worked during the drag: {changed:?}");
    }
    assert!(changed.contains(&"equations-panel") && changed.contains(&"params-panel"), "{changed:?}");
    wait(qcar_web::hooks::SETTLE_MS as u64 + 300).await;
    assert_eq!(render_count("compute-bump"), before[at("compute-bump")].1 + 1, "caught up once");
    let shown = find::<HtmlInputElement>(&root, "input.param-number[data-key='ms']").value();
    bump_panel.scroll_into_view();
    wait(300).await;
    let in_view = counts();
    ms.set_value("301");
    fire(&ms, "input");
    wait(100).await;
    assert_eq!(render_count("compute-bump"), in_view[at("compute-bump")].1 + 1, "in view, at once (Ms was {shown} kg)");

    // Folded (its "Fold" button), the bump panel shows its heading and does no work at all, on
    // screen or not, not even the catch-up once the slider rests; shown again, it computes once.
    find::<HtmlElement>(&root, ".panel-slot[data-panel='bump'] > .fold-panel").click();
    wait(100).await;
    let folded = find::<Element>(&root, "#bump-panel");
    let class = folded.get_attribute("class").unwrap_or_default();
    assert!(class.contains("folded-panel"), "folded: {}", folded.outer_html());
    folded.scroll_into_view();
    wait(300).await;
    let before = counts();
    for position in (340..=380).step_by(4) {
        ms.set_value(&position.to_string());
        fire(&ms, "input");
        wait(20).await;
    }
    wait(qcar_web::hooks::SETTLE_MS as u64 + 300).await;
    let changed = rerendered(&before);
    for idle in ["compute-bump", "bump-panel", "bump-playback"] {
        assert!(!changed.contains(&idle), "folded, {idle} worked: {changed:?}");
    }
    find::<HtmlElement>(&root, "#bump-panel [data-unfold]").click();
    wait(300).await;
    assert_eq!(render_count("compute-bump"), before[at("compute-bump")].1 + 1, "shown: computed once");
    assert!(rerendered(&before).contains(&"bump-panel"), "shown again");
}
