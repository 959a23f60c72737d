//! A controlled parameter control: slider, number box and unit, generated from a
//! [`ParamSpec`], optionally shown in display units (mm, km/h). The DOM event is converted and
//! checked at this edge, in the units the user sees; the parent gets an SI value or the
//! message naming the field and its range.

use qcar_plot::ticks::format_number;
use qcar_sim::ParamSpec;
use web_sys::HtmlInputElement;
use yew::prelude::*;

use crate::state::Entered;

/// Display units: value shown = SI value × `scale`, with `unit`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    /// Factor from SI to display.
    pub scale: f64,
    /// Unit shown.
    pub unit: &'static str,
}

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
            *pending.borrow_mut() = Some(input.value());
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
    let key = props.id_key.unwrap_or(spec.key);
    let id = format!("param-{key}");
    let value = format_number(props.value * scale);
    let label = props.label.clone().unwrap_or_else(|| AttrValue::from(spec.label));
    html! {
        <div class="param" title={spec.help}>
            <label for={id.clone()}>
                <span class="param-label">{ label }</span>
                <span class="param-symbol">{ props.symbol.unwrap_or(spec.symbol) }</span>
            </label>
            <input type="range" id={id.clone()} name={key}
                min={show.min.to_string()} max={show.max.to_string()} step={show.step.to_string()}
                value={value.clone()} oninput={on_slide} />
            <input type="number" class="param-number" aria-label={format!("{} value", spec.label)}
                data-key={key}
                min={show.min.to_string()} max={show.max.to_string()} step={show.step.to_string()}
                value={value} onchange={on_type} />
            <span class="param-unit">{ show.unit }</span>
        </div>
    }
}
