//! The seat car's state and what the user can do to it: the car with its seat and occupant
//! (every value a row of the seat car's table, set through the model's own setter), the
//! occupant's model (rigid, Giacomin's one-mass body, or a table), the bump test, the random
//! road's class and the view choices. A refused value is named with its range and the state
//! kept. Pure Rust, no DOM: tested natively.

use qcar_sim::iso8608::RoadClass;
use qcar_sim::seat::{Lumped, OccupantKind, SeatBumpInput, SeatOutput};
use qcar_sim::{BumpParam, BumpShape, Model};

use crate::components::param_slider::Entered;

/// What the frequency-response panel shows: the transmissibilities (with ISO 5982's target) or
/// one output of the car per unit road height.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrfView {
    /// |a_seat/a_floor|, the STHT and ISO 5982's.
    Transmissibility,
    /// One output.
    Output(SeatOutput),
}

impl FrfView {
    /// Every view, in menu order.
    pub fn all() -> Vec<FrfView> {
        let mut v = vec![FrfView::Transmissibility];
        v.extend(SeatOutput::ALL.map(FrfView::Output));
        v
    }

    /// Its link key.
    pub fn key(self) -> &'static str {
        match self {
            FrfView::Transmissibility => "transmissibility",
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
            FrfView::Transmissibility => "Transmissibility: seat / floor, head / seat, ISO 5982",
            FrfView::Output(SeatOutput::FloorAccel) => "Floor acceleration z̈s / z0",
            FrfView::Output(SeatOutput::SeatAccel) => "Seat acceleration z̈t / z0",
            FrfView::Output(SeatOutput::HeadAccel) => "Head acceleration / z0",
            FrfView::Output(SeatOutput::SeatTravel) => "Seat travel (zt − zs) / z0",
            FrfView::Output(SeatOutput::Travel) => "Suspension travel (zs − zu) / z0",
            FrfView::Output(SeatOutput::TireForce) => "Tire force / z0",
        }
    }
}

/// The seat car's own state, all of it in the link.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatState {
    /// The bump test: the car with its seat and occupant, the bump, the speed (the random
    /// road's too).
    pub input: SeatBumpInput,
    /// The random road's class.
    pub class: RoadClass,
    /// The bump panel's chart (a key of `qcar_plot::seat::BUMP_CHARTS`).
    pub chart: &'static str,
    /// The frequency response's view.
    pub frf: FrfView,
}

impl Default for SeatState {
    fn default() -> Self {
        Self {
            input: SeatBumpInput::default(),
            class: RoadClass::C,
            chart: qcar_plot::seat::BUMP_CHARTS[0].key,
            frf: FrfView::Transmissibility,
        }
    }
}

