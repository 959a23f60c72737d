//! The seat car's link keys (the shared ones, `page::link`): every value of its table under
//! the CLI's flag name (`ms`, `ks`, `seat-mass`, `seat-ks`, `seat-cs`, `occupant-mass`, …; the
//! two-stage damper's and the stops' only where fitted), `occupant` (rigid, giacomin, file) and
//! for a table `occupant-table` (the occupant file's JSON), the bump test's (`shape`, `height`,
//! `length`, `speed`, `duration`) and the view (`class`, `chart`, `frf`). The baseline is a car:
//! `b.` + its keys.

use qcar_sim::seat::{OccupantKind, SeatCar};
use qcar_sim::{BumpParam, BumpShape, Model};

use super::state::{FrfView, SeatAction, SeatState, apply, table_text};
use crate::page::Pairs;
use crate::page::link::{Read, choice, exact, number, put, read_each, refused, road_class};

/// Every value of the car: its table's rows (the optional ones where fitted) and its occupant.
fn car_pairs(car: &SeatCar, out: &mut Pairs) {
    for (k, v) in car.active_params() {
        put(out, k, exact(v));
    }
    put(out, "occupant", car.occupant.key());
    if car.occupant == OccupantKind::Table {
        put(out, "occupant-table", table_text(&car.table));
    }
}

/// The state's pairs.
pub fn write(s: &SeatState, out: &mut Pairs) {
    car_pairs(&s.input.car, out);
    put(out, "shape", s.input.road.shape.key());
    for p in BumpParam::ALL {
        put(out, p.spec().key, exact(s.input.value(p)));
    }
    put(out, "class", s.class.key());
    put(out, "chart", s.chart);
    put(out, "frf", s.frf.key());
}

/// A car key's action: a table row, `occupant`, `occupant-table`.
fn car_action(k: &str, v: &str) -> Option<Result<SeatAction, String>> {
    if let Some(spec) = qcar_sim::model::param::<SeatCar>(k) {
        return Some(number(spec, v).map(|x| SeatAction::Set(spec.key, Ok(x))));
    }
    match k {
        "occupant" => Some(
            choice(k, v, &OccupantKind::NAMED.map(OccupantKind::key), OccupantKind::from_key)
                .map(SeatAction::SetOccupant)
                .or_else(|e| if v == "file" { Ok(SeatAction::SetOccupant(OccupantKind::Table)) } else { Err(e) }),
        ),
        "occupant-table" => Some(Ok(SeatAction::SetTable(v.to_string()))),
        _ => None,
    }
}

/// Applies a car key's action, a refusal named as the link's notices are.
fn apply_car(s: &mut SeatState, k: &str, v: &str, a: Result<SeatAction, String>) -> Read {
    match a.and_then(|a| apply(s, a)) {
        Ok(()) => Read::Done,
        Err(m) if m.starts_with("URL parameter") => Read::Bad(m),
        Err(m) => Read::Bad(refused(k, v, &m)),
    }
}

/// The state of a link's pairs.
pub fn read(pairs: &[(String, String)], notices: &mut Vec<String>) -> SeatState {
    let mut s = SeatState::default();
    // The occupant's model applies after its table (which may come later in the link).
    let mut occupant = None;
    read_each(pairs, notices, |k, v| {
        if k == "occupant" {
            occupant = Some(v.to_string());
            return Read::Done;
        }
        if let Some(a) = car_action(k, v) {
            return apply_car(&mut s, k, v, a);
        }
        if let Some(p) = BumpParam::from_key(k) {
            return match number(p.spec(), v) {
                Ok(x) => apply(&mut s, SeatAction::SetBump(p, Ok(x))).into(),
                Err(m) => Read::Bad(m),
            };
        }
        let action = match k {
            "shape" => BumpShape::from_key(v).map(SeatAction::SetShape).map_err(|e| refused(k, v, &e.to_string())),
            "class" => road_class(v).map(SeatAction::SetClass),
            "chart" => {
                let keys: Vec<&str> = qcar_plot::seat::BUMP_CHARTS.iter().map(|c| c.key).collect();
                choice(k, v, &keys, |x| qcar_plot::chart_of(&qcar_plot::seat::BUMP_CHARTS, x).map(|c| c.key))
                    .map(SeatAction::SetChart)
            }
            "frf" => {
                let keys: Vec<&str> = FrfView::all().into_iter().map(FrfView::key).collect();
                choice(k, v, &keys, FrfView::from_key).map(SeatAction::SetFrf)
            }
            _ => return Read::Unknown,
        };
        match action {
            Ok(a) => apply(&mut s, a).into(),
            Err(m) => Read::Bad(m),
        }
    });
    if let Some(v) = occupant {
        let table = s.input.car.occupant == OccupantKind::Table;
        match car_action("occupant", &v) {
            // A file without its table: the rigid occupant stays, and says so.
            Some(Ok(SeatAction::SetOccupant(OccupantKind::Table))) if !table => {
                notices.push(refused("occupant", &v, "no occupant-table in the link; using the rigid occupant"));
            }
            Some(a) => {
                if let Read::Bad(m) = apply_car(&mut s, "occupant", &v, a) {
                    notices.push(m);
                }
            }
            None => {}
        }
    }
    s
}

