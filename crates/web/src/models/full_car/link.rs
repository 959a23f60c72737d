//! The full car's link keys (the shared ones, `page::link`): every value of its table under the
//! CLI's flag name (`mass`, `ix`, `iy`, `a`, `b`, `track-front`, `arb-front`, `ks-front`,
//! `cr-rear`, …; the two-stage damper's and the stops' only where fitted), `side`, the seat
//! (`seat-x`, `seat-y`), the bump test's (`shape`, `height`, `length`, `speed`, `duration`) and
//! the view (`class`, `coherence`, `input`, `frf`, `chart`). The baseline is a car: `b.` + its
//! table's keys.

use qcar_sim::full_car::linear::{SEAT_X, SEAT_Y};
use qcar_sim::full_car::{Coherence, FullCar, Input, Side};
use qcar_sim::{BumpParam, BumpShape};

use super::state::{FrfView, FullCarAction, FullCarState, apply};
use crate::page::Pairs;
use crate::page::link::{Read, choice, exact, number, put, read_each, refused, road_class};

fn car_pairs(car: &FullCar, out: &mut Pairs) {
    for (k, v) in car.active_params() {
        put(out, k, exact(v));
    }
}

/// Writes every value of the state.
pub fn write(s: &FullCarState, out: &mut Pairs) {
    car_pairs(&s.input.car, out);
    put(out, "side", s.input.car.side.key());
    put(out, SEAT_X.key, exact(s.seat.0));
    put(out, SEAT_Y.key, exact(s.seat.1));
    put(out, "shape", s.input.road.shape.key());
    for p in BumpParam::ALL {
        put(out, p.spec().key, exact(s.input.value(p)));
    }
    put(out, "class", s.class.key());
    put(out, "coherence", s.coherence.key());
    put(out, "input", s.frf_input.key());
    put(out, "frf", s.frf.key());
    put(out, "chart", s.chart);
}

fn car_action(k: &str, v: &str) -> Option<Result<FullCarAction, String>> {
    qcar_sim::model::param::<FullCar>(k).map(|spec| number(spec, v).map(|x| FullCarAction::Set(spec.key, Ok(x))))
}

fn applied(s: &mut FullCarState, k: &str, v: &str, a: Result<FullCarAction, String>) -> Read {
    match a.and_then(|a| apply(s, a)) {
        Ok(()) => Read::Done,
        Err(m) if m.starts_with("URL parameter") => Read::Bad(m),
        Err(m) => Read::Bad(refused(k, v, &m)),
    }
}

/// Reads the state of a link's pairs; a bad value is named in `notices` and its default kept.
pub fn read(pairs: &[(String, String)], notices: &mut Vec<String>) -> FullCarState {
    let mut s = FullCarState::default();
    // The seat applies after the car (whose size bounds it), wherever it is in the link.
    let mut seat: Vec<(String, String)> = Vec::new();
    read_each(pairs, notices, |k, v| {
        if let Some(a) = car_action(k, v) {
            return applied(&mut s, k, v, a);
        }
        if k == SEAT_X.key || k == SEAT_Y.key {
            seat.push((k.to_string(), v.to_string()));
            return Read::Done;
        }
        if let Some(p) = BumpParam::from_key(k) {
            return match number(p.spec(), v) {
                Ok(x) => apply(&mut s, FullCarAction::SetBump(p, Ok(x))).into(),
                Err(m) => Read::Bad(m),
            };
        }
        let action = match k {
            "side" => choice(k, v, &Side::ALL.map(Side::key), Side::from_key).map(FullCarAction::SetSide),
            "shape" => BumpShape::from_key(v).map(FullCarAction::SetShape).map_err(|e| refused(k, v, &e.to_string())),
            "class" => road_class(v).map(FullCarAction::SetClass),
            "coherence" => {
                choice(k, v, &Coherence::ALL.map(Coherence::key), Coherence::from_key).map(FullCarAction::SetCoherence)
            }
            "input" => choice(k, v, &Input::ALL.map(Input::key), Input::from_key).map(FullCarAction::SetInput),
            "frf" => {
                let keys: Vec<&str> = FrfView::all().into_iter().map(FrfView::key).collect();
                choice(k, v, &keys, FrfView::from_key).map(FullCarAction::SetFrf)
            }
            "chart" => {
                let keys: Vec<&str> = qcar_plot::full_car::BUMP_CHARTS.iter().map(|c| c.key).collect();
                choice(k, v, &keys, |x| qcar_plot::chart_of(&qcar_plot::full_car::BUMP_CHARTS, x).map(|c| c.key))
                    .map(FullCarAction::SetChart)
            }
            _ => return Read::Unknown,
        };
        match action {
            Ok(a) => apply(&mut s, a).into(),
            Err(m) => Read::Bad(m),
        }
    });
    for (k, v) in seat {
        let spec = if k == SEAT_X.key { &SEAT_X } else { &SEAT_Y };
        let a = number(spec, &v).map(|x| FullCarAction::SetSeat(k == SEAT_X.key, Ok(x)));
        if let Read::Bad(m) = applied(&mut s, &k, &v, a) {
            notices.push(m);
        }
    }
    s
}

