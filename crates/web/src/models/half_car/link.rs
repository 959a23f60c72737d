//! The half car's link keys (the shared ones, `page::link`): every car parameter under the
//! CLI's flag name (`mass`, `iy`, `a`, `b`, `ks-front`, `cr-rear`, … from the table; the
//! two-stage damper's and the stops' only where fitted), the bump test's (`height`, `length`,
//! `speed`, `duration`), `seat`, the view (`frf`: an output key, `quarter`: the axle's quarter car
//! beside it, `chart`: a bump chart key, `class`: the random road's) and `rear-same`. The
//! baseline is a car: `b.` + its keys.

use qcar_plot::HalfCarBumpChart;
use qcar_sim::BumpParam;
use qcar_sim::half_car::{HalfCar, HalfCarOutput, SEAT_POSITION, half_car_params, param_of_key, spec_of};

use super::state::{HalfCarAction, HalfCarState, apply};
use crate::page::Pairs;
use crate::page::link::{Read, choice, exact, flag, number, put, read_each, road_class};

/// Every value of the car.
fn car_pairs(car: &HalfCar, out: &mut Pairs) {
    for (p, spec) in half_car_params() {
        if let Some(v) = car.get(*p) {
            put(out, spec.key, exact(v));
        }
    }
}

/// The state's pairs.
pub fn write(s: &HalfCarState, out: &mut Pairs) {
    car_pairs(s.car(), out);
    for p in BumpParam::ALL {
        put(out, p.spec().key, exact(s.input.value(p)));
    }
    put(out, SEAT_POSITION.key, exact(s.seat_m));
    put(out, "frf", s.output.key());
    put(out, "quarter", if s.quarter_overlay { "1" } else { "0" });
    put(out, "chart", s.chart.key());
    put(out, "class", s.class.key());
    put(out, "rear-same", if s.rear_same { "1" } else { "0" });
}

/// The state of a link's pairs.
pub fn read(pairs: &[(String, String)], notices: &mut Vec<String>) -> HalfCarState {
    let mut s = HalfCarState::default();
    let (mut seat, mut rear_same) = (None, false);
    read_each(pairs, notices, |k, v| {
        let action = if let Some(p) = param_of_key(k) {
            number(spec_of(p), v).map(|x| HalfCarAction::Set(p, Ok(x)))
        } else if let Some(p) = BumpParam::from_key(k) {
            number(p.spec(), v).map(|x| HalfCarAction::SetBump(p, Ok(x)))
        } else {
            match k {
                // The seat is checked against a and b, which may come later in the link.
                "seat" => {
                    match number(&SEAT_POSITION, v) {
                        Ok(x) => seat = Some((x, v.to_string())),
                        Err(m) => return Read::Bad(m),
                    }
                    return Read::Done;
                }
                // "Rear same" joins the axles for what the user edits afterwards: a link's
                // values are applied as given, each axle its own.
                "rear-same" => {
                    match flag(k, v) {
                        Ok(on) => rear_same = on,
                        Err(m) => return Read::Bad(m),
                    }
                    return Read::Done;
                }
                "frf" => choice(k, v, &HalfCarOutput::ALL.map(HalfCarOutput::key), HalfCarOutput::from_key)
                    .map(HalfCarAction::SetOutput),
                "chart" => choice(k, v, &HalfCarBumpChart::ALL.map(HalfCarBumpChart::key), HalfCarBumpChart::from_key)
                    .map(HalfCarAction::SetChart),
                "class" => road_class(v).map(HalfCarAction::SetClass),
                "quarter" => flag(k, v).map(HalfCarAction::SetQuarterOverlay),
                _ => return Read::Unknown,
            }
        };
        match action {
            Ok(a) => apply(&mut s, a).into(),
            Err(m) => Read::Bad(m),
        }
    });
    s.rear_same = rear_same;
    if let Some((x, text)) = seat
        && let Err(msg) = apply(&mut s, HalfCarAction::SetSeat(Ok(x)))
    {
        notices.push(crate::page::link::refused(SEAT_POSITION.key, &text, &msg));
    }
    s
}

/// The pinned car's pairs.
pub fn write_pinned(car: &HalfCar, out: &mut Pairs) {
    car_pairs(car, out);
}

/// The pinned car of the `b.` pairs: `None` unless a car key is among them; a bad value is
/// named and that key's default kept.
pub fn read_pinned(pairs: &[(String, String)], notices: &mut Vec<String>) -> Option<HalfCar> {
    let mut car: Option<HalfCar> = None;
    read_each(pairs, notices, |k, v| {
        let Some(p) = param_of_key(k) else { return Read::Unknown };
        let c = car.get_or_insert_with(HalfCar::default);
        match number(spec_of(p), v) {
            Ok(x) => c.set(p, x).map_err(|e| e.to_string()).into(),
            Err(m) => Read::Bad(m),
        }
    });
    car
}

#[cfg(test)]
mod tests {
    use super::super::HalfCarPage;
    use super::super::panels::HalfCarPanel;
    use super::*;
    use crate::page::link::{Embed, decode, encode};
    use crate::page::{PageAction, PageState, PanelKind, reduce};
    use qcar_sim::half_car::Axle;
    use qcar_sim::half_car::{CornerParam, HalfCarParam};
    use qcar_sim::iso8608::RoadClass;
    use qcar_sim::quarter_car::CarParam;

    type Page = PageState<HalfCarPage>;

    fn set(s: &mut Page, a: HalfCarAction) {
        apply(&mut s.model, a).expect("in range");
    }

