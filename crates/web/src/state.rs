//! App state as a Yew `Reducible`: the car, and the last rejected input (if any).
//!
//! Input is validated here, once, against the parameter table. A rejected value leaves the car
//! (and so every result) as it was, and sets a notice naming the field and its range.

use std::rc::Rc;

use qcar_sim::{CarParam, QuarterCar};
use yew::Reducible;

/// Everything the page shows is derived from this.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AppState {
    /// The current, always valid, parameters.
    pub car: QuarterCar,
    /// The message of the last rejected input, cleared by the next accepted one.
    pub notice: Option<String>,
}

/// What the user did.
#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    /// A parameter value arrived from a slider or a number box (text is parsed at the edge;
    /// `Err` carries text that did not parse).
    Set(CarParam, Result<f64, String>),
    /// Back to the report car.
    Reset,
}

impl Reducible for AppState {
    type Action = Action;

    fn reduce(self: Rc<Self>, action: Action) -> Rc<Self> {
        match action {
            Action::Reset => Rc::new(AppState::default()),
            Action::Set(p, value) => {
                let checked = match value {
                    Ok(v) => p.spec().check(v),
                    Err(text) => p.spec().parse(&text),
                };
                let mut car = self.car;
                match checked.and_then(|v| car.set(p, v)) {
                    Ok(()) => Rc::new(AppState { car, notice: None }),
                    Err(e) => Rc::new(AppState { car: self.car, notice: Some(e.to_string()) }),
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_input_keeps_the_last_good_car() {
        let s = Rc::new(AppState::default());
        let s = s.reduce(Action::Set(CarParam::SprungMass, Ok(300.0)));
        assert_eq!(s.car.sprung_mass_kg, 300.0);
        assert_eq!(s.notice, None);
        let s = s.reduce(Action::Set(CarParam::SprungMass, Ok(-5.0)));
        assert_eq!(s.car.sprung_mass_kg, 300.0);
        assert!(s.notice.as_deref().is_some_and(|n| n.contains("allowed 20 to 2000 kg")));
        let s = s.reduce(Action::Set(CarParam::TireRate, Err("abc".into())));
        assert!(s.notice.as_deref().is_some_and(|n| n.contains("Tire rate (kt)")));
        let s = s.reduce(Action::Reset);
        assert_eq!(*s, AppState::default());
    }
}
