//! The half car's page: its own bundle (the `qcar-half-car` binary, loaded when the link says
//! `model=half-car`), the simulation's half car described for the page framework
//! (`crate::page`): what it is, what it reads, what it shows.
//!
//! - [`state`]: its state and what the user can do (values checked against the table rows).
//! - [`link`]: its link keys, the CLI's flag names.
//! - [`controls`]: its sliders; [`summary`]: its printed values.
//! - [`panels`]: equations, modes and flat ride, frequency response, bump, random road.

pub mod controls;
pub mod link;
pub mod panels;
pub mod state;
pub mod summary;

use qcar_sim::half_car::random::{HalfCarSpectralRms, spectral_rms};
use qcar_sim::half_car::{HalfCar, HalfCarBumpInput, HalfCarModes, flat_ride, half_car_modes, half_car_presets};
use qcar_sim::iso8608::RoadClass;
use yew::prelude::*;

use crate::page::cache::Recent;
use crate::page::{Page, PageState, Pairs, Preset, Shows};
use panels::HalfCarPanel;
use panels::bump::HalfCarBumpPanel;
use panels::equations::HalfCarEquations;
use panels::frf::HalfCarFrfPanel;
use panels::modes::HalfCarModesPanel;
use panels::random::HalfCarRandomPanel;
use state::{HalfCarAction, HalfCarState, seat_on};

/// The half car's page.
pub struct HalfCarPage;

/// What a panel reads: the state with what it does not read at its default, and the pinned car.
#[derive(Debug, Clone, PartialEq)]
pub struct Reads {
    /// The state.
    pub s: HalfCarState,
    /// The pinned car (drawn dashed beside the current one: the same road and speed).
    pub baseline: Option<HalfCar>,
}

thread_local! {
    /// The modes of the last cars: the modes and the frequency response panels show the current
    /// car's (a car slider moves both), the modes panel the pinned car's beside them.
    static MODES: Recent<HalfCar, HalfCarModes, 3> = const { Recent::new() };
    /// The random road's RMS values of the last cars (the current and the pinned).
    static RMS: Recent<(HalfCar, u64, u64, RoadClass), HalfCarSpectralRms, 3> = const { Recent::new() };
}

fn modes_of(car: &HalfCar) -> std::rc::Rc<HalfCarModes> {
    MODES.with(|m| m.get(car, half_car_modes))
}

fn rms_of(car: HalfCar, s: &HalfCarState) -> std::rc::Rc<HalfCarSpectralRms> {
    let key = (car, s.input.speed_m_per_s.to_bits(), s.seat_m.to_bits(), s.class);
    RMS.with(|r| {
        r.get(&key, |(car, v, seat, class)| spectral_rms(car, *class, f64::from_bits(*v), f64::from_bits(*seat)))
    })
}

impl Page for HalfCarPage {
    const MODEL: Option<&'static str> = Some("half-car");
    const NAME: &'static str = "the half car";
    const HEADING: &'static str = "Quarter-Car Lab: the half car";
    const TAGLINE: &'static str =
        "Bounce and pitch: the body on two corners, the rear wheel on the same road one wheelbase later.";
    const CLASS: Option<&'static str> = Some("half-car");
    const RENDER_NAME: &'static str = "hc-app";
    const CONTROLS_EXAMPLE: &'static str = "e.g. speed, ks-front, ks-rear";
    const BASELINE_NOTE: &'static str = "Baseline pinned: the pinned car drawn dashed on the frequency response and over the bump (the same road and speed), and a second column in the modes and random-road tables.";
    const EXERCISE_LINK: &'static [(&'static str, &'static str)] = <HalfCar as qcar_sim::exercise::Subject>::LINK;

    type Panel = HalfCarPanel;
    type State = HalfCarState;
    type Action = HalfCarAction;
    type Pinned = HalfCar;
    type Inputs = Reads;

    fn apply(state: &mut HalfCarState, action: HalfCarAction) -> Result<(), String> {
        state::apply(state, action)
    }

    fn pin(state: &HalfCarState) -> HalfCar {
        state.input.car
    }

    fn presets() -> Vec<Preset> {
        half_car_presets().into_iter().map(|p| Preset { key: p.key, name: p.name, source: p.source }).collect()
    }

