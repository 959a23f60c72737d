//! A controlled parameter control: slider, number box and unit, generated from a
//! [`ParamSpec`], optionally shown in display units (mm, km/h). The DOM event is converted and
//! checked at this edge, in the units the user sees; the parent gets an SI value or the
//! message naming the field and its range.

use qcar_plot::ticks::format_number;
use qcar_sim::ParamSpec;
use web_sys::HtmlInputElement;
use yew::prelude::*;

use crate::components::form::{drafted, use_draft};

/// A value from a control in SI units, or the message naming the field and its range when the
/// control already rejected what was typed (controls check in their display units).
pub type Entered = Result<f64, String>;

/// Display units: value shown = SI value × `scale`, with `unit`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    /// Factor from SI to display.
    pub scale: f64,
    /// Unit shown.
    pub unit: &'static str,
}

/// Speed in km/h: the unit people use for driving.
pub const KMH: DisplayUnit = DisplayUnit { scale: 3.6, unit: "km/h" };
/// Heights and gaps in mm.
pub const MM: DisplayUnit = DisplayUnit { scale: 1000.0, unit: "mm" };

/// Properties of [`ParamSlider`].
#[derive(Properties, PartialEq)]
pub struct ParamSliderProps {
    /// The table entry: range, step, label, unit (SI).
    pub spec: &'static ParamSpec,
    /// Display units (default: the SI unit).
    #[prop_or_default]
    pub display: Option<DisplayUnit>,
    /// Label override (e.g. the symmetric damper coefficient).
    #[prop_or_default]
    pub label: Option<AttrValue>,
    /// Symbol override (e.g. Cs for the symmetric damper, whose table entry is Cc's).
    #[prop_or_default]
    pub symbol: Option<&'static str>,
    /// Key used for the element ids (default: the spec's key).
    #[prop_or_default]
    pub id_key: Option<&'static str>,
    /// The current value, SI.
    pub value: f64,
    /// Called on every slider input event and on every committed number-box change.
    pub on_change: Callback<Entered>,
}

/// Controls locked by the page's mode (an exercise's prediction not yet committed locks what
/// it is about), provided around the parameters: a locked control shows its value and cannot be
/// moved. Equal while the same test and the same state (a commit changes `pending`).
#[derive(Clone)]
pub struct Locked {
    /// Whether a lock is in force.
    pub pending: bool,
    /// Whether the control of a key is locked (its id key: `cs` is both damper coefficients).
    pub test: std::rc::Rc<dyn Fn(&str) -> bool>,
    /// Why, for the control's title.
    pub why: &'static str,
}

impl PartialEq for Locked {
    fn eq(&self, o: &Self) -> bool {
        self.pending == o.pending && std::rc::Rc::ptr_eq(&self.test, &o.test)
    }
}

impl Locked {
    /// No lock (one value for every render, so that it never differs from the last).
    pub fn none() -> Self {
        thread_local!(static NONE: std::rc::Rc<dyn Fn(&str) -> bool> = std::rc::Rc::new(|_: &str| false));
        Locked { pending: false, test: NONE.with(std::rc::Rc::clone), why: "" }
    }

    /// Whether the control of `key` is locked now.
    pub fn locks(&self, key: &str) -> bool {
        self.pending && (self.test)(key)
    }
}

/// Parameters whose sliders move on a logarithmic scale: they span decades (a spring from 1 to
/// 500 kN/m), so equal thumb travel should be an equal *ratio*, with fine control around the
/// typical values. The number box, the URL and the CLI keep exact SI values.
/// The half car's axle rows are the quarter car's with `-front`/`-rear` on the key, and its body
/// mass and inertia span decades too.
pub const LOG_KEYS: [&str; 15] = [
    "ms",
    "mu",
    "ks",
    "kt",
    "ct",
    "cc",
    "cr",
    "crh",
    "cch",
    "length",
    "mass",
    "iy",
    "seat-ks",
    "seat-cs",
    "seat-stop-rate",
];