/// Writes the pinned car.
pub fn write_pinned(car: &FullCar, out: &mut Pairs) {
    car_pairs(car, out);
}

/// Reads a pinned car (`None` when the link pins none).
pub fn read_pinned(pairs: &[(String, String)], notices: &mut Vec<String>) -> Option<FullCar> {
    let mut s: Option<FullCarState> = None;
    read_each(pairs, notices, |k, v| {
        let Some(a) = car_action(k, v) else { return Read::Unknown };
        applied(s.get_or_insert_with(FullCarState::default), k, v, a)
    });
    s.map(|s| s.input.car)
}

#[cfg(test)]
mod tests {
    use super::super::FullCarPage;
    use super::*;
    use crate::page::link::{decode, encode};
    use crate::page::{PageAction, PageState, reduce};

    type Page = PageState<FullCarPage>;

    #[test]
    fn a_link_round_trips_the_state_writing_every_value() {
        let mut s = Page::default();
        apply(&mut s.model, FullCarAction::Set("arb-front", Ok(25_000.0))).expect("in range");
        apply(&mut s.model, FullCarAction::SetSide(Side::Right)).expect("a side");
        apply(&mut s.model, FullCarAction::SetSeat(true, Ok(-0.4))).expect("on the body");
        apply(&mut s.model, FullCarAction::SetCoherence(Coherence::Independent)).expect("a coherence");
        apply(&mut s.model, FullCarAction::SetInput(Input::AntiPhase)).expect("an input");
        s.model.frf = FrfView::from_key("travel_fl").expect("a view");
        s = reduce(&s, PageAction::Pin);
        apply(&mut s.model, FullCarAction::Set("ks-rear", Ok(25_000.0))).expect("in range");
        let q = encode(&s, None);
        assert!(q.starts_with("model=full-car&"), "{q}");
        for needle in [
            "arb-front=25000",
            "side=right",
            "seat-x=-0.4",
            "coherence=independent",
            "input=anti-phase",
            "frf=travel_fl",
            "b.ks-rear=19000",
            "ks-rear=25000",
        ] {
            assert!(q.contains(needle), "{needle} in {q}");
        }
        let (back, _, notices) = decode::<FullCarPage>(&q);
        assert_eq!((back, notices), (s, vec![]));
    }

    #[test]
    fn bad_values_name_the_key_and_its_range() {
        let (s, _, notices) =
            decode::<FullCarPage>("model=full-car&ix=-5&side=up&coherence=x&seat-y=9&frf=nope&arb-rear=abc");
        assert_eq!(s.model, FullCarState::default());
        let all = notices.join(" | ");
        for needle in [
            "ix=-5",
            "side=up: allowed both, left, right",
            "coherence=x: allowed isotropic",
            "seat-y=9",
            "frf=nope",
            "arb-rear=abc",
        ] {
            assert!(all.contains(needle), "{needle} in {all}");
        }
    }
}
