//! One page for every model. A model's page is a description ([`Page`]): its state and what
//! the user can do to it, its panels and what each reads, its link keys, its controls, its
//! printed summary. The framework gives every page the same tools from it:
//!
//! - [`shell`]: the page (masthead, printed summary, parameters, one slot per panel; or one
//!   panel embedded with its "Open in Quarter-Car Lab" link), the URL read once and kept in step,
//!   `start::<P>()`.
//! - [`slot`]: each panel computed while it is on screen, folded to its heading, its placeholder.
//! - [`chrome`]: the parameters' frame around the model's controls: the notice, the preset,
//!   Pin as baseline, Reset, Copy link (and its status), Print, the embed code.
//! - [`link`]: the link codec (the shared keys `fold`, `embed`, `controls`, `b.` defined once;
//!   one style of notice).
//! - [`print`]: the printed handout's summary of the values.
//! - [`cache`]: the one way pages share an expensive result between panels.
//! - [`layer`]: a mode over a page (an exercise; what it keeps from the student: `crate::hidden`).
//!
//! No file here names a model: the models (`crate::models`) implement [`Page`].

pub mod cache;
pub mod chrome;
pub mod layer;
pub mod link;
pub mod print;
pub mod runs;
pub mod shell;
pub mod slot;

use std::rc::Rc;

use yew::prelude::*;

use crate::fold::Folds;

pub use link::Pairs;
pub use shell::start;

/// A panel of a model's page (an enum of the model's).
pub trait PanelKind: Copy + Eq + std::fmt::Debug + 'static {
    /// Every panel, in page order (a panel's place is its bit in [`Folds`]).
    const ALL: &'static [Self];

    /// Its link key and id stem (`embed=frf`, `fold=frf`, `#frf-panel`).
    fn key(self) -> &'static str;

    /// Its heading.
    fn title(self) -> &'static str;

    /// Its name in the panel index (short).
    fn short(self) -> &'static str;

    /// Its place in [`PanelKind::ALL`].
    fn index(self) -> usize {
        Self::ALL.iter().position(|p| *p == self).unwrap_or(0)
    }

    /// The panel of a link key.
    fn from_key(key: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|p| p.key() == key)
    }

    /// Every panel's key, in page order.
    fn keys() -> Vec<&'static str> {
        Self::ALL.iter().map(|p| p.key()).collect()
    }
}

/// A preset of a model: a named car from a source.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Preset {
    /// Its key (the `#preset` option's value).
    pub key: &'static str,
    /// Its name.
    pub name: &'static str,
    /// Where its numbers come from.
    pub source: &'static str,
}

/// A model's page, described. Everything a page shows derives from [`PageState`]: the model's
/// own state, the pinned baseline, the last notice and the folded panels.
pub trait Page: 'static + Sized {
    /// The link's `model=` value (`None`: the quarter car, whose links carry no `model` key).
    const MODEL: Option<&'static str>;
    /// The model in words, in a sentence ("the half car"): iframe titles, the print heading.
    const NAME: &'static str;
    /// The page's heading.
    const HEADING: &'static str;
    /// The line under it.
    const TAGLINE: &'static str;
    /// The layout's class (the page's own CSS), if any.
    const CLASS: Option<&'static str>;
    /// The name the shell counts its renders under (`perf::count_render`).
    const RENDER_NAME: &'static str;
    /// An example of the controls' keys (the embed form's placeholder).
    const CONTROLS_EXAMPLE: &'static str;
    /// What a pinned baseline shows, in words.
    const BASELINE_NOTE: &'static str;
    /// The pairs that open this page's "Make an exercise" (in place of its `model=`; none: the
    /// model has no exercises).
    const EXERCISE_LINK: &'static [(&'static str, &'static str)] = &[];

    /// The page's panels.
    type Panel: PanelKind;
    /// The model's own state: the car, the road, the view choices (always valid).
    type State: Clone + PartialEq + Default + std::fmt::Debug + 'static;
    /// What the user can do to it.
    type Action: 'static;
    /// What "Pin as baseline" keeps (the car, or the car and its road).
    type Pinned: Clone + PartialEq + std::fmt::Debug + 'static;
    /// What a panel reads of the page (the rest left at its default, so that a change it does
    /// not read leaves it equal: it does not re-render, and off screen it waits).
    type Inputs: Clone + PartialEq + 'static;

    /// Applies one action; `Err` names the field and its allowed range (the state is then
    /// kept as it was).
    fn apply(state: &mut Self::State, action: Self::Action) -> Result<(), String>;

    /// The baseline of the current state.
    fn pin(state: &Self::State) -> Self::Pinned;

    /// The model's presets (none by default).
    fn presets() -> Vec<Preset> {
        Vec::new()
    }

    /// The preset the state is, if it is one.
    fn preset_of(_state: &Self::State) -> Option<&'static str> {
        None
    }

    /// The preset `key` applied to the state.
    fn apply_preset(_state: &mut Self::State, key: &str) -> Result<(), String> {
        Err(format!("preset: '{}' is not a preset", qcar_sim::params::shortened(key)))
    }

    /// Writes the state's link pairs: every value the page shows (not only those that differ
    /// from a default: a link must mean the same car after a release changes a default).
    fn write_link(state: &Self::State, out: &mut Pairs);

    /// The state a link's pairs ask for (the shared keys already taken out), a notice in
    /// `notices` per bad value (see [`link`] for their style). Unknown keys are ignored.
    fn read_link(pairs: &[(String, String)], notices: &mut Vec<String>) -> Self::State;

    /// Writes the baseline's pairs (the codec adds `b.`).
    fn write_pinned(pinned: &Self::Pinned, out: &mut Pairs);

    /// The baseline the `b.` pairs ask for (their prefix taken off): `None` when no known key
    /// is among them.
    fn read_pinned(pairs: &[(String, String)], notices: &mut Vec<String>) -> Option<Self::Pinned>;

    /// The model's controls (the chrome puts them in the parameters' frame); `shows` says which
    /// an embed lists.
    fn controls(page: &PageState<Self>, act: &Callback<Self::Action>, shows: &Shows<Self>) -> Html;

    /// The printed handout's paragraphs: every value the figures show, in words.
    fn summary(page: &PageState<Self>) -> Vec<String>;

    /// What `panel` reads of the page.
    fn reads(panel: Self::Panel, page: &PageState<Self>) -> Self::Inputs;

    /// The panel made from what it reads (a component of the model's, which computes its
    /// results in its own hooks).
    fn view(panel: Self::Panel, inputs: &Self::Inputs, act: &Callback<Self::Action>) -> Html;

    /// Whether the panel is at the top of the page (it guesses it is seen before the observer
    /// says).
    fn top(panel: Self::Panel) -> bool {
        panel.index() < 3
    }

    /// The panel's height (CSS px) on a wide screen: its placeholder's before it is computed,
    /// an embed's iframe before the resize script hears its height.
    fn height_px(panel: Self::Panel) -> u32;
}

