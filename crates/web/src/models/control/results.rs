//! What the control page computes, each once for the inputs that change it and shared by the
//! panels that show it (`page::cache::Recent`): the law's linear analysis on the car (the
//! passive and the controlled frequency responses, the LQR's design, the invariant points and
//! what the car reaches there, the closed loop's poles), the rides on a random road, the bump
//! test with the law and without it (every law, the semi-active dampers too) and the trade-off
//! fronts.

use std::rc::Rc;

use qcar_sim::control::linear::{
    ControlRide, InvariantPoints, InvariantValues, invariant_points, invariant_values, ride,
};
use qcar_sim::control::lqr::{LqrDesign, design};
use qcar_sim::control::stability::{ClosedLoop, closed_loop};
use qcar_sim::control::time::{FORCE_LIMIT, LawRun, simulate_law};
use qcar_sim::control::tradeoff::{Front, TRADEOFF_POINTS, TradeoffPoint, fronts, point};
use qcar_sim::control::{Control, Law};
use qcar_sim::frf::Frf;
use qcar_sim::iso8608::RoadClass;
use qcar_sim::quarter_car::{BumpInput, BumpResponse, LinearModel, QuarterCar, analyse, simulate};
use qcar_sim::{SolverSettings, Traces};

use super::state::Design;
use crate::page::cache::Recent;

/// The law's linear analysis on one car.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// The passive car's frequency response (its damper alone).
    pub passive: Frf,
    /// The controlled car's, or why the law has none (a semi-active damper).
    pub controlled: Result<Frf, String>,
    /// The LQR's design (its law only).
    pub lqr: Option<Result<LqrDesign, String>>,
    /// Where no force between the masses moves the response (exact for Ct = 0).
    pub invariant: InvariantPoints,
    /// What the law reaches at the invariant points' frequencies (none for a semi-active law).
    pub invariant_law: Option<InvariantValues>,
    /// What the passive car reaches there.
    pub invariant_passive: Option<InvariantValues>,
    /// The closed loop's poles (none for a semi-active law).
    pub closed_loop: Option<ClosedLoop>,
    /// The passive car's undamped modes, Hz (marked on the chart).
    pub modes_hz: Vec<(&'static str, f64)>,
}

/// Both cars' rides on a random road.
#[derive(Debug, Clone, PartialEq)]
pub struct Rides {
    /// The passive car's (a spring and a damper: always stable).
    pub passive: Result<ControlRide, String>,
    /// The law's, or why it has none (a semi-active damper switches; an unstable loop has no
    /// steady response).
    pub law: Result<ControlRide, String>,
}

/// The bump test with the law and without it.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlBump {
    /// The passive car's run (its damper Cs both ways) and its channels.
    pub passive: Result<(BumpResponse, Traces), String>,
    /// The law's run (for a semi-active law, its damper in place of the car's) and its channels,
    /// the actuator's two among them.
    pub law: Result<(LawRun<QuarterCar>, Traces), String>,
}

/// The trade-off chart's data: every law's front, the passive car, the chosen law and the
/// pinned design.
#[derive(Debug, Clone, PartialEq)]
pub struct Tradeoff {
    /// Each law's front.
    pub fronts: Vec<Front>,
    /// The passive car on the sliders.
    pub passive: TradeoffPoint,
    /// The chosen law with its coefficients (not for the passive or a semi-active law).
    pub chosen: Option<(Law, TradeoffPoint)>,
    /// The pinned design, where it has a point.
    pub pinned: Option<(Law, TradeoffPoint)>,
}

/// The road of a ride: its class and the bits of its speed.
pub type Road = (RoadClass, u64);

thread_local! {
    static ANALYSES: Recent<(QuarterCar, Control), Analysis, 3> = const { Recent::new() };
    static RIDES: Recent<(QuarterCar, Control, Road), Rides, 3> = const { Recent::new() };
}

/// The analysis of `d` (shared by the law, frequency response and ride panels).
pub fn analysis(d: &Design) -> Rc<Analysis> {
    ANALYSES.with(|c| c.get(&(d.car, d.control), |(car, control)| analysis_of(car, control)))
}

