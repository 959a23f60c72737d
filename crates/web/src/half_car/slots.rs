//! Work in proportion to what is on screen, for the half car: each panel sits in a slot that
//! watches whether it is in view and defers what it reads while it is not (the quarter car's
//! hooks, `hooks::use_on_screen` and `hooks::use_deferred`), so a slider dragged at the top of
//! the page computes and draws only the panels seen. What each panel reads:
//!
//! | panel | reads |
//! |---|---|
//! | equations | the car, the speed (the rear input's delay) |
//! | modes | the car, the pinned car |
//! | frequency response | the car, the speed, the seat, the output |
//! | bump | the bump test's input (car, bump, speed, time), the chart |
//! | random road | the car, the speed, the seat, the class, the pinned car |

use std::rc::Rc;

use qcar_sim::half_car::random::spectral_rms;
use qcar_sim::half_car::{HalfCar, HalfCarBumpInput, HalfCarModes, flat_ride, half_car_modes};
use yew::prelude::*;

use super::panels::HalfCarPanel;
use super::panels::bump::HalfCarBumpPanel;
use super::panels::equations::HalfCarEquations;
use super::panels::frf::HalfCarFrfPanel;
use super::panels::modes::HalfCarModesPanel;
use super::panels::random::HalfCarRandomPanel;
use super::state::{HalfCarAction, HalfCarState};
use crate::fold;
use crate::hooks::{use_deferred, use_on_screen};

/// What `panel` reads of `s`, the rest at its default (so that a change it does not read
/// leaves its props equal).
fn read_by(panel: HalfCarPanel, s: &HalfCarState) -> HalfCarState {
    let d = HalfCarState::default();
    let car_and_speed = HalfCarBumpInput { car: s.input.car, speed_m_per_s: s.input.speed_m_per_s, ..d.input };
    match panel {
        HalfCarPanel::Equations => HalfCarState { input: car_and_speed, ..d },
        HalfCarPanel::Modes => {
            HalfCarState { input: HalfCarBumpInput { car: s.input.car, ..d.input }, baseline: s.baseline, ..d }
        }
        HalfCarPanel::Frf => HalfCarState {
            input: car_and_speed,
            seat_m: s.seat_m,
            output: s.output,
            quarter_overlay: s.quarter_overlay,
            baseline: s.baseline,
            ..d
        },
        HalfCarPanel::Bump => HalfCarState { input: s.input, chart: s.chart, baseline: s.baseline, ..d },
        HalfCarPanel::Random => {
            HalfCarState { input: car_and_speed, seat_m: s.seat_m, class: s.class, baseline: s.baseline, ..d }
        }
    }
}

thread_local! {
    /// The last car's modes: the modes and the frequency response panels both show them, and a
    /// car slider moves both at once.
    static LAST_MODES: std::cell::RefCell<Option<(HalfCar, Rc<HalfCarModes>)>> = const { std::cell::RefCell::new(None) };
}

/// The modes of `car`, computed once for the panels that show them.
fn shared_modes(car: &HalfCar) -> Rc<HalfCarModes> {
    LAST_MODES.with(|last| {
        let mut last = last.borrow_mut();
        match &*last {
            Some((c, m)) if c == car => Rc::clone(m),
            _ => {
                let m = Rc::new(half_car_modes(car));
                *last = Some((*car, Rc::clone(&m)));
                m
            }
        }
    })
}

/// Properties of [`HalfCarSlot`].
#[derive(Properties, PartialEq)]
pub struct HalfCarSlotProps {
    /// Which panel.
    pub panel: HalfCarPanel,
    /// The whole state.
    pub state: HalfCarState,
    /// The reducer's dispatcher (the panels' selects).
    pub dispatch: UseReducerDispatcher<HalfCarState>,
    /// Whether it is at the top of the page (or embedded alone): it guesses it is seen.
    #[prop_or_default]
    pub top: bool,
    /// Whether it is folded to its heading (`None`: it cannot fold, as in an embed).
    #[prop_or_default]
    pub folded: Option<bool>,
}

