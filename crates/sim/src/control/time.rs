//! The laws in the nonlinear runs, on any model: the bump test with an actuator at each corner
//! ([`crate::corner::actuator`], designed for the corner's quarter car) — a control force u
//! between the body point and the wheel beside the corner's own damper (its
//! compression and rebound coefficients, its two-stage law and stops, the tire that can leave
//! the road), limited to ±F_max (an actuator's saturation, [`FORCE_LIMIT`]), and what the
//! actuator does: its work on the suspension ∫u·v dt, its peak power and force.
//!
//! The energy balance with an actuator: road work + actuator work = stored change + what the
//! damper and the tire damping dissipate (while the tire stays in contact).

use serde::{Deserialize, Serialize};

use crate::error::SimError;
use crate::model::{BumpTest, Model, Response};
use crate::params::ParamSpec;
use crate::quarter_car::{Actuator, ControlForce, QuarterCar, SemiActiveDamper};
use crate::solve::SolverSettings;
use crate::system::channels::Traces;

/// The actuator's force limit F_max (`--force-limit`).
pub static FORCE_LIMIT: ParamSpec = ParamSpec {
    key: "force-limit",
    field: "force_limit_n",
    label: "Actuator force limit",
    symbol: "F_max",
    unit: "N",
    min: 1.0,
    max: 100_000.0,
    default: 100_000.0,
    step: 10.0,
    help: "The largest |u| the actuator gives (its saturation) in the time domain; the default, 100 kN, is no limit in practice.",
};

/// What an actuator did over a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ActuatorMetrics {
    /// ∫u·v dt, J: the work the actuator puts into the suspension (negative: it absorbed).
    pub work_j: f64,
    /// max |u·v|, W.
    pub peak_power_w: f64,
    /// max |u|, N.
    pub peak_force_n: f64,
    /// The force limit applied, N (`None` for a semi-active damper, bounded by its c range).
    pub force_limit_n: Option<f64>,
}

/// A controlled bump run of model `M`: the response and what each corner's actuator did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub struct ControlledBump<M: Model> {
    /// The response, as for the passive car (its channels include the control's).
    pub response: Response<M>,
    /// Each corner's actuator's metrics (`None`: no actuator there).
    pub actuators: Vec<Option<ActuatorMetrics>>,
}

impl<M: Model> ControlledBump<M> {
    /// The first corner's actuator's metrics (the quarter car's one), zero without one.
    pub fn actuator(&self) -> ActuatorMetrics {
        self.actuators.iter().flatten().next().copied().unwrap_or(ActuatorMetrics {
            work_j: 0.0,
            peak_power_w: 0.0,
            peak_force_n: 0.0,
            force_limit_n: None,
        })
    }

    /// Road work and the actuators' work less stored change less dissipation, J: 0 up to the
    /// integration error while the tires stay in contact.
    pub fn energy_residual_j(&self) -> f64 {
        self.response.energy.residual_j() + self.actuators.iter().flatten().map(|a| a.work_j).sum::<f64>()
    }
}

/// The bump test of the quarter car `input` with the control force `force`, limited to
/// ±`limit_n`.
pub fn simulate_bump(
    input: &BumpTest<QuarterCar>,
    force: &ControlForce,
    limit_n: f64,
    settings: &SolverSettings,
) -> Result<ControlledBump<QuarterCar>, SimError> {
    input.validate()?;
    FORCE_LIMIT.check(limit_n)?;
    run(input, &[Some(Actuator::Force { force: *force, limit_n })], settings)
}

/// The bump test of the quarter car `input` with a semi-active damper in place of the car's own
/// (its Cc, Cr and two-stage law are not used; the stops and the tire are the car's).
pub fn simulate_bump_semi_active(
    input: &BumpTest<QuarterCar>,
    damper: &SemiActiveDamper,
    settings: &SolverSettings,
) -> Result<ControlledBump<QuarterCar>, SimError> {
    input.validate()?;
    run(input, &[Some(Actuator::SemiActive(*damper))], settings)
}

/// A law's bump run as the page and the CLI show it: the run, the actuator that acted at each
/// corner and the input it ran on (a corner whose damper a semi-active damper replaced without
/// its damper).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub struct LawRun<M: Model> {
    /// The run.
    pub run: ControlledBump<M>,
    /// Each corner's actuator.
    pub actuators: Vec<Option<Actuator>>,
    /// The input the model ran.
    pub input: BumpTest<M>,
}