/// The pinned car's pairs.
pub fn write_pinned(car: &SeatCar, out: &mut Pairs) {
    car_pairs(car, out);
}

/// The pinned car of the `b.` pairs: `None` unless a car key is among them; a bad value is
/// named and that key's default kept.
pub fn read_pinned(pairs: &[(String, String)], notices: &mut Vec<String>) -> Option<SeatCar> {
    let mut s: Option<SeatState> = None;
    let mut occupant = None;
    read_each(pairs, notices, |k, v| {
        if k == "occupant" {
            occupant = Some(v.to_string());
            return Read::Done;
        }
        let Some(a) = car_action(k, v) else { return Read::Unknown };
        apply_car(s.get_or_insert_with(SeatState::default), k, v, a)
    });
    if let (Some(v), Some(st)) = (occupant, s.as_mut())
        && let Some(Ok(SeatAction::SetOccupant(kind))) = car_action("occupant", &v)
        && (kind != OccupantKind::Table || st.input.car.occupant == OccupantKind::Table)
    {
        st.input.car.occupant = kind;
    }
    s.map(|s| s.input.car)
}

#[cfg(test)]
mod tests {
    use super::super::SeatPage;
    use super::*;
    use crate::page::link::{decode, encode};
    use crate::page::{PageAction, PageState, reduce};

    type Page = PageState<SeatPage>;

    #[test]
    fn a_link_round_trips_the_state_writing_every_value() {
        let mut s = Page::default();
        apply(&mut s.model, SeatAction::Set("seat-ks", Ok(12_345.0))).expect("in range");
        apply(&mut s.model, SeatAction::SetSeatStops(true)).expect("on");
        apply(&mut s.model, SeatAction::SetShape(BumpShape::Pothole)).expect("a shape");
        apply(&mut s.model, SeatAction::SetOccupant(OccupantKind::Giacomin)).expect("a model");
        s.model.chart = "seat-travel";
        s.model.frf = FrfView::Output(qcar_sim::seat::SeatOutput::HeadAccel);
        let q = encode(&s, None);
        assert!(q.starts_with("model=seat&"), "{q}");
        for needle in [
            "seat-ks=12345",
            "seat-stop-gap-compression=0.05",
            "occupant=giacomin",
            "shape=pothole",
            "ms=240",
            "chart=seat-travel",
            "frf=head_accel",
        ] {
            assert!(q.contains(needle), "{needle} in {q}");
        }
        let (back, _, notices) = decode::<SeatPage>(&q);
        assert_eq!((back, notices), (s, vec![]));
    }

    #[test]
    fn a_table_travels_in_the_link_and_a_pinned_car_under_b() {
        let mut s = Page::default();
        let text = r#"{"masses_kg": [40, 6], "links": [[0, -1, 45000, 1000], [1, 0, 90000, 400]], "rigid_kg": 25}"#;
        apply(&mut s.model, SeatAction::SetTable(text.into())).expect("a table");
        s = reduce(&s, PageAction::Pin);
        apply(&mut s.model, SeatAction::SetOccupant(OccupantKind::Rigid)).expect("rigid");
        let q = encode(&s, None);
        assert!(q.contains("b.occupant=file") && q.contains("b.occupant-table="), "{q}");
        // The table the current car does not use is not written: the link is the car shown.
        assert!(!q.contains("&occupant-table="), "{q}");
        let (back, _, notices) = decode::<SeatPage>(&q);
        assert_eq!(notices, Vec::<String>::new());
        assert_eq!(back.baseline, s.baseline);
        assert_eq!(back.model.input.car.occupant, OccupantKind::Rigid);
        assert_eq!(back.baseline.map(|b| b.occupant), Some(OccupantKind::Table));
    }

    #[test]
    fn bad_values_name_the_key_and_its_range() {
        let (s, _, notices) = decode::<SeatPage>(
            "model=seat&seat-ks=-5&occupant=boileau&occupant-table=%7B%7D&chart=nope&frf=x&shape=round&class=Q&occupant-mass=abc",
        );
        assert_eq!(s.model, SeatState::default());
        let all = notices.join(" | ");
        for needle in [
            "URL parameter seat-ks=-5: out of range",
            "URL parameter occupant=boileau: allowed rigid, giacomin",
            "URL parameter occupant-table={}: occupant file:",
            "URL parameter chart=nope: allowed accel",
            "URL parameter frf=x: allowed transmissibility",
            "URL parameter shape=round",
            "URL parameter class=Q: allowed A to H",
            "URL parameter occupant-mass=abc: not a number",
        ] {
            assert!(all.contains(needle), "{needle} in {all}");
        }
        let (_, _, n) = decode::<SeatPage>("model=seat&occupant=file");
        assert!(n.iter().any(|m| m.contains("no occupant-table")), "{n:?}");
    }
}