/// Everything a page shows.
pub struct PageState<P: Page> {
    /// The model's state.
    pub model: P::State,
    /// The pinned baseline, drawn beside the current design.
    pub baseline: Option<P::Pinned>,
    /// The last message for the user (a refused value, a bad link); cleared by the next
    /// accepted action.
    pub notice: Option<String>,
    /// The panels folded to their heading.
    pub folds: Folds,
}

impl<P: Page> Clone for PageState<P> {
    fn clone(&self) -> Self {
        Self {
            model: self.model.clone(),
            baseline: self.baseline.clone(),
            notice: self.notice.clone(),
            folds: self.folds,
        }
    }
}

impl<P: Page> PartialEq for PageState<P> {
    fn eq(&self, o: &Self) -> bool {
        self.model == o.model && self.baseline == o.baseline && self.notice == o.notice && self.folds == o.folds
    }
}

impl<P: Page> std::fmt::Debug for PageState<P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PageState")
            .field("model", &self.model)
            .field("baseline", &self.baseline)
            .field("notice", &self.notice)
            .field("folds", &self.folds)
            .finish()
    }
}

impl<P: Page> Default for PageState<P> {
    fn default() -> Self {
        Self { model: P::State::default(), baseline: None, notice: None, folds: Folds::default() }
    }
}

impl<P: Page> PageState<P> {
    /// The page as a link writes it (no notice).
    pub fn linked(&self) -> Self {
        Self { notice: None, ..self.clone() }
    }
}

/// What the user did: to the model, or with the page's tools.
pub enum PageAction<P: Page> {
    /// An action of the model's.
    Model(P::Action),
    /// Fold the panel at this place in `Panel::ALL` to its heading, or show it again.
    Fold(usize),
    /// Keep the current design as the baseline.
    Pin,
    /// Drop the baseline.
    Unpin,
    /// Back to the defaults (the folded panels stay folded: a view of the page, not the car).
    Reset,
    /// A preset, by key.
    Preset(String),
    /// A whole state put in place (an exercise's car as handed out, or changed).
    Load(Box<PageState<P>>),
}

/// One step of any page's reducer: on a refusal the state stays as it was and its notice says
/// why; an accepted action clears the notice.
pub fn reduce<P: Page>(state: &PageState<P>, action: PageAction<P>) -> PageState<P> {
    let mut next = state.clone();
    let done = match action {
        PageAction::Model(a) => P::apply(&mut next.model, a),
        PageAction::Fold(i) => {
            next.folds = next.folds.toggled(i);
            Ok(())
        }
        PageAction::Pin => {
            next.baseline = Some(P::pin(&next.model));
            Ok(())
        }
        PageAction::Unpin => {
            next.baseline = None;
            Ok(())
        }
        PageAction::Reset => {
            next = PageState { folds: state.folds, ..PageState::default() };
            Ok(())
        }
        PageAction::Preset(key) => P::apply_preset(&mut next.model, &key),
        PageAction::Load(page) => {
            next = *page;
            Ok(())
        }
    };
    match done {
        Ok(()) => next.notice = None,
        Err(msg) => {
            next = state.clone();
            next.notice = Some(msg);
        }
    }
    next
}

impl<P: Page> Reducible for PageState<P> {
    type Action = PageAction<P>;

    fn reduce(self: Rc<Self>, action: PageAction<P>) -> Rc<Self> {
        Rc::new(reduce(&self, action))
    }
}

/// Which controls a page shows: all of them, or in an embed those its link lists
/// (`controls=`); never a value an exercise hides.
pub struct Shows<P: Page> {
    /// The panel embedded alone, if any.
    pub embed: Option<P::Panel>,
    /// The controls an embed lists (`None`: every one).
    pub listed: Option<Vec<String>>,
    /// The keys an exercise hides.
    pub hidden: Vec<&'static str>,
}

impl<P: Page> Default for Shows<P> {
    fn default() -> Self {
        Self { embed: None, listed: None, hidden: Vec::new() }
    }
}

impl<P: Page> Shows<P> {
    /// Whether the control of `key` is shown.
    pub fn shows(&self, key: &str) -> bool {
        !self.hidden.contains(&key) && self.listed.as_ref().is_none_or(|l| l.iter().any(|k| k == key))
    }

    /// Whether an embed lists its controls.
    pub fn is_listed(&self) -> bool {
        self.listed.is_some()
    }
}