impl<M: Model> LawRun<M> {
    /// Every channel of the run, the actuators' among them.
    pub fn traces(&self) -> Traces {
        Traces::all(&self.input.system(&self.actuators), &self.run.response.record)
    }

    /// The first corner's actuator (the quarter car's one).
    pub fn actuator(&self) -> Option<Actuator> {
        self.actuators.iter().flatten().next().copied()
    }
}

/// What acts between the masses of `car` under `control`: a linear law's force (the LQR's
/// designed here) limited to ±`limit_n`, or a semi-active damper.
pub fn actuator(car: &QuarterCar, control: &super::Control, limit_n: f64) -> Result<Actuator, SimError> {
    control.validate()?;
    Ok(match control.semi_active() {
        Some(d) => Actuator::SemiActive(d),
        None => {
            FORCE_LIMIT.check(limit_n)?;
            let force = super::linear::force(&crate::quarter_car::LinearModel::from_car(car), control)?;
            Actuator::Force { force, limit_n }
        }
    })
}

/// The law `control` at each corner of `car`, each designed for that corner's quarter car
/// ([`Model::corners`]: its corner under the body mass it carries).
pub fn actuators<M: Model>(car: &M, control: &super::Control, limit_n: f64) -> Result<Vec<Option<Actuator>>, SimError> {
    car.corners().iter().map(|(m, c)| actuator(&QuarterCar::of_corner(*m, c), control, limit_n).map(Some)).collect()
}

/// The bump test of `input` under `control` at every corner: a linear law's force beside the
/// corner's damper (limited to ±`limit_n`), or a semi-active damper in its place.
pub fn simulate_law<M: Model>(
    input: &BumpTest<M>,
    control: &super::Control,
    limit_n: f64,
    settings: &SolverSettings,
) -> Result<LawRun<M>, SimError> {
    input.validate()?;
    if !M::ACTUATED && control.is_active() {
        return Err(SimError::Setting {
            setting: "control",
            value: control.law.key().to_string(),
            reason: format!("the {} model carries no control law (passive only)", M::KEY),
        });
    }
    let actuators = actuators(&input.car, control, limit_n)?;
    let mut shown = *input;
    for (k, a) in actuators.iter().enumerate() {
        if a.is_some_and(|a| a.replaces_damper()) {
            shown.car = shown.car.without_damper(k);
        }
    }
    Ok(LawRun { run: run(input, &actuators, settings)?, actuators, input: shown })
}

/// The input with the car's damper taken out ([`QuarterCar::without_damper`]).
pub fn without_damper(input: &BumpTest<QuarterCar>) -> BumpTest<QuarterCar> {
    BumpTest { car: input.car.without_damper(), ..*input }
}

fn run<M: Model>(
    input: &BumpTest<M>,
    actuators: &[Option<Actuator>],
    settings: &SolverSettings,
) -> Result<ControlledBump<M>, SimError> {
    let sys = input.system(actuators);
    let y0 = M::start_state(&sys, input.start);
    let out = crate::solve::run(&sys, input.duration_s, settings, y0, &mut |_| {})?;
    let metrics = (0..actuators.len())
        .map(|k| {
            let a = actuators[k]?;
            let t = M::actuator_tracks(&sys, k)?;
            Some(ActuatorMetrics {
                work_j: out.tracks.integral(t.start),
                peak_power_w: out.tracks.max(t.start + 1).value,
                peak_force_n: out.tracks.max(t.start + 2).value,
                force_limit_n: match a {
                    Actuator::Force { limit_n, .. } => Some(limit_n),
                    Actuator::SemiActive(_) => None,
                },
            })
        })
        .collect();
    Ok(ControlledBump { response: Response::of_run(&sys, input.duration_s, y0, out), actuators: metrics })
}

