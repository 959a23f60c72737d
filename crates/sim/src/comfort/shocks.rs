//! ISO 2631-1's methods for shocks and transients, on a Wk-weighted time history aw(t): the
//! basic RMS aw, the crest factor, the running RMS with τ = 1 s and its maximum (MTVV), and the
//! fourth-power vibration dose value (VDV), with the standard's ratios that call for the
//! additional methods.
//!
//! ```text
//! aw        = [ (1/T) ∫₀ᵀ aw²(t) dt ]^½                      basic method (ISO 2631-1 §6.1)
//! crest     = max|aw(t)| / aw                                 the basic method normally sufficient up to 9
//! aw,τ(t0)  = [ (1/τ) ∫_{t0−τ}^{t0} aw²(t) dt ]^½,  τ = 1 s   running RMS, linear integration (§6.3.1)
//! MTVV      = max over t0 of aw,τ(t0)
//! VDV       = [ ∫₀ᵀ aw⁴(t) dt ]^¼   (m/s^1.75)                (§6.3.2)
//! eVDV      = 1.4·aw·T^¼                                      the VDV estimated from aw (Annex B)
//! N events  = N^¼·VDV                                         doses add in the fourth power
//! additional methods advised when MTVV/aw > 1.5 or VDV/(aw·T^¼) > 1.75 (§6.3.3), or crest > 9
//! ```
//!
//! The integrals are sums over the samples times the interval (T = n·dt: the mean square is the
//! samples' mean, as everywhere else in the app). The record is taken to start at rest: before
//! t = 0 the signal is zero, so the running RMS of the first second integrates what exists.

use serde::{Deserialize, Serialize};

use super::weighting::wk_filter;

/// The running RMS's integration time τ, s (the standard's recommendation).
pub const RUNNING_RMS_TAU_S: f64 = 1.0;

/// Crest factor up to which the basic RMS method is normally sufficient.
pub const CREST_FACTOR_LIMIT: f64 = 9.0;

/// MTVV/aw above which the standard asks for the additional methods.
pub const MTVV_RATIO_LIMIT: f64 = 1.5;

/// VDV/(aw·T^¼) above which the standard asks for the additional methods.
pub const VDV_RATIO_LIMIT: f64 = 1.75;

/// eVDV = 1.4·aw·T^¼ (ISO 2631-1 Annex B).
pub const ESTIMATED_VDV_FACTOR: f64 = 1.4;

/// The lower edge of ISO 2631-1 Annex B's health caution zone for a day's dose, VDV m/s^1.75
/// (8.5 to 17).
pub const HEALTH_CAUTION_VDV: f64 = 8.5;

/// The dose of `n` events of dose `vdv` each: fourth powers add, VDV_n = n^¼·VDV.
pub fn vdv_of_repeats(vdv: f64, n: f64) -> f64 {
    n.max(0.0).powf(0.25) * vdv
}

/// How many events of dose `vdv` reach the day's dose `level`: (level/VDV)⁴ (∞ for no dose).
pub fn repeats_to_reach(vdv: f64, level: f64) -> f64 {
    if vdv > 0.0 { (level / vdv).powi(4) } else { f64::INFINITY }
}

/// The largest MTVV/aw a record of `duration_s` seconds can have: every running mean square is
/// at most (T/τ)·aw² (its window's integral is at most the whole record's), so MTVV/aw ≤ √(T/τ).
/// On a record up to τ·1.5² = 2.25 s the 1.5 limit cannot be passed, whatever the ride.
pub fn mtvv_ratio_bound(duration_s: f64) -> f64 {
    (duration_s / RUNNING_RMS_TAU_S).max(0.0).sqrt()
}

/// Whether a record of `duration_s` seconds is long enough for the MTVV/aw test to fire.
pub fn mtvv_test_can_fire(duration_s: f64) -> bool {
    mtvv_ratio_bound(duration_s) > MTVV_RATIO_LIMIT
}

/// ISO 2631-1's measures of a weighted time history.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ShockMeasures {
    /// aw: the RMS of the weighted acceleration over the record, m/s².
    pub weighted_rms_m_s2: f64,
    /// The largest |aw(t)|, m/s².
    pub peak_weighted_m_s2: f64,
    /// Peak over RMS.
    pub crest_factor: f64,
    /// The maximum transient vibration value, the largest running RMS (τ = 1 s), m/s².
    pub mtvv_m_s2: f64,
    /// When the running RMS peaks, s.
    pub mtvv_t_s: f64,
    /// The vibration dose value, m/s^1.75.
    pub vdv_m_s1_75: f64,
    /// The estimated vibration dose value 1.4·aw·T^¼ (ISO 2631-1 Annex B: a steady vibration's
    /// dose from its RMS; a shock's true VDV above it says the RMS understates the shock),
    /// m/s^1.75.
    pub estimated_vdv_m_s1_75: f64,
    /// MTVV/aw.
    pub mtvv_ratio: f64,
    /// VDV/(aw·T^¼).
    pub vdv_ratio: f64,
    /// Whether the crest factor or either ratio is beyond the standard's limit: the basic RMS
    /// understates this ride, and MTVV or VDV should be reported with it.
    pub additional_methods_advised: bool,
}

