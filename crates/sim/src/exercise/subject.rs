//! What an exercise needs of a model ([`Subject`]): the car and its roads it is about (its
//! case), what can be asked of it ([`Quantity`]), what can be hidden, varied and changed (its
//! parameters by key), which panels an exercise can show and what each prints as it is, and the
//! case's link pairs. Each model states these in its own folder (`half_car::exercise`,
//! `control::exercise`, `seat::exercise`; the quarter car's is `exercise::quarter_car`); the
//! exercise itself is written once.

use crate::params::ParamSpec;
use crate::solve::SolverSettings;

/// A model an exercise can be set on.
pub trait Subject: Sized + 'static {
    /// The pairs an exercise's link starts with: the page it opens (the quarter car's:
    /// `model=exercise`; another model's: its `model=` and `exercise=1`).
    const LINK: &'static [(&'static str, &'static str)];

    /// The car and the roads an exercise is about.
    type Case: Clone + PartialEq + std::fmt::Debug;

    /// What can be asked.
    type Quantity: Quantity<Self>;

    /// The parameters a key names, with the key as the model spells it: a parameter's own key,
    /// or one standing for several (the quarter car's `cs`: both damper coefficients); `None`
    /// for any other key.
    fn params(key: &str) -> Option<(&'static str, &'static [&'static str])>;

    /// The parameters an exercise can hide, each by its own key (an author's check boxes).
    fn hideable() -> Vec<&'static str>;

    /// The keys [`Subject::params`] takes, as a message lists them.
    fn param_keys() -> String;

    /// A parameter's row (its unit, symbol and range).
    fn spec(key: &str) -> Option<&'static ParamSpec>;

    /// A parameter's value in the case.
    fn get(case: &Self::Case, key: &str) -> f64;

    /// Sets a parameter, checked by its row and the model (the model's message on refusal).
    fn set(case: &mut Self::Case, key: &str, value: f64) -> Result<(), String>;

    /// A key in words, never naming its value (it may be hidden): "Cr", "the damper (Cc and Cr)".
    fn words(key: &str) -> String {
        let params = Self::params(key).map_or(&[][..], |(_, p)| p);
        let symbols: Vec<&str> = params.iter().filter_map(|k| Self::spec(k)).map(|s| s.symbol).collect();
        symbols.join(" and ")
    }

    /// The panels an exercise can show, in page order (the page's panel keys).
    fn panels() -> &'static [&'static str];

    /// The parameters a panel prints or plots as they are (it is left out while one is hidden).
    fn prints(panel: &str) -> &'static [&'static str];

    /// The case's pairs as the page writes them.
    fn case_pairs(case: &Self::Case) -> Vec<(String, String)>;
}

/// A figure a panel prints ([`Quantity::printed`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Printed {
    /// The panel's key.
    pub panel: &'static str,
    /// The figure in the question's unit.
    pub value: f64,
    /// The figure as the panel prints it ("ω1 = 8.65257 rad/s").
    pub text: String,
}

/// A quantity an exercise asks for.
pub trait Quantity<S: Subject>: Copy + Eq + std::fmt::Debug + 'static {
    /// Every quantity, in the order the authoring lists show them.
    fn all() -> Vec<Self>;

    /// Its key in a link and on the command line.
    fn key(self) -> &'static str;

    /// The quantity of a key.
    fn from_key(key: &str) -> Option<Self> {
        Self::all().into_iter().find(|q| q.key() == key)
    }

    /// What the question asks, for people.
    fn label(self) -> String;

    /// The unit the answer is typed in ("" for a ratio).
    fn unit(self) -> &'static str;

    /// The panel that shows it (`params`: its slider).
    fn panel(self) -> &'static str;

    /// Other panels that print it too (a design map's legend).
    fn also_shown_in(self) -> &'static [&'static str] {
        &[]
    }

    /// Other figures the panels print that are this quantity in another unit or near it (the
    /// equations' ω, a resonance of the frequency response beside an undamped frequency), each
    /// in the question's unit, with the answer they are compared with: an exercise warns where a
    /// shown one is within the question's tolerance of it. (The answer comes with them, so that
    /// the check needs none of the runs [`Quantity::value`] may make.)
    fn printed(self, _case: &S::Case) -> Option<(f64, Vec<Printed>)> {
        None
    }

    /// The working shown with the answer: where the page shows it and what gives it.
    fn working(self) -> &'static str;

    /// The parameters whose sliders show it as it is (a parameter's own key; none for a
    /// computed quantity): its answer is on screen unless all of them are hidden.
    fn params(self) -> &'static [&'static str] {
        &[]
    }

    /// Its value for the case, in its unit; a message where the model has none.
    fn value(self, case: &S::Case, settings: &SolverSettings) -> Result<f64, String>;
}
