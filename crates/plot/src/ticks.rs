//! Axis ranges and tick positions: decades (with 2…9 minor lines) on log axes, 1–2–5 steps on
//! linear axes. Positions are in *axis units*: log10 of the value on a log axis.

/// Ticks of one axis, in axis units.
#[derive(Debug, Clone, PartialEq)]
pub struct Ticks {
    /// Start of the axis.
    pub axis_lo: f64,
    /// End of the axis.
    pub axis_hi: f64,
    /// Labelled tick positions.
    pub major: Vec<f64>,
    /// Unlabelled grid positions.
    pub minor: Vec<f64>,
}

/// A range around the data: padded 5 % on linear axes; on log axes widened to at least a factor
/// of 10. Falls back to (0, 1) or (1, 10) without data.
pub fn pad_range(lo: f64, hi: f64, log: bool) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return if log { (1.0, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        let (a, b) = (lo.log10(), hi.log10());
        let mid = 0.5 * (a + b);
        let half = (0.5 * (b - a)).max(0.5) * 1.04;
        (10f64.powf(mid - half), 10f64.powf(mid + half))
    } else if hi - lo <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        let w = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        (lo - w, hi + w)
    } else {
        let pad = 0.05 * (hi - lo);
        (lo - pad, hi + pad)
    }
}

/// A 1–2–5 step giving about `target` intervals over `span`.
pub fn nice_step(span: f64, target: f64) -> f64 {
    let raw = span / target.max(1.0);
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    let nice = if f < 1.5 {
        1.0
    } else if f < 3.5 {
        2.0
    } else if f < 7.5 {
        5.0
    } else {
        10.0
    };
    nice * mag
}

/// Tick positions for a data range `(lo, hi)` (data units, `lo < hi`, positive on log axes).
pub fn ticks((lo, hi): (f64, f64), log: bool) -> Ticks {
    if log {
        let (a, b) = (lo.log10(), hi.log10());
        let mut major = Vec::new();
        let mut minor = Vec::new();
        let first = a.floor() as i32;
        let last = b.ceil() as i32;
        for d in first..=last {
            let dv = d as f64;
            if dv >= a - 1e-9 && dv <= b + 1e-9 {
                major.push(dv);
            }
            for k in 2..10 {
                let v = dv + (k as f64).log10();
                if v > a && v < b {
                    if major.len() < 2 && b - a < 1.5 && (k == 2 || k == 5) {
                        major.push(v);
                    } else {
                        minor.push(v);
                    }
                }
            }
        }
        major.sort_unstable_by(f64::total_cmp);
        Ticks { axis_lo: a, axis_hi: b, major, minor }
    } else {
        let step = nice_step(hi - lo, 6.0);
        let mut major = Vec::new();
        let mut minor = Vec::new();
        let start = (lo / step).ceil() as i64;
        let end = (hi / step).floor() as i64;
        for i in start..=end.min(start + 1000) {
            major.push(i as f64 * step);
        }
        for i in (2 * start - 1)..=(2 * end + 1).min(2 * start + 2001) {
            let v = i as f64 * step / 2.0;
            if i % 2 != 0 && v > lo && v < hi {
                minor.push(v);
            }
        }
        Ticks { axis_lo: lo, axis_hi: hi, major, minor }
    }
}

/// Number text without float noise: `0.30000000000000004` → `0.3`, `-0` → `0`.
pub fn format_number(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v.is_finite() { "0".into() } else { format!("{v}") };
    }
    let a = v.abs();
    if !(1e-4..1e6).contains(&a) {
        let s = format!("{v:.2e}");
        // 1.00e6 → 1e6
        return s.replace(".00e", "e").replace("0e", "e");
    }
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// `x` with `n` significant digits, in plain notation from 1e-4 to 1e6 and scientific outside.
pub fn format_sig(x: f64, n: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return if x.is_finite() { "0".into() } else { "—".into() };
    }
    let mag = x.abs().log10().floor() as i32;
    if (-4..6).contains(&mag) {
        let decimals = (n as i32 - 1 - mag).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.prec$e}", prec = n.saturating_sub(1))
    }
}

/// Label of a tick at axis position `v`.
pub fn format_tick(v: f64, log: bool) -> String {
    if log { format_number(10f64.powf(v)) } else { format_number(v) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_ticks_are_decades() {
        let t = ticks((0.1, 100.0), true);
        assert_eq!(t.major.len(), 4);
        for (got, want) in t.major.iter().zip([-1.0, 0.0, 1.0, 2.0]) {
            assert!((got - want).abs() < 1e-12);
        }
        assert_eq!(t.minor.len(), 3 * 8);
        let labels: Vec<String> = t.major.iter().map(|v| format_tick(*v, true)).collect();
        assert_eq!(labels, ["0.1", "1", "10", "100"]);
    }

    #[test]
    fn narrow_log_range_still_has_labels() {
        let t = ticks((3.0, 9.0), true);
        assert!(!t.major.is_empty(), "{t:?}");
    }

    #[test]
    fn linear_ticks_are_nice() {
        let t = ticks((-0.07, 0.33), false);
        let labels: Vec<String> = t.major.iter().map(|v| format_tick(*v, false)).collect();
        assert_eq!(labels, ["-0.05", "0", "0.05", "0.1", "0.15", "0.2", "0.25", "0.3"]);
        assert_eq!(format_number(0.30000000000000004), "0.3");
        assert_eq!(format_number(-0.0), "0");
        assert_eq!(format_number(2.5e-6), "2.5e-6");
        assert_eq!(format_number(1.0e6), "1e6");
        assert_eq!(format_sig(8.652566, 6), "8.65257");
        assert_eq!(format_sig(-0.01777953, 6), "-0.0177795");
        assert_eq!(format_sig(678017.15, 4), "678017");
        assert_eq!(format_sig(2.0e7, 3), "2.00e7");
        assert_eq!(format_sig(f64::NAN, 3), "—");
    }

    #[test]
    fn ranges_are_padded_and_never_empty() {
        assert_eq!(pad_range(f64::INFINITY, f64::NEG_INFINITY, false), (0.0, 1.0));
        let (a, b) = pad_range(2.0, 2.0, false);
        assert!(a < 2.0 && b > 2.0);
        let (a, b) = pad_range(5.0, 5.0, true);
        assert!(a < 5.0 && b > 5.0 && b / a >= 10.0);
        let (a, b) = pad_range(0.0, 10.0, false);
        assert!((a + 0.5).abs() < 1e-12 && (b - 10.5).abs() < 1e-12);
    }
}