/// Whether a key's slider is logarithmic (an axle's row as its quarter-car row).
fn is_log_key(key: &str) -> bool {
    let base = key.strip_suffix("-front").or_else(|| key.strip_suffix("-rear")).unwrap_or(key);
    LOG_KEYS.contains(&base)
}

/// Thumb positions of a logarithmic slider (0 to this).
pub const POSITIONS: f64 = 1000.0;

/// The logarithmic map between a thumb position p ∈ [0, 1] and a value in [lo, hi]:
/// v = lo·(hi/lo)^p, or, for a range from zero, v = a·((1 + hi/a)^p − 1) with a = hi/1000
/// (logarithmic above a, reaching zero at the left end).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LogScale {
    lo: f64,
    hi: f64,
}

impl LogScale {
    /// The scale of `[lo, hi]` (lo ≥ 0, hi > lo).
    pub fn new(lo: f64, hi: f64) -> Self {
        Self { lo, hi }
    }

    fn offset(self) -> f64 {
        if self.lo > 0.0 { 0.0 } else { self.hi / 1000.0 }
    }

    /// The value at position p ∈ [0, 1].
    pub fn value(self, p: f64) -> f64 {
        let p = p.clamp(0.0, 1.0);
        let a = self.offset();
        let v = if a == 0.0 { self.lo * (self.hi / self.lo).powf(p) } else { a * ((1.0 + self.hi / a).powf(p) - 1.0) };
        v.clamp(self.lo, self.hi)
    }

    /// The position ∈ [0, 1] of value v.
    pub fn position(self, v: f64) -> f64 {
        let a = self.offset();
        let v = v.clamp(self.lo, self.hi);
        let p = if a == 0.0 {
            (v / self.lo).ln() / (self.hi / self.lo).ln()
        } else {
            (1.0 + v / a).ln() / (1.0 + self.hi / a).ln()
        };
        if p.is_finite() { p.clamp(0.0, 1.0) } else { 0.0 }
    }
}

/// `v` to three significant digits: what a thumb position reads as.
pub fn round_sig3(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let e = 10f64.powi(v.abs().log10().floor() as i32 - 2);
    (v / e).round() * e
}

/// The spec as the user sees it: range and unit in display units.
fn shown(spec: &'static ParamSpec, display: Option<DisplayUnit>) -> ParamSpec {
    match display {
        Some(d) => ParamSpec {
            min: spec.min * d.scale,
            max: spec.max * d.scale,
            step: spec.step * d.scale,
            default: spec.default * d.scale,
            unit: d.unit,
            ..*spec
        },
        None => *spec,
    }
}

