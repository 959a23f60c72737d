//! The one player of a run's record, every model's: the cursor time ([`crate::playback`]: a run
//! plays once and stops at its end, Play again starts it over), the frame loop that moves the
//! cursor while it plays, and the controls: a step back and forward, Play/Pause, the speed (real
//! time, 1/10, 1/50), a model's own controls beside them, and the time scrubber.
//! Ids: `{prefix}step-back`, `{prefix}play`, `{prefix}step-fwd`, `{prefix}play-speed`,
//! `{prefix}time-scrubber`.

use qcar_plot::ticks::format_sig;
use qcar_sim::number::parse_number;
use web_sys::HtmlInputElement;
use yew::prelude::*;

use crate::components::chart_canvas::ChartCanvas;
use crate::dom::select_value;
use crate::hooks::use_frame_loop;
use crate::playback::{PlayAction, Playback, SPEEDS};

/// A player over a record `duration_s` long (kept in step when it changes).
#[hook]
pub fn use_player(duration_s: f64) -> UseReducerHandle<Playback> {
    let playback = use_reducer(Playback::default);
    {
        let dispatch = playback.dispatcher();
        use_effect_with(duration_s.to_bits(), move |_| dispatch.dispatch(PlayAction::Duration(duration_s)));
    }
    {
        let dispatch = playback.dispatcher();
        use_frame_loop(playback.playing, Callback::from(move |dt| dispatch.dispatch(PlayAction::Tick(dt))));
    }
    playback
}

/// A callback that moves the cursor to a time (a chart's press, the scrubber).
pub fn seek(playback: &UseReducerHandle<Playback>) -> Callback<f64> {
    let dispatch = playback.dispatcher();
    Callback::from(move |t: f64| dispatch.dispatch(PlayAction::Seek(t)))
}

/// A run's chart with the player's cursor on it (a press on it seeks) and the controls under it,
/// the time said beside them: ids `{prefix}…` as [`player_controls`]'s, the chart's `chart_id`.
pub fn played_chart(
    (prefix, chart_id): (&str, &'static str),
    figure: &std::rc::Rc<qcar_plot::Figure>,
    playback: &UseReducerHandle<Playback>,
    aria_label: &str,
) -> Html {
    let t = playback.t_s;
    html! {
        <>
            <ChartCanvas id={chart_id} figure={std::rc::Rc::clone(figure)} cursor={Some(t)} on_pick={seek(playback)}
                aria_label={AttrValue::from(aria_label.to_string())} />
            <div class="animation">
                { player_controls(prefix, playback, html! {
                    <span class="note num">{ format!("t = {} s", format_sig(t, 3)) }</span>
                }) }
            </div>
        </>
    }
}

/// The player's controls (`extra`, a model's own, between the speed and the scrubber).
pub fn player_controls(prefix: &str, playback: &UseReducerHandle<Playback>, extra: Html) -> Html {
    let p = prefix;
    let dt_step = playback.duration_s / 2000.0;
    let send = |a: PlayAction| {
        let dispatch = playback.dispatcher();
        Callback::from(move |_: MouseEvent| dispatch.dispatch(a))
    };
    let on_speed = {
        let dispatch = playback.dispatcher();
        Callback::from(move |e: Event| {
            if let Some(v) = parse_number(&select_value(&e)) {
                dispatch.dispatch(PlayAction::Speed(v));
            }
        })
    };
    let on_scrub = {
        let seek = seek(playback);
        Callback::from(move |e: InputEvent| {
            let el: HtmlInputElement = e.target_unchecked_into();
            seek.emit(el.value_as_number());
        })
    };
    let t = playback.t_s;
    html! {
        <>
            <div class="controls">
                <button type="button" id={format!("{p}step-back")} onclick={send(PlayAction::Step(-1, dt_step))} aria-label="Step back">{ "◀" }</button>
                <button type="button" id={format!("{p}play")} onclick={send(PlayAction::Toggle)} aria-pressed={playback.playing.to_string()}>
                    { if playback.playing { "Pause" } else { "Play" } }</button>
                <button type="button" id={format!("{p}step-fwd")} onclick={send(PlayAction::Step(1, dt_step))} aria-label="Step forward">{ "▶" }</button>
                <select id={format!("{p}play-speed")} onchange={on_speed} aria-label="Playback speed">
                    { for SPEEDS.iter().map(|(v, label)| html! {
                        <option value={v.to_string()} selected={playback.speed == *v}>{ *label }</option>
                    }) }
                </select>
                { extra }
            </div>
            <input type="range" id={format!("{p}time-scrubber")} class="scrubber" min="0" max={playback.duration_s.to_string()}
                step={dt_step.to_string()} value={t.to_string()} oninput={on_scrub}
                aria-label="Time cursor (also: press and drag on the charts)" aria-valuetext={format!("{} s", format_sig(t, 3))} />
        </>
    }
}
