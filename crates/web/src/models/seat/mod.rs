//! The seat car's page: its own bundle (the `qcar-seat` binary, loaded when the link says
//! `model=seat`), the simulation's seat car (`qcar_sim::seat`) described for the page framework
//! (`crate::page`): the quarter car with a seat and its occupant on the body.
//!
//! - [`state`]: its state and what the user can do (values checked against the table rows).
//! - [`link`]: its link keys, the CLI's flag names.
//! - [`controls`]: its sliders; [`summary`]: its printed values; [`data`]: its downloads, made
//!   by the worker from the page's link.
//! - [`panels`]: the modes, the transmissibilities with ISO 5982's, the bump with the seat and
//!   the occupant moving, the SEAT card, the seat's design map.

pub mod controls;
pub mod data;
pub mod link;
pub mod panels;
pub mod state;
pub mod summary;

use std::rc::Rc;

use qcar_sim::iso8608::RoadClass;
use qcar_sim::seat::random::SeatSpectralRms;
use qcar_sim::seat::{SeatBumpInput, SeatCar, SeatModes, seat_modes, spectral_rms};
use qcar_sim::{Model, model};
use yew::prelude::*;

use crate::page::cache::Recent;
use crate::page::{Page, PageState, Pairs, Preset, Shows};
use panels::SeatPanel;
use panels::bump::SeatBumpPanel;
use panels::design::SeatDesignPanel;
use panels::frf::SeatFrfPanel;
use panels::modes::SeatModesPanel;
use panels::random::SeatRandomPanel;
use state::{SeatAction, SeatState};

/// The seat car's page.
pub struct SeatPage;

/// What a panel reads: the state with what it does not read at its default, and the pinned car.
#[derive(Debug, Clone, PartialEq)]
pub struct Reads {
    /// The state.
    pub s: SeatState,
    /// The pinned car (drawn dashed beside the current one: the same road and speed).
    pub baseline: Option<SeatCar>,
}

thread_local! {
    /// The modes of the last cars (the modes and the frequency-response panels read them).
    static MODES: Recent<SeatCar, SeatModes, 3> = const { Recent::new() };
    /// The random road's RMS values of the last cars (the current and the pinned).
    static RMS: Recent<(SeatCar, u64, RoadClass), SeatSpectralRms, 3> = const { Recent::new() };
}

fn modes_of(car: &SeatCar) -> Rc<SeatModes> {
    MODES.with(|m| m.get(car, seat_modes))
}

fn rms_of(car: SeatCar, s: &SeatState) -> Rc<SeatSpectralRms> {
    let key = (car, s.input.speed_m_per_s.to_bits(), s.class);
    RMS.with(|r| r.get(&key, |(car, v, class)| spectral_rms(car, *class, f64::from_bits(*v))))
}

impl Page for SeatPage {
    const MODEL: Option<&'static str> = Some("seat");
    const NAME: &'static str = "the seat";
    const HEADING: &'static str = "Quarter-Car Lab: the driver's seat";
    const TAGLINE: &'static str =
        "The quarter car with a seat on its own suspension and an occupant on it: what the seat does to comfort.";
    const CLASS: Option<&'static str> = Some("seat");
    const RENDER_NAME: &'static str = "seat-app";
    const CONTROLS_EXAMPLE: &'static str = "e.g. seat-ks, seat-cs, speed";
    const BASELINE_NOTE: &'static str = "Baseline pinned: the pinned car drawn dashed on the transmissibility and over the bump (the same road and speed), a second column in the modes, bump and random-road tables, a dot on the design map.";
    const EXERCISE_LINK: &'static [(&'static str, &'static str)] = <SeatCar as qcar_sim::exercise::Subject>::LINK;

    type Panel = SeatPanel;
    type State = SeatState;
    type Action = SeatAction;
    type Pinned = SeatCar;
    type Inputs = Reads;

    fn apply(state: &mut SeatState, action: SeatAction) -> Result<(), String> {
        state::apply(state, action)
    }

    fn pin(state: &SeatState) -> SeatCar {
        state.input.car
    }

    fn presets() -> Vec<Preset> {
        SeatCar::presets().into_iter().map(|p| Preset { key: p.key, name: p.name, source: p.source }).collect()
    }

