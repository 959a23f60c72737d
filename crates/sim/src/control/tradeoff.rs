//! The trade-off chart's data: comfort (Wk-weighted RMS body acceleration) against road
//! holding (RMS dynamic tire load over the static load), with the travel, for each law as its
//! coefficient sweeps, all on one road: the passive damper Cs, the skyhook's c_sky and the
//! groundhook's c_ground (each beside the car's passive damper), the hybrid's α (with the
//! current c_sky and c_ground) and the LQR's front as q_tire sweeps (the other weights as set).

use serde::{Deserialize, Serialize};

use super::{Control, ControlParam, Law};
use crate::iso8608::RoadClass;
use crate::quarter_car::LinearModel;
use crate::random_road::DAMPER_SWEEP_N_S_PER_M;

/// One design on the chart.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TradeoffPoint {
    /// The swept coefficient's value (in its own unit).
    pub value: f64,
    /// Weighted RMS body acceleration (comfort), m/s².
    pub weighted_sprung_accel_m_s2: f64,
    /// RMS dynamic tire load over the static load (road holding).
    pub dynamic_tire_load_ratio: f64,
    /// RMS suspension travel, m.
    pub travel_m: f64,
}

/// One law's curve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Front {
    /// The law.
    pub law: Law,
    /// The swept coefficient's key (`cs` for the passive damper).
    pub swept: &'static str,
    /// The designs, in sweep order.
    pub points: Vec<TradeoffPoint>,
    /// The swept values left out because their closed loop is unstable (no RMS exists).
    #[serde(default)]
    pub unstable: Vec<f64>,
    /// The LQR designed for the Wk-weighted comfort ([`super::lqr_wk`]) rather than the plain z̈s.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub wk_weighted_cost: bool,
}

impl Front {
    /// The front's key in a data file: its law's, `lqr-wk` for the Wk-weighted LQR.
    pub fn key(&self) -> &'static str {
        if self.wk_weighted_cost { "lqr-wk" } else { self.law.key() }
    }

    /// The front's name: its law's, with the Wk-weighted cost said.
    pub fn label(&self) -> String {
        if self.wk_weighted_cost { format!("{}, Wk-weighted cost", self.law.label()) } else { self.law.label().into() }
    }
}

/// The ranges swept: the passive damper over the design map's range, c_sky and c_ground over
/// 100–20 000 N·s/m, α over 0–1, q_tire over 10²–10¹⁰ s⁻⁴ (log-spaced but α).
pub const SKY_GROUND_SWEEP_N_S_PER_M: (f64, f64) = (100.0, 20_000.0);

/// Designs in each front of the CLI's `random --tradeoff` and `plot tradeoff`.
pub const TRADEOFF_POINTS: usize = 15;

/// The LQR front's q_tire sweep, 1/s⁴.
pub const LQR_TIRE_SWEEP: (f64, f64) = (1e2, 1e10);

/// One design on the chart: `control` on the car `lin` on a class-`class` road at V m/s, with
/// the swept coefficient's `value`.
pub fn point(
    lin: &LinearModel,
    control: &Control,
    class: RoadClass,
    speed_m_per_s: f64,
    value: f64,
) -> Result<TradeoffPoint, crate::SimError> {
    let r = super::linear::ride(lin, control, class, speed_m_per_s)?;
    Ok(TradeoffPoint {
        value,
        weighted_sprung_accel_m_s2: r.rms.weighted_sprung_accel_m_s2,
        dynamic_tire_load_ratio: r.rms.dynamic_tire_load_ratio,
        travel_m: r.rms.travel_m,
    })
}

fn log_sweep((lo, hi): (f64, f64), n: usize) -> impl Iterator<Item = f64> {
    let k = (hi / lo).ln() / (n.max(2) - 1) as f64;
    (0..n.max(2)).map(move |i| lo * (k * i as f64).exp())
}