/// Slider + number box for one parameter.
#[function_component(ParamSlider)]
pub fn param_slider(props: &ParamSliderProps) -> Html {
    let spec = props.spec;
    let show = shown(spec, props.display);
    let scale = props.display.map_or(1.0, |d| d.scale);
    // A logarithmic slider carries a thumb position; its input is turned into the value here.
    let log = (is_log_key(spec.key) && show.min >= 0.0).then(|| LogScale::new(show.min, show.max));
    let emit = {
        let cb = props.on_change.clone();
        move |text: String| cb.emit(show.parse(&text).map(|v| v / scale).map_err(|e| e.to_string()))
    };
    // Slider input coalesced to one change per animation frame, for the latest value: a mouse
    // reports every 8 ms, a frame is 16 ms, and each change recomputes the page's results.
    let pending = use_mut_ref(|| None::<String>);
    let frame = use_mut_ref(|| None::<gloo_render::AnimationFrame>);
    let on_slide = {
        let emit = emit.clone();
        Callback::from(move |e: InputEvent| {
            let input: HtmlInputElement = e.target_unchecked_into();
            let text = match log {
                Some(l) => {
                    let p = input.value_as_number() / POSITIONS;
                    if !p.is_finite() {
                        return;
                    }
                    format_number(round_sig3(l.value(p)))
                }
                None => input.value(),
            };
            *pending.borrow_mut() = Some(text);
            if frame.borrow().is_none() {
                let (pending, frame_slot, emit) = (pending.clone(), frame.clone(), emit.clone());
                let handle = gloo_render::request_animation_frame(move |_| {
                    frame_slot.borrow_mut().take();
                    if let Some(text) = pending.borrow_mut().take() {
                        emit(text);
                    }
                });
                *frame.borrow_mut() = Some(handle);
            }
        })
    };
    let on_type = Callback::from(move |e: Event| {
        let input: HtmlInputElement = e.target_unchecked_into();
        emit(input.value());
    });
    // What is typed survives a re-render until Enter or leaving the box commits it.
    let draft = use_draft();
    let key = props.id_key.unwrap_or(spec.key);
    let id = format!("param-{key}");
    let value = format_number(props.value * scale);
    let (typed, on_typing, on_type) = drafted(value.clone(), &draft, on_type);
    let (range_min, range_max, range_step, range_value) = match log {
        Some(l) => (
            "0".to_string(),
            POSITIONS.to_string(),
            "1".to_string(),
            (l.position(props.value * scale) * POSITIONS).round().to_string(),
        ),
        None => (show.min.to_string(), show.max.to_string(), show.step.to_string(), value.clone()),
    };
    let label = props.label.clone().unwrap_or_else(|| AttrValue::from(spec.label));
    let locked = use_context::<Locked>().filter(|l| l.locks(key));
    let title = locked.as_ref().map_or(spec.help, |l| l.why);
    let disabled = locked.is_some();
    html! {
        <div class={classes!("param", disabled.then_some("locked"))} {title}>
            <label for={id.clone()}>
                <span class="param-label">{ label }</span>
                <span class="param-symbol">{ props.symbol.unwrap_or(spec.symbol) }</span>
            </label>
            <input type="range" id={id.clone()} name={key} data-scale={if log.is_some() { "log" } else { "linear" }}
                min={range_min} max={range_max} step={range_step}
                value={range_value} oninput={on_slide} aria-valuetext={format!("{value} {}", show.unit)} {disabled} />
            <input type="number" class="param-number" aria-label={format!("{} value", spec.label)}
                data-key={key}
                min={show.min.to_string()} max={show.max.to_string()} step={show.step.to_string()}
                value={typed} oninput={on_typing} onchange={on_type} {disabled} />
            <span class="param-unit">{ show.unit }</span>
        </div>
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_log_map_round_trips_and_puts_typical_values_mid_track() {
        for (lo, hi) in [(1000.0, 500_000.0), (0.0, 20_000.0), (5.0, 500.0), (0.05, 20.0)] {
            let s = LogScale::new(lo, hi);
            assert_eq!((s.value(0.0), s.value(1.0)), (lo, hi));
            for p in [0.0, 0.1, 0.37, 0.5, 0.9, 1.0] {
                assert!((s.position(s.value(p)) - p).abs() < 1e-12, "{lo}..{hi} at {p}");
            }
        }
        // The middle of Ks is the geometric middle of its range.
        let ks = LogScale::new(1000.0, 500_000.0);
        assert!((ks.value(0.5) / (1000.0f64 * 500_000.0).sqrt() - 1.0).abs() < 1e-12);
        // Equal thumb steps are equal ratios: one of 1000 positions is 0.62 %.
        assert!((ks.value(0.501) / ks.value(0.5) - 500f64.powf(0.001)).abs() < 1e-12);
        // The report car's values sit near the middle: Ks, Kt, Ms, Mu, Cs, Ct, the bump length.
        for (lo, hi, v) in [
            (1000.0, 5e5, 2e4),
            (1e4, 2e6, 1.8e5),
            (20.0, 2000.0, 240.0),
            (5.0, 500.0, 42.0),
            (0.0, 2e4, 500.0),
            (0.0, 5000.0, 200.0),
            (0.05, 20.0, 1.95),
        ] {
            let p = LogScale::new(lo, hi).position(v);
            assert!((0.35..=0.65).contains(&p), "{v} in {lo}..{hi} at {p}");
        }
        assert_eq!(round_sig3(22_360.68), 22_400.0);
        assert_eq!(round_sig3(0.0), 0.0);
    }
}
