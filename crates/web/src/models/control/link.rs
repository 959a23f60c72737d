//! The control page's link keys (the shared ones, `page::link`): the car (`ms, mu, ks, kt, ct`,
//! and `cs` for its damper, both ways), `control` (the law's key, as the CLI's `--control`),
//! every coefficient under the CLI's flag name (`c-sky`, `lqr-tire-weight`, …: every law's, so
//! that switching the law keeps them), `frf` (an output key), `bump` (the bump test's chart),
//! `class` and `speed`. The baseline is a design: `b.` + the car's and the law's keys.

use qcar_sim::BumpParam;
use qcar_sim::control::{Control, ControlParam, Law};
use qcar_sim::quarter_car::{CarParam, FrfOutput, QuarterCar};

use super::panels::bump::ControlBumpChart;
use super::state::{ControlAction, ControlState, Design, apply, car_with};
use crate::page::Pairs;
use crate::page::link::{Read, choice, exact, number, number_as, put, read_each, road_class};

/// The car's keys: every row but the damper's two, which are one here (`cs`).
const CAR: [CarParam; 5] =
    [CarParam::SprungMass, CarParam::UnsprungMass, CarParam::SpringRate, CarParam::TireRate, CarParam::TireDamping];

/// The damper's key.
pub const CS: &str = "cs";

fn design_pairs(d: &Design, out: &mut Pairs) {
    for p in CAR {
        put(out, p.spec().key, exact(d.car.get(p)));
    }
    put(out, CS, exact(d.car.compression_damping_n_s_per_m));
    put(out, "control", d.control.law.key());
    for p in ControlParam::ALL {
        put(out, p.spec().key, exact(d.control.get(p)));
    }
}

/// The car parameter of a key (`cs`: the damper).
fn car_param(k: &str) -> Option<CarParam> {
    if k == CS {
        return Some(CarParam::CompressionDamping);
    }
    CAR.into_iter().find(|p| p.spec().key == k)
}

fn law(v: &str) -> Result<Law, String> {
    choice("control", v, &Law::ALL.map(Law::key), Law::from_key)
}

/// The state's pairs.
pub fn write(s: &ControlState, out: &mut Pairs) {
    design_pairs(&s.design(), out);
    put(out, "frf", s.output.key());
    put(out, "bump", s.bump_chart.key());
    put(out, "class", s.class.key());
    put(out, BumpParam::Speed.spec().key, exact(s.speed_m_per_s));
}

/// Reads a law's key or coefficient into `c` (checked as a whole once every pair is read: a
/// semi-active range may come in either order); `None` for another key.
fn law_pair(c: &mut Control, k: &str, v: &str) -> Option<Read> {
    let done = if let Some(p) = ControlParam::from_key(k) {
        number(p.spec(), v).and_then(|x| c.set(p, x).map_err(|e| e.to_string()))
    } else if k == "control" {
        law(v).map(|l| c.law = l)
    } else {
        return None;
    };
    Some(match done {
        Ok(()) => Read::Done,
        Err(m) => Read::Bad(m),
    })
}

/// `c` if it holds together, else its law with the default coefficients and a notice.
fn checked(c: Control, notices: &mut Vec<String>) -> Control {
    match c.validate() {
        Ok(()) => c,
        Err(e) => {
            notices.push(crate::page::link::refused(
                "control",
                c.law.key(),
                &format!("{e}; using the default coefficients"),
            ));
            Control { law: c.law, ..ControlState::default().control }
        }
    }
}

/// The state of a link's pairs.
pub fn read(pairs: &[(String, String)], notices: &mut Vec<String>) -> ControlState {
    let mut s = ControlState::default();
    read_each(pairs, notices, |k, v| {
        if let Some(r) = law_pair(&mut s.control, k, v) {
            return r;
        }
        let action = if let Some(p) = car_param(k) {
            number_as(k, p.spec(), v).map(|x| ControlAction::SetCar(p, Ok(x)))
        } else {
            match k {
                "speed" => number(BumpParam::Speed.spec(), v).map(|x| ControlAction::SetSpeed(Ok(x))),
                "frf" => {
                    choice(k, v, &FrfOutput::ALL.map(FrfOutput::key), FrfOutput::from_key).map(ControlAction::SetOutput)
                }
                "bump" => choice(k, v, &ControlBumpChart::ALL.map(ControlBumpChart::key), ControlBumpChart::from_key)
                    .map(ControlAction::SetBumpChart),
                "class" => road_class(v).map(ControlAction::SetClass),
                _ => return Read::Unknown,
            }
        };
        match action {
            Ok(a) => apply(&mut s, a).into(),
            Err(m) => Read::Bad(m),
        }
    });
    s.control = checked(s.control, notices);
    s
}

/// The pinned design's pairs.
pub fn write_pinned(d: &Design, out: &mut Pairs) {
    design_pairs(d, out);
}

