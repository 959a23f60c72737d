//! The parameter panel's frame, any model's: the "Parameters" heading and, on a phone (where
//! the panel is a sticky strip above the charts), the button that folds it to its title. A
//! function, not a component: the panel that calls it owns the `folded` state.

use yew::prelude::*;

/// The frame around a model's controls `body`; `folded` is the caller's `use_state(|| false)`.
pub fn params_frame(folded: &UseStateHandle<bool>, body: Html) -> Html {
    let on_fold = {
        let folded = folded.clone();
        Callback::from(move |_: MouseEvent| folded.set(!*folded))
    };
    html! {
        <aside class={classes!("panel", "params", folded.then_some("folded"))} aria-label="Parameters">
            <div class="params-head">
                <h2>{ "Parameters" }</h2>
                <button type="button" class="small fold" id="fold-params" onclick={on_fold}
                    aria-expanded={(!**folded).to_string()} aria-controls="params-body">
                    { if **folded { "Show controls" } else { "Hide controls" } }</button>
            </div>
            <div id="params-body">{ body }</div>
        </aside>
    }
}
