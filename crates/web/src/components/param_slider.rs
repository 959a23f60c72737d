//! A controlled parameter control: slider, number box and unit, generated from a
//! [`ParamSpec`]. The DOM event is converted at this edge; the parent gets a value (or the text
//! that failed to parse) and decides.

use qcar_sim::ParamSpec;
use web_sys::HtmlInputElement;
use yew::prelude::*;

/// Properties of [`ParamSlider`].
#[derive(Properties, PartialEq)]
pub struct ParamSliderProps {
    /// The table entry: range, step, label, unit.
    pub spec: &'static ParamSpec,
    /// The current value.
    pub value: f64,
    /// Called on every slider input event and on every committed number-box change.
    pub on_change: Callback<Result<f64, String>>,
}

/// Slider + number box for one parameter.
#[function_component(ParamSlider)]
pub fn param_slider(props: &ParamSliderProps) -> Html {
    let spec = props.spec;
    let on_slide = {
        let cb = props.on_change.clone();
        Callback::from(move |e: InputEvent| {
            let input: HtmlInputElement = e.target_unchecked_into();
            let v = input.value_as_number();
            cb.emit(if v.is_finite() { Ok(v) } else { Err(input.value()) });
        })
    };
    let on_type = {
        let cb = props.on_change.clone();
        Callback::from(move |e: Event| {
            let input: HtmlInputElement = e.target_unchecked_into();
            cb.emit(Err(input.value()));
        })
    };
    let id = format!("param-{}", spec.key);
    html! {
        <div class="param" title={spec.help}>
            <label for={id.clone()}>
                <span class="param-label">{ spec.label }</span>
                <span class="param-symbol">{ spec.symbol }</span>
            </label>
            <input type="range" id={id.clone()} name={spec.key}
                min={spec.min.to_string()} max={spec.max.to_string()} step={spec.step.to_string()}
                value={props.value.to_string()} oninput={on_slide} />
            <input type="number" class="param-number" aria-label={format!("{} value", spec.label)}
                data-key={spec.key}
                min={spec.min.to_string()} max={spec.max.to_string()} step={spec.step.to_string()}
                value={props.value.to_string()} onchange={on_type} />
            <span class="param-unit">{ spec.unit }</span>
        </div>
    }
}