/// What the user did.
#[derive(Debug, Clone, PartialEq)]
pub enum SeatAction {
    /// A row of the car's table, by key.
    Set(&'static str, Entered),
    /// A bump-test parameter: height, length, speed, simulated time.
    SetBump(BumpParam, Entered),
    /// The bump's shape.
    SetShape(BumpShape),
    /// The occupant's named model (rigid or Giacomin's body).
    SetOccupant(OccupantKind),
    /// A lumped occupant from a table (its JSON text, as `qcar seat --occupant-file` reads it).
    SetTable(String),
    /// The corner's two-stage damper on (its slopes at Cr and Cc) or off.
    SetTwoStage(bool),
    /// The corner's bump and rebound stops on (at the table's gaps) or off.
    SetStops(bool),
    /// The seat's end stops on (at the table's gaps) or off.
    SetSeatStops(bool),
    /// The random road's class.
    SetClass(RoadClass),
    /// The bump panel's chart.
    SetChart(&'static str),
    /// The frequency response's view.
    SetFrf(FrfView),
}

/// Applies one action; `Err` names the field and its range, the state unchanged.
pub fn apply(state: &mut SeatState, action: SeatAction) -> Result<(), String> {
    let car = &mut state.input.car;
    match action {
        SeatAction::Set(key, value) => {
            let mut next = *car;
            next.set(key, value?).map_err(|e| e.to_string())?;
            Model::validate(&next).map_err(|e| e.to_string())?;
            *car = next;
        }
        SeatAction::SetBump(p, value) => state.input.set(p, value?).map_err(|e| e.to_string())?,
        SeatAction::SetShape(s) => state.input.road.shape = s,
        SeatAction::SetOccupant(k) => car.occupant = k,
        SeatAction::SetTable(text) => {
            car.table = Lumped::from_json(&text)?;
            car.occupant = OccupantKind::Table;
        }
        SeatAction::SetTwoStage(on) => {
            let mut corner = car.car.corner();
            corner.set_two_stage(on);
            car.car.suspension = corner.suspension;
        }
        SeatAction::SetStops(on) => {
            let mut corner = car.car.corner();
            corner.set_stops(on);
            car.car.suspension = corner.suspension;
        }
        SeatAction::SetSeatStops(on) => car.seat.set_stops(on),
        SeatAction::SetClass(c) => state.class = c,
        SeatAction::SetChart(c) => state.chart = c,
        SeatAction::SetFrf(v) => state.frf = v,
    }
    Ok(())
}

/// An occupant table as the link and the text box write it (the occupant file's JSON).
pub fn table_text(l: &Lumped) -> String {
    let links: Vec<String> = l
        .links()
        .iter()
        .map(|k| format!("[{},{},{},{}]", k.i, k.j.map_or(-1, |j| j as i64), k.k_n_per_m, k.c_n_s_per_m))
        .collect();
    let masses: Vec<String> = l.masses().iter().map(|m| format!("{m}")).collect();
    format!(r#"{{"masses_kg":[{}],"links":[{}],"rigid_kg":{}}}"#, masses.join(","), links.join(","), l.rigid_kg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::page::{PageAction, PageState, reduce};

    type Page = PageState<super::super::SeatPage>;

    #[test]
    fn a_value_is_set_through_the_table_and_a_refused_one_keeps_the_car() {
        let act = |s: &Page, a| reduce(s, PageAction::Model(a));
        let one = act(&Page::default(), SeatAction::Set("seat-ks", Ok(30_000.0)));
        assert_eq!(one.model.input.car.seat.spring_n_per_m, 30_000.0);
        let bad = act(&one, SeatAction::Set("seat-mass", Ok(-1.0)));
        assert_eq!(bad.model, one.model);
        let msg = bad.notice.clone().expect("a message");
        assert!(msg.contains("seat-mass") && msg.contains("1 to 100"), "{msg}");
        let nan = act(&one, SeatAction::Set("seat-cs", Ok(f64::NAN)));
        assert!(nan.notice.as_deref().is_some_and(|m| m.contains("seat-cs")), "{:?}", nan.notice);
        let table = act(&one, SeatAction::SetTable(r#"{"masses_kg": [30], "links": [[0, -2, 1, 1]]}"#.into()));
        assert!(table.notice.as_deref().is_some_and(|m| m.contains("links[0] j = -2")), "{:?}", table.notice);
        assert_eq!(table.model, one.model);
    }

    #[test]
    fn a_table_round_trips_its_text() {
        let l = Lumped::from_json(
            r#"{"masses_kg": [40, 6], "links": [[0, -1, 45000, 1000], [1, 0, 90000, 400]], "rigid_kg": 25}"#,
        )
        .expect("reads");
        assert_eq!(Lumped::from_json(&table_text(&l)), Ok(l));
    }

    #[test]
    fn the_stops_and_the_two_stage_damper_switch_on_at_the_tables_values() {
        let mut s = SeatState::default();
        apply(&mut s, SeatAction::SetSeatStops(true)).expect("on");
        assert_eq!(s.input.car.seat.stop_gap_compression_m, Some(0.05));
        apply(&mut s, SeatAction::SetTwoStage(true)).expect("on");
        assert!(s.input.car.car.suspension.is_two_stage());
        apply(&mut s, SeatAction::SetStops(true)).expect("on");
        assert!(s.input.car.car.suspension.has_stops());
    }
}