/// The pinned design of the `b.` pairs (`None` unless one of its keys is among them).
pub fn read_pinned(pairs: &[(String, String)], notices: &mut Vec<String>) -> Option<Design> {
    let mut d: Option<Design> = None;
    let fresh = || Design { car: QuarterCar::default(), control: ControlState::default().control };
    read_each(pairs, notices, |k, v| {
        if ControlParam::from_key(k).is_some() || k == "control" {
            let d = d.get_or_insert_with(fresh);
            return law_pair(&mut d.control, k, v).unwrap_or(Read::Unknown);
        }
        let Some(p) = car_param(k) else { return Read::Unknown };
        let d = d.get_or_insert_with(fresh);
        match number_as(k, p.spec(), v) {
            Ok(x) => car_with(&d.car, p, x).map(|c| d.car = c).into(),
            Err(m) => Read::Bad(m),
        }
    });
    d.map(|d| Design { control: checked(d.control, notices), ..d })
}

#[cfg(test)]
mod tests {
    use super::super::ControlPage;
    use super::super::panels::ControlPanel;
    use super::*;
    use crate::page::link::{decode, encode};
    use crate::page::{PageAction, PageState, PanelKind, reduce};
    use qcar_sim::iso8608::RoadClass;

    type Page = PageState<ControlPage>;

    #[test]
    fn a_link_round_trips_under_the_cli_flag_names() {
        let mut s = Page::default();
        apply(&mut s.model, ControlAction::SetLaw(Law::Lqr)).expect("linear");
        apply(&mut s.model, ControlAction::SetCoefficient(ControlParam::LqrTireWeight, Ok(12345.0))).expect("in range");
        apply(&mut s.model, ControlAction::SetCar(CarParam::ReboundDamping, Ok(900.0))).expect("in range");
        s.model.class = RoadClass::D;
        s.model.output = FrfOutput::Travel;
        s.model.bump_chart = ControlBumpChart::ForceVelocity;
        let s = reduce(&s, PageAction::Fold(ControlPanel::Tradeoff.index()));
        let s = reduce(&s, PageAction::Pin);
        let q = encode(&s, None);
        assert!(q.contains("fold=tradeoff"), "{q}");
        assert!(
            q.starts_with("model=control&") && q.contains("control=lqr") && q.contains("lqr-tire-weight=12345"),
            "{q}"
        );
        assert!(
            q.contains("cs=900") && q.contains("class=D") && q.contains("frf=travel") && q.contains("bump=control-fv"),
            "{q}"
        );
        assert!(q.contains("c-sky=") && q.contains("ms=240") && q.contains("b.control=lqr"), "every value: {q}");
        assert_eq!(decode::<ControlPage>(&q), (s, None, vec![]));
    }

    #[test]
    fn a_bad_fold_is_named_and_the_known_panels_fold() {
        let (s, _, notices) = decode::<ControlPage>("model=control&fold=law,modes");
        assert!(s.folds.has(ControlPanel::Law.index()) && !s.folds.has(ControlPanel::Frf.index()));
        assert!(notices.iter().any(|n| n.contains("no panel modes") && n.contains("law, frf, bump")), "{notices:?}");
    }

    #[test]
    fn an_older_link_of_only_the_changed_values_opens_the_same_page() {
        let (s, _, notices) = decode::<ControlPage>("model=control&control=skyhook-on-off&c-max=4000");
        assert_eq!(notices, Vec::<String>::new());
        let c = s.model.control;
        assert_eq!((c.law, c.get(ControlParam::CMax)), (Law::SkyhookOnOff, 4000.0));
        assert_eq!(decode::<ControlPage>(&encode(&s, None)).0, s);
    }

    #[test]
    fn a_semi_active_range_reads_in_either_order_and_an_upside_down_one_is_named() {
        let (s, _, notices) = decode::<ControlPage>("model=control&control=skyhook-on-off&c-min=5000&c-max=8000");
        assert_eq!(notices, Vec::<String>::new());
        assert_eq!(
            (s.model.control.get(ControlParam::CMin), s.model.control.get(ControlParam::CMax)),
            (5000.0, 8000.0)
        );
        let (s, _, notices) = decode::<ControlPage>("model=control&control=skyhook-on-off&c-min=8000&c-max=5000");
        assert!(
            notices.iter().any(|n| n.starts_with("URL parameter control=skyhook-on-off:") && n.contains("c-min")),
            "{notices:?}"
        );
        assert_eq!(s.model.control, Control { law: Law::SkyhookOnOff, ..ControlState::default().control });
    }

    #[test]
    fn bad_values_are_named_and_the_defaults_kept() {
        let (s, _, notices) =
            decode::<ControlPage>("model=control&c-sky=-1&control=bogus&ms=abc&class=Z&control=lqr&bump=nope&b.cs=-2");
        assert_eq!(s.model.control, ControlState::default().control);
        let all = notices.join(" | ");
        for needle in [
            "URL parameter c-sky=-1: out of range",
            "URL parameter control=bogus: allowed passive, skyhook-ideal",
            "URL parameter ms=abc: not a number; using the default 240 kg, allowed 20 to 2000 kg",
            "URL parameter class=Z: allowed A to H",
            "URL parameter bump=nope: allowed",
            "URL parameter control is given more than once",
            "URL parameter b.cs=-2: out of range",
        ] {
            assert!(all.contains(needle), "{needle} in {all}");
        }
    }
}