/// Every law's front on a class-`class` road at V m/s, `n` designs each (2 to 100). A design
/// that cannot be made (an LQR without a stabilising solution) is left out of its front; one
/// whose closed loop is unstable is left out and listed in `unstable`.
pub fn fronts(lin: &LinearModel, control: &Control, class: RoadClass, speed_m_per_s: f64, n: usize) -> Vec<Front> {
    let n = n.clamp(2, 100);
    let point = |l: &LinearModel, c: &Control, value: f64| point(l, c, class, speed_m_per_s, value);
    let with = |law: Law, p: Option<ControlParam>, value: f64| {
        let mut c = Control { law, ..*control };
        if let Some(p) = p {
            c.values[p as usize] = value;
        }
        c
    };
    let front = |law: Law, swept: &'static str, designs: Vec<(f64, Result<TradeoffPoint, crate::SimError>)>| {
        let mut f = Front { law, swept, points: Vec::new(), unstable: Vec::new(), wk_weighted_cost: false };
        for (v, p) in designs {
            match p {
                Ok(p) => f.points.push(p),
                Err(crate::SimError::Unstable { .. }) => f.unstable.push(v),
                Err(_) => {}
            }
        }
        f
    };
    let passive = log_sweep(DAMPER_SWEEP_N_S_PER_M, n)
        .map(|cs| (cs, point(&LinearModel { damping_n_s_per_m: cs, ..*lin }, &Control::passive(), cs)))
        .collect();
    let sweep = |law: Law| {
        let (p, values) = swept(law, n).expect("a linear law sweeps a coefficient");
        front(law, p.spec().key, values.into_iter().map(|v| (v, point(lin, &with(law, Some(p), v), v))).collect())
    };
    let mut fronts = vec![front(Law::Passive, "cs", passive)];
    fronts.extend(Law::LINEAR.into_iter().filter(|l| *l != Law::Passive).map(sweep));
    fronts
}

/// [`fronts`] and the Wk-weighted LQR's ([`super::lqr_wk::front`], the same weights; left out
/// when r = 0, where it has no design): what the command line and the data files carry.
pub fn every_front(lin: &LinearModel, control: &Control, class: RoadClass, speed_m_per_s: f64, n: usize) -> Vec<Front> {
    let mut f = fronts(lin, control, class, speed_m_per_s, n);
    f.extend(super::lqr_wk::front(lin, control, class, speed_m_per_s, n));
    f
}

