//! Every page's shell: the link read once (in [`start`]) and kept in step with the state, the
//! reducer, and the layout: the printed summary, the masthead, the parameters and one slot per
//! panel; or, embedded, the parameters, the one panel and a link that opens the whole page.

use std::marker::PhantomData;
use std::rc::Rc;

use gloo_timers::callback::Timeout;
use yew::prelude::*;

use super::chrome::{Chrome, permalink};
use super::layer::{Mode, Plain};
use super::link::{self, Embed};
use super::print::PrintSummary;
use super::slot::Slot;
use super::{Page, PageAction, PageState, PanelKind};
use crate::components::param_slider::Locked;

/// How long the address bar waits for the state to rest before it follows, ms (browsers
/// throttle `history.replaceState`).
pub const URL_DELAY_MS: u32 = 250;

/// What the link opened: the page and the panel it embeds.
pub struct Opened<P: Page> {
    /// The page, the link's notices in its notice.
    pub page: PageState<P>,
    /// The panel shown alone, if any.
    pub embed: Option<Embed<P>>,
}

/// Reads a link's query: the page it asks for (its notices joined in the page's notice).
pub fn open<P: Page>(query: &str) -> Opened<P> {
    let (mut page, embed, notices) = link::decode::<P>(query);
    if !notices.is_empty() {
        page.notice = Some(notices.join(" · "));
    }
    Opened { page, embed }
}

/// Installs the panic hook and mounts the page of `P` on `#app`, from the page's link.
pub fn start<P: Page>() {
    // The wasm is compiled and instantiated: the app starts.
    crate::perf::mark("qcar:start");
    crate::panic::install();
    let opened = open::<P>(&crate::dom::location_query());
    // An embedded panel tells its parent page its height (crate::publish documents the message).
    if let Some(e) = &opened.embed {
        crate::publish::start_height_reports(e.panel.key());
    }
    crate::mount_with::<Shell<P, Plain>>(ShellProps {
        opened: Rc::new(opened),
        mode: Rc::new(Plain),
        model: PhantomData,
    });
}

/// Properties of [`Shell`].
#[derive(Properties)]
pub struct ShellProps<P: Page, M: Mode<P> = Plain> {
    /// What the link opened.
    pub opened: Rc<Opened<P>>,
    /// The page's mode.
    pub mode: Rc<M>,
    /// The model.
    #[prop_or_default]
    pub model: PhantomData<P>,
}

impl<P: Page> ShellProps<P> {
    /// The page a link's query opens.
    pub fn of_query(query: &str) -> Self {
        Self { opened: Rc::new(open::<P>(query)), mode: Rc::new(Plain), model: PhantomData }
    }
}

/// The page the address bar's link opens (what a test mounts).
impl<P: Page> Default for ShellProps<P> {
    fn default() -> Self {
        Self::of_query(&crate::dom::location_query())
    }
}

impl<P: Page, M: Mode<P>> PartialEq for ShellProps<P, M> {
    fn eq(&self, o: &Self) -> bool {
        Rc::ptr_eq(&self.opened, &o.opened) && Rc::ptr_eq(&self.mode, &o.mode)
    }
}

/// Writes the page's link into the address bar once the state has rested (no reload, no
/// history entry per slider move).
/// A mode without the tools (an exercise) never writes it: the address bar keeps the link as it
/// came (`M::TOOLS` is a constant: its bundle carries no link writer).
#[hook]
fn use_link_sync<P: Page, M: Mode<P>>(page: PageState<P>, embed: Option<Embed<P>>) {
    use_effect_with((page, embed), move |(page, embed)| {
        let timeout = M::TOOLS.then(|| {
            let query = link::encode(page, embed.as_ref());
            Timeout::new(URL_DELAY_MS, move || {
                if let Some(h) = web_sys::window().and_then(|w| w.history().ok()) {
                    h.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&format!("?{query}"))).ok();
                }
            })
        });
        move || drop(timeout)
    });
}

/// A model's page.
#[function_component(Shell)]
pub fn shell<P: Page, M: Mode<P>>(props: &ShellProps<P, M>) -> Html {
    crate::perf::count_render(P::RENDER_NAME);
    let state = use_reducer({
        let s = props.opened.page.clone();
        move || s
    });
    let embed = props.opened.embed.clone();
    let mode = &props.mode;
    use_link_sync::<P, M>(state.linked(), embed.clone());
    // For the browser benchmark (tests/e2e/bench.mjs): when this render's effects ran; and for
    // the cold-start one, when the first render's did.
    use_effect(crate::perf::stamp_frame_done);
    use_effect_with((), |()| crate::perf::mark("qcar:first-render"));
    let dispatch = state.dispatcher();
    // Made once: a new callback each render would differ from the last and re-render every panel.
    let act = use_memo((), {
        let d = dispatch.clone();
        move |()| Callback::from(move |a: P::Action| d.dispatch(PageAction::Model(a)))
    });
    let fold = use_memo((), {
        let d = dispatch.clone();
        move |()| Callback::from(move |i: usize| d.dispatch(PageAction::Fold(i)))
    });
    let slot = |p: P::Panel| {
        // An embed shows one panel, never folded, and it is seen.
        let folded = embed.is_none().then(|| state.folds.has(p.index()));
        let top = embed.is_some() || P::top(p);
        html! {
            <Slot<P> key={p.key()} panel={p} inputs={P::reads(p, &state)} act={(*act).clone()} fold={(*fold).clone()}
                {top} {folded} />
        }
    };
    if !M::TOOLS {
        return html! {
            <main class={classes!("layout", P::CLASS, mode.class())} data-model={P::MODEL}>
                <header class="masthead">
                    <h1>{ mode.heading() }</h1>
                </header>
                <ContextProvider<Locked> context={mode.locked()}>
                    <Chrome<P, M> page={(*state).clone()} embed={None} dispatch={dispatch.clone()} act={(*act).clone()}
                        hidden={mode.hidden()} extra={mode.buttons(&dispatch)} />
                </ContextProvider<Locked>>
                { mode.above(&state, &dispatch) }
                { for mode.panels().into_iter().map(slot) }
            </main>
        };
    }
    let chrome = html! {
        <Chrome<P, M> page={(*state).clone()} embed={embed.clone()} dispatch={dispatch.clone()} act={(*act).clone()}
            extra={mode.buttons(&dispatch)} />
    };
    match embed.as_ref().map(|e| e.panel) {
        None => html! {
            <main class={classes!("layout", P::CLASS, mode.class())} data-model={P::MODEL}>
                <PrintSummary<P> page={(*state).clone()} />
                <header class="masthead">
                    <h1>{ mode.heading() }</h1>
                    <p class="tagline">{ P::TAGLINE }</p>
                </header>
                { chrome }
                { mode.above(&state, &dispatch) }
                { for mode.panels().into_iter().map(slot) }
            </main>
        },
        Some(p) => html! {
            <main class={classes!("layout", "embed", P::CLASS)} data-embed={p.key()} data-model={P::MODEL}>
                { chrome }
                { slot(p) }
                <p class="open-full"><a href={permalink(&state, None)} target="_blank" rel="noopener">{ "Open in Quarter-Car Lab ↗" }</a></p>
            </main>
        },
    }
}