/// The running RMS aw,τ(t) at every sample (linear integration over the last τ seconds,
/// zero before the record).
pub fn running_rms(aw: &[f64], dt_s: f64, tau_s: f64) -> Vec<f64> {
    // Cumulative ∫aw² dt, then each window's difference.
    let mut cum = Vec::with_capacity(aw.len());
    let mut acc = 0.0;
    for v in aw {
        acc += dt_s * v * v;
        cum.push(acc);
    }
    let window = (tau_s / dt_s).round() as usize;
    (0..aw.len())
        .map(|i| {
            let before = if i >= window { cum[i - window] } else { 0.0 };
            ((cum[i] - before).max(0.0) / tau_s).sqrt()
        })
        .collect()
}

/// The measures of the weighted time history `aw` sampled every `dt_s` seconds.
pub fn shock_measures(aw: &[f64], dt_s: f64) -> ShockMeasures {
    let duration = dt_s * aw.len() as f64;
    let integral = |p: &dyn Fn(f64) -> f64| -> f64 { aw.iter().map(|v| p(*v)).sum::<f64>() * dt_s };
    let mean_square = if duration > 0.0 { integral(&|v| v * v) / duration } else { 0.0 };
    let rms = mean_square.sqrt();
    let peak = aw.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let running = running_rms(aw, dt_s, RUNNING_RMS_TAU_S);
    let (imax, mtvv) =
        running.iter().enumerate().fold((0, 0.0f64), |(bi, bv), (i, v)| if *v > bv { (i, *v) } else { (bi, bv) });
    let vdv = integral(&|v| v.powi(4)).powf(0.25);
    let ratio = |a: f64, b: f64| if b > 0.0 { a / b } else { 0.0 };
    let crest = ratio(peak, rms);
    let mtvv_ratio = ratio(mtvv, rms);
    let vdv_ratio = ratio(vdv, rms * duration.powf(0.25));
    ShockMeasures {
        weighted_rms_m_s2: rms,
        peak_weighted_m_s2: peak,
        crest_factor: crest,
        mtvv_m_s2: mtvv,
        mtvv_t_s: imax as f64 * dt_s,
        vdv_m_s1_75: vdv,
        estimated_vdv_m_s1_75: ESTIMATED_VDV_FACTOR * rms * duration.powf(0.25),
        mtvv_ratio,
        vdv_ratio,
        additional_methods_advised: crest > CREST_FACTOR_LIMIT
            || mtvv_ratio > MTVV_RATIO_LIMIT
            || vdv_ratio > VDV_RATIO_LIMIT,
    }
}

