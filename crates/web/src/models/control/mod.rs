//! Semi-active and active suspension, its own page and bundle (the `qcar-control` binary,
//! loaded when the link says `model=control`): the quarter car under a control law beside the
//! passive damper, described for the page framework (`crate::page`): the law and its LQR
//! design, the frequency response with the invariant points, the bump, the ride with what the
//! actuator does, the trade-off of every law.
//!
//! - [`state`]: its state and what the user can do; [`link`]: its link keys, the CLI's flags.
//! - [`results`]: the analysis, the rides, the bump runs and the trade-off, each shared.
//! - [`controls`]: its sliders; [`panels`]: law, frequency response, bump, ride, trade-off.

pub mod controls;
pub mod link;
pub mod panels;
pub mod results;
pub mod state;

use qcar_sim::quarter_car::{CarParam, FrfOutput, QuarterCar, presets};
use yew::prelude::*;

use crate::page::print::value;
use crate::page::{Page, PageState, Pairs, Preset, Shows};
use panels::ControlPanel;
use panels::bump::{ControlBumpChart, ControlBumpView};
use panels::frf::ControlFrfPanel;
use panels::law::LawPanel;
use panels::ride::ControlRidePanel;
use panels::tradeoff::TradeoffPanel;
use results::{Road, analysis, rides};
use state::{ControlAction, ControlState, Design};

/// The control page.
pub struct ControlPage;

/// What a panel reads (what it does not read at the page's default).
#[derive(Debug, Clone, PartialEq)]
pub struct Reads {
    /// The car and its law.
    pub design: Design,
    /// The frequency response's output.
    pub output: FrfOutput,
    /// The bump's chart.
    pub chart: ControlBumpChart,
    /// The road: its class and the bits of its speed (the bump's speed too).
    pub road: Road,
    /// The pinned design.
    pub baseline: Option<Design>,
}

/// The car of a preset as this page has it: its damper one coefficient, the mean (Cc + Cr)/2.
fn one_damper(car: &QuarterCar) -> QuarterCar {
    let c = car.equivalent_damping_n_s_per_m();
    QuarterCar { compression_damping_n_s_per_m: c, rebound_damping_n_s_per_m: c, ..*car }
}

impl Page for ControlPage {
    const MODEL: Option<&'static str> = Some("control");
    const NAME: &'static str = "semi-active and active suspension";
    const HEADING: &'static str = "Quarter-Car Lab: semi-active and active suspension";
    const TAGLINE: &'static str = "A force between body and wheel: skyhook, groundhook, their hybrid and the LQR against the passive damper; the semi-active dampers over a bump.";
    const CLASS: Option<&'static str> = Some("control");
    const RENDER_NAME: &'static str = "control-app";
    const CONTROLS_EXAMPLE: &'static str = "e.g. control, c-sky, speed";
    const BASELINE_NOTE: &'static str = "Baseline pinned: the pinned design (its car and law) drawn dashed in place of the passive car on the frequency response and over the bump, a column of its own in the bump and ride tables, and a dot on the trade-off.";
    const EXERCISE_LINK: &'static [(&'static str, &'static str)] =
        <qcar_sim::control::exercise::Controlled as qcar_sim::exercise::Subject>::LINK;

    type Panel = ControlPanel;
    type State = ControlState;
    type Action = ControlAction;
    type Pinned = Design;
    type Inputs = Reads;

    fn apply(state: &mut ControlState, action: ControlAction) -> Result<(), String> {
        state::apply(state, action)
    }

    fn pin(state: &ControlState) -> Design {
        state.design()
    }

    fn presets() -> Vec<Preset> {
        presets().into_iter().map(|p| Preset { key: p.key, name: p.name, source: p.source }).collect()
    }

