//! The full car's state and what the user can do to it: the car (every value a row of the full
//! car's table, set through the model's own setter), the bump test (its side among them), the
//! random road's class and coherence, the seat, and the view choices. A refused value is named
//! with its range and the state kept. Pure Rust, no DOM: tested natively.

use qcar_sim::full_car::linear::{SEAT_X, SEAT_Y, check_seat};
use qcar_sim::full_car::{Coherence, FullCarBumpInput, FullCarOutput, Input, Side};
use qcar_sim::half_car::Axle;
use qcar_sim::iso8608::RoadClass;
use qcar_sim::{BumpParam, BumpShape, Model};

use crate::components::param_slider::Entered;

/// What the frequency-response chart shows: the body's three motions, or one output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrfView {
    /// Heave, pitch and roll together.
    Body,
    /// One output.
    Output(FullCarOutput),
}

impl FrfView {
    /// Every view, in menu order.
    pub fn all() -> Vec<FrfView> {
        let mut v = vec![FrfView::Body];
        v.extend(FullCarOutput::ALL.map(FrfView::Output));
        v
    }

    /// Its link key (`frf=`).
    pub fn key(self) -> &'static str {
        match self {
            FrfView::Body => "body",
            FrfView::Output(o) => o.key(),
        }
    }

    /// The view of a key.
    pub fn from_key(key: &str) -> Option<FrfView> {
        Self::all().into_iter().find(|v| v.key() == key)
    }

    /// In words.
    pub fn label(self) -> &'static str {
        match self {
            FrfView::Body => "Heave, pitch and roll",
            FrfView::Output(o) => o.label(),
        }
    }

    /// The outputs drawn.
    pub fn keys(self) -> Vec<&'static str> {
        match self {
            FrfView::Body => {
                [FullCarOutput::Heave, FullCarOutput::Pitch, FullCarOutput::Roll].map(FullCarOutput::key).to_vec()
            }
            FrfView::Output(o) => vec![o.key()],
        }
    }
}

/// The full car's page state.
#[derive(Debug, Clone, PartialEq)]
pub struct FullCarState {
    /// The car and the bump test (the car's `side`: which wheels meet the bump).
    pub input: FullCarBumpInput,
    /// The seat (x, y) on the body, m.
    pub seat: (f64, f64),
    /// The random road's class.
    pub class: RoadClass,
    /// The two tracks' coherence.
    pub coherence: Coherence,
    /// The frequency response's road input.
    pub frf_input: Input,
    /// What the frequency-response chart shows.
    pub frf: FrfView,
    /// The bump chart's key.
    pub chart: &'static str,
}

impl Default for FullCarState {
    fn default() -> Self {
        Self {
            input: FullCarBumpInput::default(),
            seat: (SEAT_X.default, SEAT_Y.default),
            class: RoadClass::C,
            coherence: Coherence::Isotropic,
            frf_input: Input::InPhase,
            frf: FrfView::Body,
            chart: qcar_plot::full_car::BUMP_CHARTS[0].key,
        }
    }
}

impl FullCarState {
    /// The road and seat the bars' trade is judged on.
    pub fn trade_road(&self) -> qcar_sim::full_car::bars::TradeRoad {
        qcar_sim::full_car::bars::TradeRoad { class: self.class, coherence: self.coherence, seat: self.seat }
    }
}