    fn preset_of(state: &SeatState) -> Option<&'static str> {
        SeatCar::presets().into_iter().find(|p| p.input.car == state.input.car).map(|p| p.key)
    }

    fn apply_preset(state: &mut SeatState, key: &str) -> Result<(), String> {
        let p = model::preset::<SeatCar>(key)
            .ok_or_else(|| format!("preset: no seat car '{}'", qcar_sim::params::shortened(key)))?;
        state.input.car = p.input.car;
        Ok(())
    }

    fn write_link(state: &SeatState, out: &mut Pairs) {
        link::write(state, out);
    }

    fn read_link(pairs: &[(String, String)], notices: &mut Vec<String>) -> SeatState {
        link::read(pairs, notices)
    }

    fn write_pinned(car: &SeatCar, out: &mut Pairs) {
        link::write_pinned(car, out);
    }

    fn read_pinned(pairs: &[(String, String)], notices: &mut Vec<String>) -> Option<SeatCar> {
        link::read_pinned(pairs, notices)
    }

    fn controls(page: &PageState<Self>, act: &Callback<SeatAction>, shows: &Shows<Self>) -> Html {
        controls::controls(page, act, shows)
    }

    fn summary(page: &PageState<Self>) -> Vec<String> {
        summary::summary(page)
    }

    fn reads(panel: SeatPanel, page: &PageState<Self>) -> Reads {
        let (s, d) = (&page.model, SeatState::default());
        let car_only = SeatBumpInput { car: s.input.car, ..d.input };
        let car_and_speed = SeatBumpInput { speed_m_per_s: s.input.speed_m_per_s, ..car_only };
        let s = match panel {
            SeatPanel::Modes => SeatState { input: car_only, ..d },
            SeatPanel::Frf => SeatState { input: car_and_speed, frf: s.frf, ..d },
            SeatPanel::Bump => SeatState { input: s.input, chart: s.chart, ..d },
            SeatPanel::Random | SeatPanel::Design => SeatState { input: car_and_speed, class: s.class, ..d },
        };
        Reads { s, baseline: page.baseline }
    }

    fn view(panel: SeatPanel, r: &Reads, act: &Callback<SeatAction>) -> Html {
        let (s, baseline) = (&r.s, r.baseline);
        let (car, v) = (s.input.car, s.input.speed_m_per_s);
        match panel {
            SeatPanel::Modes => {
                html! { <SeatModesPanel {car} modes={modes_of(&car)} baseline={baseline.map(|b| modes_of(&b))} /> }
            }
            SeatPanel::Frf => html! {
                <SeatFrfPanel {car} modes={modes_of(&car)} view={s.frf} on_view={act.reform(SeatAction::SetFrf)}
                    speed_m_per_s={v} {baseline} />
            },
            SeatPanel::Bump => html! {
                <SeatBumpPanel input={s.input} chart={s.chart} on_chart={act.reform(SeatAction::SetChart)} {baseline} />
            },
            SeatPanel::Random => html! {
                <SeatRandomPanel {car} rms={rms_of(car, s)} baseline={baseline.map(|b| rms_of(b, s))}
                    on_class={act.reform(SeatAction::SetClass)} />
            },
            SeatPanel::Design => html! { <SeatDesignPanel {car} class={s.class} speed_m_per_s={v} {baseline} /> },
        }
    }

    fn height_px(panel: SeatPanel) -> u32 {
        match panel {
            SeatPanel::Modes => 700,
            SeatPanel::Frf => 900,
            SeatPanel::Bump => 1700,
            SeatPanel::Random => 900,
            SeatPanel::Design => 900,
        }
    }
}

impl crate::exercise::ExercisePage for SeatPage {
    type S = SeatCar;
    const RUNS: crate::worker::client::RunsWorker = RUNS;

    fn case(s: &SeatState) -> qcar_sim::seat::exercise::Case {
        qcar_sim::seat::exercise::Case { input: s.input, class: s.class }
    }

    fn with_case(s: &SeatState, c: &qcar_sim::seat::exercise::Case) -> SeatState {
        SeatState { input: c.input, class: c.class, ..s.clone() }
    }
}

/// The model's runs worker (`qcar-seat-runs`, its own bundle): the bump runs, off the page.
pub const RUNS: crate::worker::client::RunsWorker = crate::worker::client::RunsWorker {
    url: "./qcar-seat-runs_loader.js",
    #[cfg(feature = "inline-jobs")]
    serve: RUNS_SERVE,
};

/// What the runs worker serves.
pub const RUNS_SERVE: crate::worker::protocol::Serve = serve_runs;

/// The exercises' answers ([`crate::exercise::served`]) and every model's runs of the seat car.
fn serve_runs(what: &str, input: &[u8], progress: &mut dyn FnMut(f64)) -> Result<Vec<u8>, String> {
    crate::exercise::served::serve::<SeatPage>(what, input)
        .unwrap_or_else(|| crate::page::runs::serve_model::<SeatCar>(what, input, progress))
}

/// Starts the seat car's page (its exercises are their own bundle).
pub fn start() {
    crate::page::start::<SeatPage>();
}

/// Starts the seat car's page in its exercise mode.
pub fn start_exercise() {
    crate::exercise::start::<SeatPage>();
}