/// The coefficient a linear law's front sweeps and its `n` values (2 to 100): c_sky and
/// c_ground log-spaced over [`SKY_GROUND_SWEEP_N_S_PER_M`], α evenly over 0–1, q_tire
/// log-spaced over [`LQR_TIRE_SWEEP`]; `None` for the passive car and the semi-active laws.
pub fn swept(law: Law, n: usize) -> Option<(ControlParam, Vec<f64>)> {
    let n = n.clamp(2, 100);
    Some(match law {
        Law::SkyhookIdeal => (ControlParam::CSky, log_sweep(SKY_GROUND_SWEEP_N_S_PER_M, n).collect()),
        Law::GroundhookIdeal => (ControlParam::CGround, log_sweep(SKY_GROUND_SWEEP_N_S_PER_M, n).collect()),
        Law::HybridIdeal => (ControlParam::HybridAlpha, (0..n).map(|i| i as f64 / (n - 1) as f64).collect()),
        Law::Lqr => (ControlParam::LqrTireWeight, log_sweep(LQR_TIRE_SWEEP, n).collect()),
        Law::Passive | Law::Skyhook | Law::Groundhook | Law::SkyhookOnOff | Law::Add => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quarter_car::QuarterCar;

    #[test]
    fn the_fronts_cover_every_law_and_end_where_their_laws_meet() {
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let control = Control::passive();
        let f = fronts(&lin, &control, RoadClass::C, 20.0, 12);
        assert_eq!(f.iter().map(|f| f.law).collect::<Vec<_>>(), Law::LINEAR.to_vec());
        for front in f.iter().filter(|f| f.law != Law::GroundhookIdeal) {
            assert_eq!(front.points.len(), 12, "{:?}", front.law);
            assert!(front.points.iter().all(|p| p.weighted_sprung_accel_m_s2.is_finite() && p.travel_m > 0.0));
        }
        // The hybrid at α = 1 is the skyhook at the same c_sky, at α = 0 the groundhook.
        let ride =
            |law: Law| super::super::linear::ride(&lin, &Control::with_law(law), RoadClass::C, 20.0).expect("ride");
        let hybrid = &f[3].points;
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        assert!(close(hybrid[11].weighted_sprung_accel_m_s2, ride(Law::SkyhookIdeal).rms.weighted_sprung_accel_m_s2));
        assert!(close(hybrid[0].dynamic_tire_load_ratio, ride(Law::GroundhookIdeal).rms.dynamic_tire_load_ratio));
        // The groundhook past c_g ≈ 4.45 kN·s/m is unstable: left out, and listed.
        let ground = &f[2];
        assert!(!ground.unstable.is_empty() && ground.unstable.iter().all(|c| *c > 4450.0), "{:?}", ground.unstable);
        assert_eq!(ground.points.len() + ground.unstable.len(), 12);
        // Skyhook's best comfort beats the passive damper's best.
        let best =
            |front: &Front| front.points.iter().map(|p| p.weighted_sprung_accel_m_s2).fold(f64::INFINITY, f64::min);
        assert!(best(&f[1]) < 0.8 * best(&f[0]), "{} vs {}", best(&f[1]), best(&f[0]));
    }

    #[test]
    fn the_lqr_front_is_no_bound_in_the_charts_weighted_axes() {
        // The lecturer's figures (report car, class C at 36 km/h), each to half a unit of its
        // last digit: the ideal skyhook at c_sky = 13 698 reaches Wk 0.468 at a tire ratio of
        // 0.2695, below the LQR front there (about 0.49); the default LQR is worse than the
        // passive car in Wk (0.789 against 0.756) though better unweighted (0.868 < 1.116).
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let ride = |c: &Control| super::super::linear::ride(&lin, c, RoadClass::C, 10.0).expect("stable").rms;
        let mut sky = Control::with_law(Law::SkyhookIdeal);
        sky.set(ControlParam::CSky, 13_698.0).expect("in range");
        let s = ride(&sky);
        assert!(
            (s.weighted_sprung_accel_m_s2 - 0.468).abs() <= 5e-4 && (s.dynamic_tire_load_ratio - 0.2695).abs() <= 5e-5
        );
        let (lqr, passive) = (ride(&Control::with_law(Law::Lqr)), ride(&Control::passive()));
        assert!(
            (lqr.weighted_sprung_accel_m_s2 - 0.789).abs() <= 5e-4
                && (passive.weighted_sprung_accel_m_s2 - 0.756).abs() <= 5e-4
        );
        assert!(lqr.sprung_accel_m_s2 < passive.sprung_accel_m_s2);
        // The LQR front at the skyhook's tire ratio, between its two designs that bracket it.
        let f = fronts(&lin, &Control::passive(), RoadClass::C, 10.0, 60);
        let lqr_front = &f[4].points;
        let at = lqr_front
            .windows(2)
            .find(|w| {
                (w[0].dynamic_tire_load_ratio - s.dynamic_tire_load_ratio)
                    * (w[1].dynamic_tire_load_ratio - s.dynamic_tire_load_ratio)
                    <= 0.0
            })
            .map(|w| {
                let u = (s.dynamic_tire_load_ratio - w[0].dynamic_tire_load_ratio)
                    / (w[1].dynamic_tire_load_ratio - w[0].dynamic_tire_load_ratio);
                w[0].weighted_sprung_accel_m_s2
                    + u * (w[1].weighted_sprung_accel_m_s2 - w[0].weighted_sprung_accel_m_s2)
            })
            .expect("the front spans the skyhook's tire ratio");
        assert!(
            s.weighted_sprung_accel_m_s2 < at && (at - 0.49).abs() < 0.01,
            "skyhook {} vs the LQR front {at}",
            s.weighted_sprung_accel_m_s2
        );
        // Directions as the docs say them: skyhook's comfort falls 0.73 → 0.41 along its sweep.
        let sweep = &f[1].points;
        assert!(
            (sweep[0].weighted_sprung_accel_m_s2 - 0.73).abs() < 0.005
                && (sweep[59].weighted_sprung_accel_m_s2 - 0.41).abs() < 0.005
        );
        // Groundhook moves left: its tire ratio falls 0.226 → 0.194 (near c_ground ≈ 940 N·s/m),
        // then turns back right as its body mode loses damping toward the instability at 4.45 kN·s/m.
        let ground = &f[2].points;
        let (best, at) = ground
            .iter()
            .zip(log_sweep(SKY_GROUND_SWEEP_N_S_PER_M, 60))
            .map(|(p, c)| (p.dynamic_tire_load_ratio, c))
            .fold((f64::INFINITY, 0.0), |a, b| if b.0 < a.0 { b } else { a });
        assert!((ground[0].dynamic_tire_load_ratio - 0.226).abs() < 5e-4 && (best - 0.194).abs() < 5e-4, "{best}");
        assert!((900.0..1000.0).contains(&at), "{at}");
        assert!(ground[ground.len() - 1].dynamic_tire_load_ratio > 1.0);
    }
}