fn analysis_of(car: &QuarterCar, control: &Control) -> Analysis {
    let lin = LinearModel::from_car(car);
    let grid = qcar_plot::frf::chart_grid();
    let lqr = (control.law == Law::Lqr).then(|| design(&lin, control).map_err(|e| e.to_string()));
    let closed_loop = closed_loop(&lin, control).ok();
    // An unstable loop has no steady response: no frequency response to draw.
    let controlled = match &closed_loop {
        Some(cl) if !cl.stable => Err(format!(
            "The closed loop is unstable (a pole at Re s = +{} 1/s): there is no steady response, so no frequency \
             response; the passive car's is shown.",
            qcar_plot::ticks::format_sig(cl.max_real_per_s, 3)
        )),
        _ => qcar_sim::control::export::controlled_frf(&lin, control, &grid).map_err(|e| e.to_string()),
    };
    Analysis {
        passive: lin.frequency_response(&grid),
        controlled,
        lqr,
        invariant: invariant_points(&lin),
        invariant_law: invariant_values(&lin, control).ok(),
        invariant_passive: invariant_values(&lin, &Control::passive()).ok(),
        closed_loop,
        modes_hz: analyse(&lin).undamped.iter().map(|m| (m.mode.label(), m.freq_hz)).collect(),
    }
}

/// Both rides of `d` on the road `(class, speed bits)`.
pub fn rides(d: &Design, road: Road) -> Rc<Rides> {
    RIDES.with(|c| {
        c.get(&(d.car, d.control, road), |(car, control, (class, v))| {
            let lin = LinearModel::from_car(car);
            let v = f64::from_bits(*v);
            Rides {
                passive: ride(&lin, &Control::passive(), *class, v).map_err(|e| e.to_string()),
                law: ride(&lin, control, *class, v).map_err(|e| e.to_string()),
            }
        })
    })
}

/// The runs of [`ControlBump`] as the control page's runs worker sends them: the passive car's
/// response, the law's run.
pub type LawBumpRuns = (Result<BumpResponse, String>, Result<LawRun<QuarterCar>, String>);

/// What the bump panel asks the worker: the car, its law, the bits of the speed.
pub type LawBumpInput = (QuarterCar, Control, u64);

/// The default bump test of the car at the speed whose bits are `v`.
fn bump_input(car: &QuarterCar, v: u64) -> BumpInput {
    BumpInput { car: *car, speed_m_per_s: f64::from_bits(v), ..BumpInput::default() }
}

/// The default bump at the speed whose bits are `v`, the car with its law and without (on the
/// control page's runs worker: `super::RUNS_SERVE`).
pub fn law_bump_runs((car, control, v): &LawBumpInput) -> LawBumpRuns {
    let input = bump_input(car, *v);
    let settings = SolverSettings::default();
    let passive = simulate(&input).map_err(|e| e.to_string());
    let law = simulate_law(&input, control, FORCE_LIMIT.default, &settings).map_err(|e| e.to_string());
    (passive, law)
}

impl ControlBump {
    /// Both runs of `asked` with their channels.
    pub fn of(asked: &LawBumpInput, (passive, law): LawBumpRuns) -> Self {
        let input = bump_input(&asked.0, asked.2);
        ControlBump {
            passive: passive.map(|r| {
                let t = r.traces(&input);
                (r, t)
            }),
            law: law.map(|l| {
                let t = l.traces();
                (l, t)
            }),
        }
    }
}

/// What the Wk-weighted LQR's front is of: the car, its law's weights, the road.
pub type WkFrontInput = (QuarterCar, Control, Road);

/// The Wk-weighted LQR's front for `asked` (twelve states a design: the runs worker's job,
/// `wk-front`), its designs or why it has none (r = 0).
pub fn wk_front_points(&(car, control, (class, v)): &WkFrontInput) -> Result<Vec<TradeoffPoint>, String> {
    let lin = LinearModel::from_car(&car);
    qcar_sim::control::lqr_wk::front(&lin, &control, class, f64::from_bits(v), TRADEOFF_POINTS)
        .map(|f| f.points)
        .map_err(|e| e.to_string())
}

/// The trade-off of `d` on the road (each front 15 designs), the pinned design marked.
pub fn tradeoff(d: &Design, (class, v): Road, pinned: Option<Design>) -> Result<Rc<Tradeoff>, String> {
    let v = f64::from_bits(v);
    let lin = LinearModel::from_car(&d.car);
    let at = |lin: &LinearModel, c: &Control| point(lin, c, class, v, 0.0).map_err(|e| e.to_string());
    let passive = at(&lin, &Control::passive())?;
    // A semi-active law has no linear point: its fronts are the ideal laws'.
    let linear = |c: &Control| c.is_active() && !c.law.is_semi_active();
    let chosen = if linear(&d.control) { at(&lin, &d.control).ok().map(|p| (d.control.law, p)) } else { None };
    let pinned = pinned.and_then(|b| {
        let lin = LinearModel::from_car(&b.car);
        at(&lin, &b.control).ok().map(|p| (b.control.law, p))
    });
    Ok(Rc::new(Tradeoff { fronts: fronts(&lin, &d.control, class, v, TRADEOFF_POINTS), passive, chosen, pinned }))
}
