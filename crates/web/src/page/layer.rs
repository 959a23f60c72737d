//! A page's mode: the page itself ([`Plain`]), or a mode over its panels: an exercise
//! (`crate::exercise`). A mode names the page's heading, what comes above the parameters (the
//! questions, the author's form), the panels it shows, the values it hides and the buttons it
//! adds. A mode without the page's tools ([`Mode::TOOLS`] false: an exercise) writes no link
//! back and offers nothing that could print a hidden value: no preset, link, embed code, print
//! summary or download. The mode is a type of the shell, so that a bundle carries the code of
//! its own mode only.

use yew::prelude::*;

use super::{Page, PageState, PanelKind};

/// A page's mode.
pub trait Mode<P: Page>: 'static {
    /// Whether the page offers its tools (preset, Pin, Reset, Copy link, Print, the embed code,
    /// the print summary) and keeps the address bar's link in step.
    const TOOLS: bool;

    /// The page's heading.
    fn heading(&self) -> String {
        P::HEADING.to_string()
    }

    /// What comes before the panels (beside the parameters); `page` is the page as it is, `dispatch` its reducer
    /// (`PageAction::Load` puts a whole state in place: a changed car, the car handed out).
    fn above(&self, _page: &PageState<P>, _dispatch: &UseReducerDispatcher<PageState<P>>) -> Html {
        Html::default()
    }

    /// The buttons it adds to the parameters' frame.
    fn buttons(&self, _dispatch: &UseReducerDispatcher<PageState<P>>) -> Html {
        Html::default()
    }

    /// The panels shown, in page order.
    fn panels(&self) -> Vec<P::Panel> {
        P::Panel::ALL.to_vec()
    }

    /// The parameters' keys whose values are hidden.
    fn hidden(&self) -> Vec<&'static str> {
        Vec::new()
    }

    /// The controls it locks (an exercise's prediction until it is committed; none by default).
    fn locked(&self) -> crate::components::param_slider::Locked {
        crate::components::param_slider::Locked::none()
    }

    /// The layout's class, beside the page's.
    fn class(&self) -> Option<&'static str> {
        None
    }
}

/// The page itself, with every tool.
pub struct Plain;

impl<P: Page> Mode<P> for Plain {
    const TOOLS: bool = true;
}