/// What the user can do.
#[derive(Debug, Clone, PartialEq)]
pub enum FullCarAction {
    /// A row of the car's table, by key.
    Set(&'static str, Entered),
    /// A bump-test row.
    SetBump(BumpParam, Entered),
    /// The seat's x (`true`) or y.
    SetSeat(bool, Entered),
    /// The bump's shape.
    SetShape(BumpShape),
    /// Which wheels meet the bump.
    SetSide(Side),
    /// An axle's two-stage damper on or off.
    SetTwoStage(Axle, bool),
    /// An axle's stops on or off.
    SetStops(Axle, bool),
    /// The random road's class.
    SetClass(RoadClass),
    /// The tracks' coherence.
    SetCoherence(Coherence),
    /// The frequency response's input.
    SetInput(Input),
    /// The frequency response's view.
    SetFrf(FrfView),
    /// The bump chart.
    SetChart(&'static str),
}

/// Applies `action`; a refused value leaves the state as it was and says why.
pub fn apply(state: &mut FullCarState, action: FullCarAction) -> Result<(), String> {
    let car = &mut state.input.car;
    match action {
        FullCarAction::Set(key, value) => {
            let mut next = *car;
            Model::set(&mut next, key, value?).map_err(|e| e.to_string())?;
            Model::validate(&next).map_err(|e| e.to_string())?;
            // The seat stays on the body (a shorter wheelbase or track moves it to its edge).
            let seat = clamp_seat(&next, state.seat);
            *car = next;
            state.seat = seat;
        }
        FullCarAction::SetBump(p, value) => state.input.set(p, value?).map_err(|e| e.to_string())?,
        FullCarAction::SetSeat(x, value) => {
            let v = value?;
            let spec = if x { &SEAT_X } else { &SEAT_Y };
            let v = spec.check(v).map_err(|e| e.to_string())?;
            let next = if x { (v, state.seat.1) } else { (state.seat.0, v) };
            state.seat = check_seat(car, next)?;
        }
        FullCarAction::SetShape(s) => state.input.road.shape = s,
        FullCarAction::SetSide(s) => car.side = s,
        FullCarAction::SetTwoStage(a, on) => car.corner_mut(a).set_two_stage(on),
        FullCarAction::SetStops(a, on) => car.corner_mut(a).set_stops(on),
        FullCarAction::SetClass(c) => state.class = c,
        FullCarAction::SetCoherence(c) => state.coherence = c,
        FullCarAction::SetInput(i) => state.frf_input = i,
        FullCarAction::SetFrf(v) => state.frf = v,
        FullCarAction::SetChart(c) => state.chart = c,
    }
    Ok(())
}

/// The seat moved onto the body of `car` if it is off it.
fn clamp_seat(car: &qcar_sim::full_car::FullCar, (x, y): (f64, f64)) -> (f64, f64) {
    let half = 0.5 * car.track_front_m.max(car.track_rear_m);
    (x.clamp(-car.cg_to_rear_m, car.cg_to_front_m), y.clamp(-half, half))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::page::{PageAction, PageState, reduce};

    type Page = PageState<super::super::FullCarPage>;

    #[test]
    fn a_value_is_set_through_the_table_and_a_refused_one_keeps_the_car() {
        let act = |s: &Page, a| reduce(s, PageAction::Model(a));
        let one = act(&Page::default(), FullCarAction::Set("arb-front", Ok(30_000.0)));
        assert_eq!(one.model.input.car.arb_front_n_m_per_rad, 30_000.0);
        let bad = act(&one, FullCarAction::Set("ix", Ok(-1.0)));
        assert_eq!(bad.model, one.model);
        assert!(
            bad.notice.as_deref().is_some_and(|m| m.contains("ix") && m.contains("10 to 50000")),
            "{:?}",
            bad.notice
        );
        let off = act(&one, FullCarAction::SetSeat(false, Ok(1.4)));
        assert!(off.notice.as_deref().is_some_and(|m| m.contains("seat-y")), "{:?}", off.notice);
        let narrow = act(&one, FullCarAction::Set("track-front", Ok(0.6)));
        let narrow = act(&narrow, FullCarAction::Set("track-rear", Ok(0.6)));
        assert!(narrow.model.seat.1 <= 0.3, "the seat kept on the body: {:?}", narrow.model.seat);
        let left = act(&one, FullCarAction::SetSide(Side::Left));
        assert_eq!(left.model.input.car.side, Side::Left);
    }
}