/// One half-car panel, computed while it is seen.
#[function_component(HalfCarSlot)]
pub fn half_car_slot(props: &HalfCarSlotProps) -> Html {
    let node = use_node_ref();
    let on_screen = use_on_screen(node.clone(), props.top);
    let folded = props.folded == Some(true);
    let latest = read_by(props.panel, &props.state);
    let shown = use_deferred(latest.clone(), on_screen, folded);
    let current = shown.as_ref() == Some(&latest);
    let car = shown.as_ref().map(|s| s.input.car);
    let wants_modes = matches!(props.panel, HalfCarPanel::Modes | HalfCarPanel::Frf);
    let modes = use_memo(car.filter(|_| wants_modes), |car| car.as_ref().map(shared_modes));
    let random_inputs = shown
        .as_ref()
        .filter(|_| props.panel == HalfCarPanel::Random)
        .map(|s| (s.input.car, s.input.speed_m_per_s.to_bits(), s.seat_m.to_bits(), s.class));
    let rms_of = |car: &HalfCar, (v, seat, class): (u64, u64, qcar_sim::iso8608::RoadClass)| {
        Rc::new(spectral_rms(car, class, f64::from_bits(v), f64::from_bits(seat)))
    };
    let rms = use_memo(random_inputs, |i| i.map(|(car, v, seat, class)| rms_of(&car, (v, seat, class))));
    // The pinned car's, on the same road and seat (its own memo: a slider leaves it be).
    let base_inputs =
        random_inputs.and_then(|(_, v, seat, class)| shown.as_ref()?.baseline.map(|b| (b, v, seat, class)));
    let base_rms = use_memo(base_inputs, |i| i.map(|(b, v, seat, class)| rms_of(&b, (v, seat, class))));
    let base_car = shown.as_ref().filter(|_| props.panel == HalfCarPanel::Modes).and_then(|s| s.baseline);
    let base_modes = use_memo(base_car, |b| b.as_ref().map(|b| Rc::new(half_car_modes(b))));
    let flat =
        use_memo(car.filter(|_| props.panel == HalfCarPanel::Modes), |car| car.as_ref().map(|c| Rc::new(flat_ride(c))));
    // The panels' callbacks made once (a new closure each render would differ from the last and
    // re-render the panel on every change of the page).
    let d = props.dispatch.clone();
    let on_output = use_callback(d.clone(), |o, d| d.dispatch(HalfCarAction::SetOutput(o)));
    let on_overlay = use_callback(d.clone(), |on, d| d.dispatch(HalfCarAction::SetQuarterOverlay(on)));
    let on_chart = use_callback(d.clone(), |c, d| d.dispatch(HalfCarAction::SetChart(c)));
    let on_class = use_callback(d.clone(), |c, d| d.dispatch(HalfCarAction::SetClass(c)));
    let panel = props.panel;
    let toggle = Callback::from(move |_: MouseEvent| d.dispatch(HalfCarAction::ToggleFold(panel)));
    let rms = (*rms).clone();
    let slot = fold::Slot {
        node,
        key: panel.key(),
        title: panel.title(),
        folded: props.folded,
        current: Some(current),
        toggle,
    };
    fold::slot(slot, || match (shown, (*modes).clone(), (*flat).clone()) {
        (None, ..) => placeholder(props.panel),
        (Some(s), modes, flat) => {
            let (car, v) = (s.input.car, s.input.speed_m_per_s);
            match (props.panel, modes, flat) {
                (HalfCarPanel::Equations, ..) => html! { <HalfCarEquations {car} speed_m_per_s={v} /> },
                (HalfCarPanel::Modes, Some(modes), Some(flat)) => {
                    html! { <HalfCarModesPanel {car} {modes} {flat} baseline={(*base_modes).clone()} /> }
                }
                (HalfCarPanel::Frf, Some(modes), _) => {
                    html! { <HalfCarFrfPanel {car} {modes} speed_m_per_s={v} seat_m={s.seat_m} output={s.output} {on_output}
                    quarter_overlay={s.quarter_overlay} {on_overlay} baseline={s.baseline} /> }
                }
                (HalfCarPanel::Bump, ..) => {
                    html! { <HalfCarBumpPanel input={s.input} chart={s.chart} {on_chart} baseline={s.baseline} /> }
                }
                (HalfCarPanel::Random, ..) => match rms {
                    Some(rms) => html! { <HalfCarRandomPanel {car} {rms} baseline={(*base_rms).clone()} {on_class} /> },
                    None => placeholder(HalfCarPanel::Random),
                },
                (p, ..) => placeholder(p),
            }
        }
    })
}

fn placeholder(panel: HalfCarPanel) -> Html {
    html! {
        <section class={classes!("panel", "placeholder", format!("placeholder-{}", panel.key()))}
            id={format!("{}-panel", panel.key())} aria-label={panel.title()} aria-busy="true">
            <h2>{ panel.title() }</h2>
        </section>
    }
}
