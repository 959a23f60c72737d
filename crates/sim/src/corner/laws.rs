//! A corner's laws in words and numbers, as they run: written from the same [`CornerParams`]
//! that [`super::Corner::forces`] evaluates, with the same choices (a knee only for a two-stage
//! damper, each stop only where its gap is set, the tire pushing only while compressed), so
//! that what a page or the CLI shows is the model that runs.

use super::CornerParams;

/// One law: what it defines and the formula with the current numbers (SI units).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Law {
    /// What the line defines: "damper", "tire", "stops", "body", "wheel", "start", "control".
    pub name: &'static str,
    /// The formula, e.g. "Fd(v) = 500·v".
    pub text: String,
}

/// A number as the laws print it: integers with a thin space every three digits from 10 000,
/// others to six significant digits, a minus sign for negatives.
pub fn printed(x: f64) -> String {
    let sign = if x < 0.0 { "−" } else { "" };
    let a = x.abs();
    if a.fract() == 0.0 && a < 1e15 {
        let digits = format!("{}", a as u64);
        if digits.len() <= 4 {
            return format!("{sign}{digits}");
        }
        let mut out = String::from(sign);
        for (i, c) in digits.chars().enumerate() {
            if i > 0 && (digits.len() - i) % 3 == 0 {
                out.push('\u{2009}');
            }
            out.push(c);
        }
        return out;
    }
    let text = if a != 0.0 && !(1e-4..1e6).contains(&a) {
        format!("{a:.5e}")
    } else {
        let decimals = (5 - a.log10().floor() as i32).clamp(0, 10) as usize;
        let t = format!("{a:.decimals$}");
        if t.contains('.') { t.trim_end_matches('0').trim_end_matches('.').to_string() } else { t }
    };
    format!("{sign}{text}")
}

/// How a model names a corner's quantities: the suffix of its symbols (`""` for the quarter
/// car, `"f"`/`"r"` for the half car's axles) and its travel in the model's coordinates.
#[derive(Debug, Clone, Copy)]
pub struct CornerNames<'a> {
    /// Appended to v, x, δ, Fd, Ft, Fstop.
    pub suffix: &'a str,
    /// The travel: "zs − zu", "z + aθ − zuf".
    pub travel: &'a str,
    /// The wheel's coordinate: "zu", "zuf".
    pub wheel: &'a str,
    /// The road under the wheel: "z0", "z0(t − L/V)".
    pub road: &'a str,
}

/// The damper's, the tire's and the stops' laws of a corner carrying the static tire load
/// `fst` (N).
pub fn corner_laws(spec: &CornerParams, fst: f64, n: &CornerNames<'_>) -> Vec<Law> {
    let s = n.suffix;
    let (cc, cr) = (spec.compression_damping_n_s_per_m, spec.rebound_damping_n_s_per_m);
    let knee = spec.damper_knee_m_per_s();
    let mut laws = Vec::new();
    let damper = if knee.is_finite() {
        let (cch, crh) = spec.high_speed_damping_n_s_per_m();
        let vk = printed(knee);
        format!(
            "Fd{s}(v{s}) = {}·v{s} for 0 ≤ v{s} ≤ {vk};  {}·{vk} + {}·(v{s} − {vk}) above (rebound, blow-off);  \
             {}·v{s} for −{vk} ≤ v{s} < 0;  −{}·{vk} + {}·(v{s} + {vk}) below (compression, blow-off);  \
             v{s} = d({})/dt, m/s",
            printed(cr),
            printed(cr),
            printed(crh),
            printed(cc),
            printed(cc),
            printed(cch),
            n.travel
        )
    } else if cc == cr {
        format!("Fd{s}(v{s}) = {}·v{s},  v{s} = d({})/dt", printed(cr), n.travel)
    } else {
        format!(
            "Fd{s}(v{s}) = {}·v{s} for v{s} > 0 (rebound), {}·v{s} for v{s} < 0 (compression),  v{s} = d({})/dt",
            printed(cr),
            printed(cc),
            n.travel
        )
    };
    laws.push(Law { name: "damper", text: damper });
    let (kt, ct) = (spec.tire_rate_n_per_m, spec.tire_damping_n_s_per_m);
    let tire_force = if ct == 0.0 {
        format!("{}·δ{s}", printed(kt))
    } else {
        format!("{}·δ{s} + {}·δ̇{s}", printed(kt), printed(ct))
    };
    laws.push(Law {
        name: "tire",
        text: format!(
            "Ft{s} = {tire_force} only while δ{s} > 0 and the tire pushes ({tire_force} > 0), else 0 (the wheel is off \
             the road);  δ{s} = {} + {} − {} (static deflection Fst/Kt + road − wheel), m",
            printed(fst / kt),
            n.road,
            n.wheel
        ),
    });
    let sus = &spec.suspension;
    if sus.has_stops() {
        let (kb, kb3) = (sus.stop_rate_n_per_m, sus.stop_cubic_n_per_m3);
        let law = |e: &str| {
            if kb3 == 0.0 {
                format!("{}·{e}", printed(kb))
            } else {
                format!("{}·{e} + {}·{e}³", printed(kb), printed(kb3))
            }
        };
        let mut parts = Vec::new();
        if let Some(gc) = sus.stop_gap_compression_m {
            parts.push(format!("+{} with e = −x{s} − {} > 0 (bump stop, pushing apart)", law("e"), printed(gc)));
        }
        if let Some(gr) = sus.stop_gap_rebound_m {
            parts.push(format!("−({}) with e = x{s} − {} > 0 (rebound stop, pulling together)", law("e"), printed(gr)));
        }
        laws.push(Law {
            name: "stops",
            text: format!("Fstop{s} = {};  0 between the gaps;  x{s} = {}, m", parts.join(";  "), n.travel),
        });
    }
    laws
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_print_as_the_page_shows_them() {
        assert_eq!(printed(20_000.0), "20\u{2009}000");
        assert_eq!(printed(2500.0), "2500");
        assert_eq!(printed(-1_234_567.0), "−1\u{2009}234\u{2009}567");
        assert_eq!(printed(0.3), "0.3");
        assert_eq!(printed(0.0153688), "0.0153688");
        assert_eq!(printed(2766.42), "2766.42");
        assert_eq!(printed(1e11), "100\u{2009}000\u{2009}000\u{2009}000");
        assert_eq!(printed(0.0), "0");
    }
}