    fn preset_of(state: &ControlState) -> Option<&'static str> {
        presets().into_iter().find(|p| one_damper(&p.input.car) == state.car).map(|p| p.key)
    }

    fn apply_preset(state: &mut ControlState, key: &str) -> Result<(), String> {
        let p = presets().into_iter().find(|p| p.key == key);
        let p = p.ok_or_else(|| format!("preset: '{}' is not a preset", qcar_sim::params::shortened(key)))?;
        state.car = one_damper(&p.input.car);
        Ok(())
    }

    fn write_link(state: &ControlState, out: &mut Pairs) {
        link::write(state, out);
    }

    fn read_link(pairs: &[(String, String)], notices: &mut Vec<String>) -> ControlState {
        link::read(pairs, notices)
    }

    fn write_pinned(d: &Design, out: &mut Pairs) {
        link::write_pinned(d, out);
    }

    fn read_pinned(pairs: &[(String, String)], notices: &mut Vec<String>) -> Option<Design> {
        link::read_pinned(pairs, notices)
    }

    fn controls(page: &PageState<Self>, act: &Callback<ControlAction>, shows: &Shows<Self>) -> Html {
        controls::controls(page, act, shows)
    }

    fn summary(page: &PageState<Self>) -> Vec<String> {
        let s = &page.model;
        let car: Vec<String> = [CarParam::SprungMass, CarParam::UnsprungMass, CarParam::SpringRate, CarParam::TireRate]
            .into_iter()
            .chain([CarParam::TireDamping])
            .map(|p| value(p.spec(), s.car.get(p)))
            .collect();
        let coefficients: Vec<String> =
            s.control.active_params().into_iter().map(|(p, v)| value(p.spec(), v)).collect();
        let speed = qcar_sim::BumpParam::Speed.spec();
        vec![
            format!(
                "Car: {}, passive damper Cs = {} N·s/m (both ways).",
                car.join(", "),
                qcar_plot::ticks::format_number(s.car.compression_damping_n_s_per_m)
            ),
            format!(
                "Control: {}, {}{}{}.",
                s.control.law.label(),
                s.control.law.formula(),
                if coefficients.is_empty() { "" } else { "; " },
                coefficients.join(", ")
            ),
            format!(
                "Road: ISO 8608 class {}, {}; the bump test's bump the default 70 mm half-sine, 1.95 m long.",
                s.class.key(),
                value(speed, s.speed_m_per_s)
            ),
        ]
    }

    fn reads(panel: ControlPanel, page: &PageState<Self>) -> Reads {
        let (s, d) = (&page.model, ControlState::default());
        let all = Reads {
            design: s.design(),
            output: s.output,
            chart: s.bump_chart,
            road: (s.class, s.speed_m_per_s.to_bits()),
            baseline: page.baseline,
        };
        let road = (d.class, d.speed_m_per_s.to_bits());
        match panel {
            ControlPanel::Law => Reads { output: d.output, chart: d.bump_chart, road, baseline: None, ..all },
            ControlPanel::Frf => Reads { chart: d.bump_chart, road, ..all },
            // The bump runs at the road's speed (its class unread).
            ControlPanel::Bump => Reads { output: d.output, road: (d.class, all.road.1), ..all },
            ControlPanel::Ride | ControlPanel::Tradeoff => Reads { output: d.output, chart: d.bump_chart, ..all },
        }
    }

    fn view(panel: ControlPanel, r: &Reads, act: &Callback<ControlAction>) -> Html {
        let (design, baseline) = (r.design, r.baseline);
        match panel {
            ControlPanel::Law => html! {
                <LawPanel {design} analysis={analysis(&design)}
                    on_ct_zero={act.reform(|()| ControlAction::SetCar(CarParam::TireDamping, Ok(0.0)))} />
            },
            ControlPanel::Frf => html! {
                <ControlFrfPanel {design} analysis={analysis(&design)} output={r.output}
                    on_output={act.reform(ControlAction::SetOutput)} baseline={baseline.map(|b| (b, analysis(&b)))} />
            },
            ControlPanel::Bump => html! {
                <ControlBumpView {design} speed={r.road.1} chart={r.chart} on_chart={act.reform(ControlAction::SetBumpChart)} {baseline} />
            },
            ControlPanel::Ride => html! {
                <ControlRidePanel {design} road={r.road} rides={rides(&design, r.road)}
                    baseline={baseline.map(|b| (b, rides(&b, r.road)))} />
            },
            ControlPanel::Tradeoff => html! { <TradeoffPanel {design} road={r.road} {baseline} /> },
        }
    }

    fn top(panel: ControlPanel) -> bool {
        matches!(panel, ControlPanel::Law | ControlPanel::Frf)
    }

    fn height_px(panel: ControlPanel) -> u32 {
        match panel {
            ControlPanel::Law => 1150,
            ControlPanel::Frf => 900,
            ControlPanel::Bump => 1300,
            ControlPanel::Ride => 1100,
            ControlPanel::Tradeoff => 900,
        }
    }
}

impl crate::exercise::ExercisePage for ControlPage {
    type S = qcar_sim::control::exercise::Controlled;
    const RUNS: crate::worker::client::RunsWorker = RUNS;

    fn case(s: &ControlState) -> qcar_sim::control::exercise::Case {
        qcar_sim::control::exercise::Case {
            car: s.car,
            control: s.control,
            class: s.class,
            speed_m_per_s: s.speed_m_per_s,
        }
    }

    fn with_case(s: &ControlState, c: &qcar_sim::control::exercise::Case) -> ControlState {
        ControlState { car: c.car, control: c.control, class: c.class, speed_m_per_s: c.speed_m_per_s, ..s.clone() }
    }
}

/// The control page's runs worker (`qcar-control-runs`, its own bundle): the bump runs with
/// the law and without, off the page.
pub const RUNS: crate::worker::client::RunsWorker = crate::worker::client::RunsWorker {
    url: "./qcar-control-runs_loader.js",
    #[cfg(feature = "inline-jobs")]
    serve: RUNS_SERVE,
};

/// What the runs worker serves.
pub const RUNS_SERVE: crate::worker::protocol::Serve = serve_runs;

/// `law-bump` ([`results::law_bump_runs`]), `wk-front` ([`results::wk_front_points`]), the
/// exercises' answers
/// ([`crate::exercise::served`]) and every model's runs of the quarter car.
fn serve_runs(what: &str, input: &[u8], progress: &mut dyn FnMut(f64)) -> Result<Vec<u8>, String> {
    if let Some(answered) = crate::exercise::served::serve::<ControlPage>(what, input) {
        return answered;
    }
    match what {
        "law-bump" => {
            crate::page::runs::encode_with(input, |asked: results::LawBumpInput| Ok(results::law_bump_runs(&asked)))
        }
        "wk-front" => crate::page::runs::encode_with(input, |asked| results::wk_front_points(&asked)),
        other => crate::page::runs::serve_model::<qcar_sim::quarter_car::QuarterCar>(other, input, progress),
    }
}

/// Starts the control page (its exercises are their own bundle).
pub fn start() {
    crate::page::start::<ControlPage>();
}

/// Starts the control page in its exercise mode.
pub fn start_exercise() {
    crate::exercise::start::<ControlPage>();
}