    fn preset_of(state: &HalfCarState) -> Option<&'static str> {
        half_car_presets().into_iter().find(|p| p.input.car == state.input.car).map(|p| p.key)
    }

    fn apply_preset(state: &mut HalfCarState, key: &str) -> Result<(), String> {
        let p = half_car_presets().into_iter().find(|p| p.key == key);
        let car = p.ok_or_else(|| format!("preset: no half car '{}'", qcar_sim::params::shortened(key)))?.input.car;
        state.input.car = car;
        state.seat_m = seat_on(&car, state.seat_m);
        Ok(())
    }

    fn write_link(state: &HalfCarState, out: &mut Pairs) {
        link::write(state, out);
    }

    fn read_link(pairs: &[(String, String)], notices: &mut Vec<String>) -> HalfCarState {
        link::read(pairs, notices)
    }

    fn write_pinned(car: &HalfCar, out: &mut Pairs) {
        link::write_pinned(car, out);
    }

    fn read_pinned(pairs: &[(String, String)], notices: &mut Vec<String>) -> Option<HalfCar> {
        link::read_pinned(pairs, notices)
    }

    fn controls(page: &PageState<Self>, act: &Callback<HalfCarAction>, shows: &Shows<Self>) -> Html {
        controls::controls(page, act, shows)
    }

    fn summary(page: &PageState<Self>) -> Vec<String> {
        summary::summary(page)
    }

    fn reads(panel: HalfCarPanel, page: &PageState<Self>) -> Reads {
        let (s, d) = (&page.model, HalfCarState::default());
        let car_and_speed = HalfCarBumpInput { car: s.input.car, speed_m_per_s: s.input.speed_m_per_s, ..d.input };
        let baseline = page.baseline;
        let s = match panel {
            HalfCarPanel::Equations => return Reads { s: HalfCarState { input: car_and_speed, ..d }, baseline: None },
            HalfCarPanel::Modes => HalfCarState { input: HalfCarBumpInput { car: s.input.car, ..d.input }, ..d },
            HalfCarPanel::Frf => HalfCarState {
                input: car_and_speed,
                seat_m: s.seat_m,
                output: s.output,
                quarter_overlay: s.quarter_overlay,
                ..d
            },
            HalfCarPanel::Bump => HalfCarState { input: s.input, chart: s.chart, ..d },
            HalfCarPanel::Random => HalfCarState { input: car_and_speed, seat_m: s.seat_m, class: s.class, ..d },
        };
        Reads { s, baseline }
    }

    fn view(panel: HalfCarPanel, r: &Reads, act: &Callback<HalfCarAction>) -> Html {
        let (s, baseline) = (&r.s, r.baseline);
        let (car, v) = (s.input.car, s.input.speed_m_per_s);
        match panel {
            HalfCarPanel::Equations => html! { <HalfCarEquations {car} speed_m_per_s={v} /> },
            HalfCarPanel::Modes => html! {
                <HalfCarModesPanel {car} modes={modes_of(&car)} flat={std::rc::Rc::new(flat_ride(&car))}
                    baseline={baseline.map(|b| modes_of(&b))} />
            },
            HalfCarPanel::Frf => html! {
                <HalfCarFrfPanel {car} modes={modes_of(&car)} speed_m_per_s={v} seat_m={s.seat_m} output={s.output}
                    on_output={act.reform(HalfCarAction::SetOutput)} quarter_overlay={s.quarter_overlay}
                    on_overlay={act.reform(HalfCarAction::SetQuarterOverlay)} {baseline} />
            },
            HalfCarPanel::Bump => html! {
                <HalfCarBumpPanel input={s.input} chart={s.chart} on_chart={act.reform(HalfCarAction::SetChart)} {baseline} />
            },
            HalfCarPanel::Random => html! {
                <HalfCarRandomPanel {car} rms={rms_of(car, s)} baseline={baseline.map(|b| rms_of(b, s))}
                    on_class={act.reform(HalfCarAction::SetClass)} />
            },
        }
    }

    fn height_px(panel: HalfCarPanel) -> u32 {
        match panel {
            HalfCarPanel::Equations => 900,
            HalfCarPanel::Modes => 1500,
            HalfCarPanel::Frf => 1000,
            HalfCarPanel::Bump => 1500,
            HalfCarPanel::Random => 1000,
        }
    }
}

impl crate::exercise::ExercisePage for HalfCarPage {
    type S = HalfCar;
    const RUNS: crate::worker::client::RunsWorker = RUNS;

    fn case(s: &HalfCarState) -> qcar_sim::half_car::exercise::Case {
        qcar_sim::half_car::exercise::Case { input: s.input, seat_m: s.seat_m, class: s.class }
    }

    fn with_case(s: &HalfCarState, c: &qcar_sim::half_car::exercise::Case) -> HalfCarState {
        HalfCarState { input: c.input, seat_m: c.seat_m, class: c.class, ..s.clone() }
    }
}

/// The model's runs worker (`qcar-half-car-runs`, its own bundle): the bump runs, off the page.
pub const RUNS: crate::worker::client::RunsWorker = crate::worker::client::RunsWorker {
    url: "./qcar-half-car-runs_loader.js",
    #[cfg(feature = "inline-jobs")]
    serve: RUNS_SERVE,
};

/// What the runs worker serves.
pub const RUNS_SERVE: crate::worker::protocol::Serve = serve_runs;

/// The exercises' answers ([`crate::exercise::served`]) and every model's runs of the half car.
fn serve_runs(what: &str, input: &[u8], progress: &mut dyn FnMut(f64)) -> Result<Vec<u8>, String> {
    if let Some(answered) = crate::exercise::served::serve::<HalfCarPage>(what, input) {
        return answered;
    }
    match what {
        "sweep" => crate::page::runs::encode_with(input, |test| crate::worker::jobs::half_car_sweep(&test, progress)),
        other => crate::page::runs::serve_model::<qcar_sim::half_car::HalfCar>(other, input, progress),
    }
}

/// Starts the half car's page (its exercises are their own bundle).
pub fn start() {
    crate::page::start::<HalfCarPage>();
}

/// Starts the half car's page in its exercise mode.
pub fn start_exercise() {
    crate::exercise::start::<HalfCarPage>();
}