/// The random-road time-domain run ([`crate::random_road::time_domain_run`]) with `actuator`
/// ([`actuator`]): a control force beside the car's damper, or a semi-active damper in its place
/// (the linear expectation beside it is then the passive car's).
pub fn random_road_run(
    car: &QuarterCar,
    actuator: &Actuator,
    (class, seed, speed_m_per_s, duration_s): (crate::iso8608::RoadClass, u64, f64, f64),
    progress: &mut dyn FnMut(f64),
) -> Result<crate::random_road::TimeDomainRun, SimError> {
    if let Actuator::Force { limit_n, .. } = actuator {
        FORCE_LIMIT.check(*limit_n)?;
    }
    crate::random_road::time_domain_run_with(car, Some(*actuator), class, seed, speed_m_per_s, duration_s, progress)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{Control, ControlParam, Law, linear};
    use crate::quarter_car::{BumpInput, LinearModel, QuarterCar};

    fn input() -> BumpInput {
        BumpInput::default()
    }

    #[test]
    fn passive_is_the_uncontrolled_run() {
        let i = input();
        let c =
            simulate_bump(&i, &ControlForce::default(), FORCE_LIMIT.default, &SolverSettings::default()).expect("runs");
        let p = crate::quarter_car::simulate(&i).expect("runs");
        assert_eq!(c.response.metrics, p.metrics);
        assert_eq!(c.actuator().work_j, 0.0);
    }

    #[test]
    fn the_energy_balance_closes_with_the_actuator_work() {
        // A bump small enough for the tire to stay on the road: the balance holds to the
        // integration error (rtol 1e-8: 1e-6 of the road's work).
        let mut i = input();
        i.road.height_m = 0.02;
        let lin = LinearModel::from_car(&i.car);
        for law in [Law::SkyhookIdeal, Law::GroundhookIdeal, Law::HybridIdeal, Law::Lqr] {
            let f = linear::force(&lin, &Control::with_law(law)).expect("a law");
            let r = simulate_bump(&i, &f, FORCE_LIMIT.default, &SolverSettings::default()).expect("runs");
            assert_eq!(r.response.metrics.n_liftoffs, 0, "{law:?}");
            let scale = r.response.energy.road_work_j.abs().max(r.actuator().work_j.abs());
            assert!(r.energy_residual_j().abs() < 1e-6 * scale, "{law:?}: {} of {scale}", r.energy_residual_j());
            assert!(r.actuator().peak_force_n > 0.0 && r.actuator().work_j != 0.0, "{law:?}");
        }
    }

    #[test]
    fn the_clipped_skyhook_against_the_ideal_force_it_tracks_like_for_like() {
        // A lecturer's point: the ideal skyhook keeps the car's damper (Cs + c_sky·żs), the
        // clipped one replaces it, so "its clipped version does less" was not like for like
        // (report car, class C, 36 km/h, seed 1: clipped Wk 0.595 against 0.604). Like for like
        // the ideal law asks the force −c_sky·żs alone (the car without its damper), which the
        // clipped damper gives wherever a damper can: it does less for comfort (0.595 against
        // 0.550 m/s²), and its floor c_min, which damps the wheel, holds the road better
        // (748 against 1068 N). The figures as docs/model.md prints them, to their digits.
        let car = QuarterCar::report_car();
        let road = (crate::iso8608::RoadClass::C, 1, 10.0, 25.0);
        let run = |car: &QuarterCar, law: Law| {
            let a = actuator(car, &Control::with_law(law), FORCE_LIMIT.default).expect("a law");
            random_road_run(car, &a, road, &mut |_| {}).expect("runs").rms
        };
        let aw = |r: &crate::random_road::TimeDomainRms| r.shocks.weighted_rms_m_s2;
        let clipped = run(&car, Law::Skyhook);
        let beside_the_damper = run(&car, Law::SkyhookIdeal);
        let alone = run(
            &QuarterCar { compression_damping_n_s_per_m: 0.0, rebound_damping_n_s_per_m: 0.0, ..car },
            Law::SkyhookIdeal,
        );
        let near = |x: f64, printed: f64, unit: f64| (x - printed).abs() <= 0.5 * unit;
        assert!(near(aw(&clipped), 0.595, 1e-3) && near(aw(&beside_the_damper), 0.604, 1e-3));
        assert!(near(aw(&alone), 0.550, 1e-3), "{}", aw(&alone));
        assert!(aw(&clipped) > aw(&alone), "like for like, the clipped damper does less for comfort");
        assert!(near(clipped.dynamic_tire_load_n, 748.0, 1.0) && near(alone.dynamic_tire_load_n, 1068.0, 1.0));
    }

    #[test]
    fn on_a_gentle_random_road_the_controlled_run_is_the_controlled_linear_car() {
        // A symmetric damper and a smooth class-A road: the tire stays on, the model is linear,
        // and the measured RMS is the controlled car's linear expectation on the same road
        // within the cross terms of a sum of cosines over a 45 s record, ≲ 5 % (the bound and
        // its reason as for the passive car, random_road's time-domain test).
        let car = QuarterCar {
            compression_damping_n_s_per_m: 1000.0,
            rebound_damping_n_s_per_m: 1000.0,
            ..QuarterCar::report_car()
        };
        let lin = LinearModel::from_car(&car);
        for law in [Law::SkyhookIdeal, Law::Lqr] {
            let f = linear::force(&lin, &Control::with_law(law)).expect("a law");
            let actuator = Actuator::Force { force: f, limit_n: FORCE_LIMIT.default };
            let run = random_road_run(&car, &actuator, (crate::iso8608::RoadClass::A, 11, 20.0, 45.0), &mut |_| {})
                .expect("runs");
            assert_eq!(run.rms.airborne_fraction, 0.0);
            let e = run.linear_expectation;
            for (what, got, want) in [
                ("body acceleration", run.rms.sprung_accel_m_s2, e.sprung_accel_m_s2),
                ("travel", run.rms.travel_m, e.travel_m),
                ("tire load", run.rms.dynamic_tire_load_n, e.dynamic_tire_load_n),
            ] {
                assert!((got / want - 1.0).abs() < 0.05, "{law:?} {what}: {got} vs {want}");
            }
        }
    }

    #[test]
    fn a_semi_active_damper_only_dissipates_and_keeps_its_coefficient_within_its_range() {
        let i = input();
        for law in Law::ALL.into_iter().filter(|l| l.is_semi_active()) {
            let c = Control::with_law(law);
            let d = c.semi_active().expect("semi-active");
            let r = simulate_bump_semi_active(&i, &d, &SolverSettings::default()).expect("runs");
            let bare = without_damper(&i);
            let model = bare.system(&[]).with_actuator(Actuator::SemiActive(d));
            let t = Traces::of(&model, &r.response.record, &["control_power_w", "damper_coeff_n_s_per_m"])
                .expect("known channels");
            assert!(t["control_power_w"].iter().all(|p| *p <= 0.0), "{law:?}: a damper never adds energy");
            let (lo, hi) = (c.get(ControlParam::CMin), c.get(ControlParam::CMax));
            assert!(t["damper_coeff_n_s_per_m"].iter().all(|k| (lo..=hi).contains(k)), "{law:?}");
            // Both ends of the range are used over the bump.
            assert!(t["damper_coeff_n_s_per_m"].contains(&hi) && t["damper_coeff_n_s_per_m"].contains(&lo));
            assert!(r.actuator().work_j < 0.0);
            // The passive damper is out: its dissipation is the actuator's.
            assert_eq!(r.response.energy.damper_compression_j + r.response.energy.damper_rebound_j, 0.0);
        }
        let mut bad = Control::with_law(Law::Skyhook);
        bad.set(ControlParam::CMin, 5000.0).expect("in range");
        let e = bad.validate().expect_err("c_min > c_max");
        assert!(e.to_string().contains("c-min, c-max: c_min = 5000 N·s/m is above c_max = 3000"), "{e}");
        assert!(linear::force(&LinearModel::from_car(&i.car), &Control::with_law(Law::Skyhook)).is_err());
    }

    #[test]
    fn the_force_limit_holds_and_costs_comfort() {
        let i = input();
        let lin = LinearModel::from_car(&i.car);
        let mut c = Control::with_law(Law::SkyhookIdeal);
        c.set(ControlParam::CSky, 8000.0).expect("in range");
        let f = linear::force(&lin, &c).expect("a law");
        let free = simulate_bump(&i, &f, FORCE_LIMIT.default, &SolverSettings::default()).expect("runs");
        let limited = simulate_bump(&i, &f, 300.0, &SolverSettings::default()).expect("runs");
        assert!(free.actuator().peak_force_n > 300.0, "{}", free.actuator().peak_force_n);
        assert!(limited.actuator().peak_force_n <= 300.0 + 1e-9, "{}", limited.actuator().peak_force_n);
        let traces =
            Traces::of(&i.system(&[]).with_control(f, Some(300.0)), &limited.response.record, &["control_force_n"])
                .expect("known channels");
        assert!(traces["control_force_n"].iter().all(|u| u.abs() <= 300.0 + 1e-9));
        assert!(FORCE_LIMIT.check(0.0).is_err());
        let _ = QuarterCar::report_car();
    }
}