    #[test]
    fn folded_panels_travel_in_the_link() {
        let mut s = Page::default();
        s = reduce(&s, PageAction::Fold(HalfCarPanel::Bump.index()));
        s = reduce(&s, PageAction::Fold(HalfCarPanel::Equations.index()));
        let q = encode(&s, None);
        assert!(q.contains("fold=equations%2Cbump"), "{q}");
        assert_eq!(decode::<HalfCarPage>(&q).0, s);
        let (back, _, notices) = decode::<HalfCarPage>("model=half-car&fold=random,tradeoff");
        assert!(back.folds.has(HalfCarPanel::Random.index()));
        assert!(
            notices.iter().any(|n| n.contains("no panel tradeoff") && n.contains("equations, modes")),
            "{notices:?}"
        );
    }

    #[test]
    fn a_pinned_car_travels_under_b_and_a_bad_value_of_it_is_named() {
        let mut s = reduce(&Page::default(), PageAction::Pin);
        let ks_front = HalfCarParam::Corner(Axle::Front, CornerParam::Car(CarParam::SpringRate));
        set(&mut s, HalfCarAction::Set(ks_front, Ok(31_000.0)));
        let q = encode(&s, None);
        assert!(q.contains("b.mass=") && q.contains("b.ks-front=") && q.contains("&ks-front=31000"), "{q}");
        assert_eq!(decode::<HalfCarPage>(&q).0.baseline, Some(HalfCar::default()), "the default car pinned comes back");
        assert_eq!(decode::<HalfCarPage>(&q).0, s);
        let (back, _, notices) = decode::<HalfCarPage>("model=half-car&b.ks-front=-3&b.nope=1");
        assert_eq!(back.baseline, Some(HalfCar::default()), "a known key pins, its bad value kept at the default");
        assert!(notices.iter().any(|n| n.contains("URL parameter b.ks-front=-3: out of range")), "{notices:?}");
        assert_eq!(decode::<HalfCarPage>("model=half-car&b.nope=1").0.baseline, None, "an unknown key pins nothing");
        let s = reduce(&s, PageAction::Unpin);
        assert!(!encode(&s, None).contains("b."));
    }

    #[test]
    fn a_link_round_trips_the_state_under_the_cli_flag_names_writing_every_value() {
        let mut s = Page::default();
        let cr_rear = HalfCarParam::Corner(Axle::Rear, CornerParam::Car(CarParam::ReboundDamping));
        set(&mut s, HalfCarAction::Set(cr_rear, Ok(2345.5)));
        set(&mut s, HalfCarAction::SetBump(BumpParam::Speed, Ok(17.25)));
        set(&mut s, HalfCarAction::SetSeat(Ok(-0.4)));
        set(&mut s, HalfCarAction::SetTwoStage(Axle::Front, true));
        s.model.output = HalfCarOutput::Pitch;
        s.model.chart = HalfCarBumpChart::Pitch;
        s.model.class = RoadClass::E;
        s.model.rear_same = true;
        s.model.quarter_overlay = true;
        let embed = Embed { panel: HalfCarPanel::Frf, controls: Some(vec!["speed".into(), "cr-rear".into()]) };
        let q = encode(&s, Some(&embed));
        assert!(q.ends_with("embed=frf&controls=speed%2Ccr-rear"), "{q}");
        assert!(q.starts_with("model=half-car&"), "{q}");
        assert!(q.contains("cr-rear=2345.5") && q.contains("speed=17.25") && q.contains("seat=-0.4"), "{q}");
        assert!(q.contains("crh-front=") && !q.contains("crh-rear="), "only a fitted damper's slopes: {q}");
        assert!(q.contains("ks-front=") && q.contains("class=E") && q.contains("quarter=1"), "every value: {q}");
        let (back, embed_back, notices) = decode::<HalfCarPage>(&q);
        assert_eq!((back, embed_back, notices), (s, Some(embed), vec![]));
    }

    #[test]
    fn an_older_link_of_only_the_changed_values_opens_the_same_car() {
        let (s, _, notices) = decode::<HalfCarPage>("model=half-car&cr-rear=2345.5&seat=-0.4&frf=pitch&class=E");
        assert_eq!(notices, Vec::<String>::new());
        let mut want = HalfCarState::default();
        apply(
            &mut want,
            HalfCarAction::Set(
                HalfCarParam::Corner(Axle::Rear, CornerParam::Car(CarParam::ReboundDamping)),
                Ok(2345.5),
            ),
        )
        .expect("in range");
        want.seat_m = -0.4;
        want.output = HalfCarOutput::Pitch;
        want.class = RoadClass::E;
        assert_eq!(s.model, want);
    }

    #[test]
    fn bad_values_name_the_key_and_its_range_and_keep_the_default() {
        let (s, embed, notices) =
            decode::<HalfCarPage>("model=half-car&ks-rear=-5&mass=abc&frf=nope&seat=9&iy=600&iy=700&embed=x&class=Q");
        let d = HalfCarState::default();
        assert_eq!(s.model.car().rear, d.car().rear);
        assert_eq!(s.model.car().mass_kg, d.car().mass_kg);
        assert_eq!(s.model.car().pitch_inertia_kg_m2, 600.0, "the first of a repeated key");
        assert_eq!(embed, None);
        let all = notices.join(" | ");
        for needle in [
            "URL parameter ks-rear=-5: out of range; using the default",
            "URL parameter mass=abc: not a number; using the default 420 kg, allowed 50 to 5000 kg",
            "URL parameter frf=nope: allowed heave",
            "URL parameter seat=9: out of range",
            "URL parameter iy is given more than once",
            "URL parameter embed=x: allowed equations, modes, frf, bump, random",
            "URL parameter class=Q: allowed A to H",
        ] {
            assert!(all.contains(needle), "{needle} in {all}");
        }
    }
}