/// Weights `accel_m_s2` (sampled every `dt_s`, from rest) by Wk and measures it: the weighted
/// history and its measures.
pub fn weighted_shocks(accel_m_s2: &[f64], dt_s: f64) -> (Vec<f64>, ShockMeasures) {
    let aw = wk_filter(accel_m_s2, dt_s);
    let m = shock_measures(&aw, dt_s);
    (aw, m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, TAU};

    fn close(got: f64, want: f64, rel: f64, what: &str) {
        assert!((got - want).abs() <= rel * want.abs(), "{what}: {got} vs {want}");
    }

    #[test]
    fn a_sine_of_known_rms_and_dose() {
        // A sin(2πft) over whole periods: aw = A/√2, crest √2, every running RMS after the first
        // second A/√2 (τ a whole number of periods), VDV = A (3T/8)^¼ (∫sin⁴ = 3T/8). A sum
        // over 1000 samples a period is exact to rounding for a periodic integrand.
        let (a, f, dt, periods): (f64, f64, f64, u32) = (2.0, 4.0, 0.00025, 40);
        let n = (periods as f64 / f / dt).round() as usize;
        let x: Vec<f64> = (0..n).map(|i| a * (TAU * f * i as f64 * dt).sin()).collect();
        let m = shock_measures(&x, dt);
        let t = n as f64 * dt;
        close(m.weighted_rms_m_s2, a / 2f64.sqrt(), 1e-9, "RMS");
        close(m.crest_factor, 2f64.sqrt(), 1e-6, "crest");
        close(m.mtvv_m_s2, a / 2f64.sqrt(), 1e-6, "MTVV");
        close(m.vdv_m_s1_75, a * (3.0 * t / 8.0).powf(0.25), 1e-9, "VDV");
        // VDV/(aw T^¼) = √2 (3/8)^¼ = (3/2)^¼; the estimate 1.4·aw·T^¼ is 1.4/(3/2)^¼ = 1.265
        // times a sine's true dose.
        close(m.vdv_ratio, 1.5f64.powf(0.25), 1e-6, "VDV ratio");
        close(m.estimated_vdv_m_s1_75 / m.vdv_m_s1_75, 1.4 / 1.5f64.powf(0.25), 1e-6, "eVDV over VDV");
        assert!(!m.additional_methods_advised, "a steady sine is the basic method's case");
    }

    #[test]
    fn a_half_sine_shock_of_known_vdv() {
        // One half-sine of amplitude A and length d = 0.1 s in a 10 s record at rest:
        // ∫aw² = A²d/2, ∫aw⁴ = 3A⁴d/8, so aw = A √(d/2T), VDV = A (3d/8)^¼, MTVV = A √(d/2τ)
        // (the whole shock within one window), crest = A/aw. The ratios (MTVV/aw = √10 = 3.2,
        // crest 14) call for the additional methods.
        let (a, d, total, dt): (f64, f64, f64, f64) = (5.0, 0.1, 10.0, 1e-4);
        let n = (total / dt).round() as usize;
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let t = i as f64 * dt - 1.0;
                if (0.0..=d).contains(&t) { a * (PI * t / d).sin() } else { 0.0 }
            })
            .collect();
        let m = shock_measures(&x, dt);
        close(m.weighted_rms_m_s2, a * (d / (2.0 * total)).sqrt(), 1e-6, "RMS");
        close(m.vdv_m_s1_75, a * (3.0 * d / 8.0).powf(0.25), 1e-6, "VDV");
        close(m.mtvv_m_s2, a * (d / 2.0).sqrt(), 1e-6, "MTVV");
        close(m.crest_factor, a / (a * (d / (2.0 * total)).sqrt()), 1e-6, "crest");
        assert!((1.1 - 1e-3..1.1 + 1.0).contains(&m.mtvv_t_s), "the running RMS peaks after the shock: {}", m.mtvv_t_s);
        assert!(m.mtvv_ratio > MTVV_RATIO_LIMIT && m.additional_methods_advised);
    }

    #[test]
    fn repeated_events_add_their_doses_in_the_fourth_power() {
        // Sixteen bumps a day: twice one bump's VDV; the caution zone's 8.5 m/s^1.75 from a
        // bump of VDV 4.25 after 16 of them. Checked on records: one half-sine and sixteen.
        assert!((vdv_of_repeats(3.0, 16.0) - 6.0).abs() < 1e-12);
        assert!((repeats_to_reach(4.25, HEALTH_CAUTION_VDV) - 16.0).abs() < 1e-9);
        assert_eq!(repeats_to_reach(0.0, HEALTH_CAUTION_VDV), f64::INFINITY);
        let dt = 1e-4;
        let bump = |t: f64| if (0.0..0.1).contains(&t) { 5.0 * (PI * t / 0.1).sin() } else { 0.0 };
        let one: Vec<f64> = (0..20_000).map(|i| bump(i as f64 * dt)).collect();
        let many: Vec<f64> = (0..16 * 20_000).map(|i| bump((i % 20_000) as f64 * dt)).collect();
        let (v1, v16) = (shock_measures(&one, dt).vdv_m_s1_75, shock_measures(&many, dt).vdv_m_s1_75);
        close(v16, vdv_of_repeats(v1, 16.0), 1e-9, "sixteen bumps");
    }

    #[test]
    fn a_short_record_cannot_pass_the_mtvv_limit() {
        // The lecturer's read: on a 2 s record MTVV/aw ≤ √(T/τ) = 1.414, so the 1.5 criterion
        // cannot fire there. A single impulse, the worst case, reaches the bound.
        assert!((mtvv_ratio_bound(2.0) - 2f64.sqrt()).abs() < 1e-15);
        assert!(!mtvv_test_can_fire(2.0) && !mtvv_test_can_fire(2.25) && mtvv_test_can_fire(2.3));
        let dt = 1e-3;
        for n in [2000, 8000] {
            let mut aw = vec![0.0; n];
            aw[n / 2] = 1.0;
            let m = shock_measures(&aw, dt);
            let bound = mtvv_ratio_bound(n as f64 * dt);
            assert!((m.mtvv_ratio - bound).abs() < 1e-9, "{} against {bound}", m.mtvv_ratio);
        }
    }

    #[test]
    fn weighting_first_then_the_measures() {
        // Through Wk: a 4 Hz sine's weighted RMS is |Wk(4 Hz)| A/√2 (0.967 A/√2, ISO 2631-1
        // Table 3) once the filter has settled, within the filter's 1 %.
        let (a, dt): (f64, f64) = (1.0, 0.001);
        let x: Vec<f64> = (0..20_000).map(|i| a * (TAU * 4.0 * i as f64 * dt).sin()).collect();
        let (aw, _) = weighted_shocks(&x, dt);
        let settled = shock_measures(&aw[10_000..], dt);
        close(settled.weighted_rms_m_s2, 0.967 * a / 2f64.sqrt(), 0.01, "weighted RMS");
    }
}
