use super::variants::{Vary, round3, variants};
use super::*;
use crate::SolverSettings;
use crate::exercise::quarter_car::{Case, QcQuantity};
use crate::quarter_car::{BumpInput, CarParam, QuarterCar};

/// The quarter car's panels an exercise can show.
fn panels() -> Vec<&'static str> {
    QuarterCar::panels().to_vec()
}

type Ex = Exercise<QuarterCar>;

fn pairs(q: &str) -> Vec<(String, String)> {
    q.split('&').filter_map(|p| p.split_once('=')).map(|(k, v)| (k.to_string(), v.to_string())).collect()
}

fn report_case() -> Case {
    Case { input: BumpInput::default(), class: crate::iso8608::RoadClass::default() }
}

#[test]
fn base64url_matches_rfc4648_vectors_and_round_trips() {
    // RFC 4648 §10 (the URL-safe alphabet differs only in "+/", absent here; no padding).
    for (plain, coded) in [
        ("", ""),
        ("f", "Zg"),
        ("fo", "Zm8"),
        ("foo", "Zm9v"),
        ("foob", "Zm9vYg"),
        ("fooba", "Zm9vYmE"),
        ("foobar", "Zm9vYmFy"),
    ] {
        assert_eq!(base64url::encode(plain.as_bytes()), coded);
        assert_eq!(base64url::decode(coded).as_deref(), Some(plain.as_bytes()));
    }
    // The URL-safe characters: 0xfb 0xff encodes to "-_8".
    assert_eq!(base64url::encode(&[0xfb, 0xff]), "-_8");
    assert_eq!(base64url::decode("-_8").as_deref(), Some(&[0xfb, 0xff][..]));
    for bad in ["Z", "Zm9v!", "a+b/"] {
        assert_eq!(base64url::decode(bad), None, "{bad}");
    }
}

#[test]
fn tolerances_parse_and_name_what_they_allow() {
    assert_eq!(Tolerance::parse("2%"), Ok(Tolerance::Relative(0.02)));
    assert_eq!(Tolerance::parse(" 0.05 "), Ok(Tolerance::Absolute(0.05)));
    for bad in ["abc", "0%", "200%", "-1", "0", "NaN", "inf"] {
        let e = Tolerance::parse(bad).expect_err(bad);
        assert!(e.contains("a percentage from 0.1% to 100%"), "{bad}: {e}");
    }
    assert_eq!(Tolerance::parse(&Tolerance::Relative(0.025).text()), Ok(Tolerance::Relative(0.025)));
}

#[test]
fn answers_at_the_tolerance_edge_are_right_and_just_beyond_are_close() {
    let tol = Tolerance::Relative(0.02);
    assert_eq!(check(1.224, 1.2, tol), Verdict::Right);
    assert_eq!(check(1.176, 1.2, tol), Verdict::Right);
    assert_eq!(check(1.2250, 1.2, tol), Verdict::Wrong { high: true, off: Off::Close });
    assert_eq!(check(1.17, 1.2, tol), Verdict::Wrong { high: false, off: Off::Close });
    assert_eq!(check(1.4, 1.2, tol), Verdict::Wrong { high: true, off: Off::Some });
    assert_eq!(check(0.7, 1.2, tol), Verdict::Wrong { high: false, off: Off::Far });
    assert_eq!(check(3.0, 1.2, tol), Verdict::Wrong { high: true, off: Off::VeryFar });
    assert_eq!(check(-1.2, 1.2, tol), Verdict::Wrong { high: false, off: Off::VeryFar });
    let abs = Tolerance::Absolute(0.1);
    assert_eq!(check(10.1, 10.0, abs), Verdict::Right);
    assert_eq!(check(10.15, 10.0, abs), Verdict::Wrong { high: true, off: Off::Close });
    // Zero (no lift-off): only zero is right with a relative tolerance; an amount allows some.
    assert_eq!(check(0.0, 0.0, tol), Verdict::Right);
    assert!(matches!(check(0.1, 0.0, tol), Verdict::Wrong { high: true, .. }));
    assert_eq!(check(0.5, 0.0, Tolerance::Absolute(1.0)), Verdict::Right);
    // The words never carry the number.
    for v in [check(1.4, 1.2, tol), check(0.7, 1.2, tol)] {
        assert!(!v.text().contains("1.2"), "{}", v.text());
    }
}

#[test]
fn typed_answers_allow_a_decimal_comma_and_the_unit() {
    assert_eq!(parse_answer(" 1.38 ", "Hz"), Ok(1.38));
    assert_eq!(parse_answer("1,38", "Hz"), Ok(1.38));
    assert_eq!(parse_answer("1.38 Hz", "Hz"), Ok(1.38));
    assert_eq!(parse_answer("0.1", ""), Ok(0.1));
    for bad in ["", "abc", "NaN", "inf", "1.2.3"] {
        assert!(parse_answer(bad, "Hz").expect_err(bad).contains("a number in Hz"), "{bad}");
    }
}

#[test]
fn an_exercise_survives_its_link_and_its_hidden_values_are_out_of_sight() {
    let mut case = report_case();
    case.input.car.sprung_mass_kg = 317.0;
    case.input.car.spring_rate_n_per_m = 23_400.0;
    let ex = Ex {
        title: Some("Mystery car".into()),
        questions: vec![
            Question {
                quantity: QcQuantity::Param(CarParam::SprungMass),
                tolerance: Tolerance::Relative(0.1),
                hint: Some("static deflection".into()),
            },
            Question { quantity: QcQuantity::BodyBounceHz, tolerance: Tolerance::Absolute(0.05), hint: None },
        ],
        hidden: vec!["ms", "ks"],
        panels: vec!["bump"],
        tries: 0,
        reveal: false,
        predict: Some(Prediction {
            change: Change::<QuarterCar>::parse("cs*2").expect("valid"),
            quantity: QcQuantity::PeakBodyAccel,
        }),
    };
    let p = ex.to_pairs(&case);
    assert!(p.iter().all(|(k, v)| k != "ms" && k != "ks" && !v.contains("317") && !v.contains("23400")), "{p:?}");
    assert_eq!(Ex::from_pairs(&p), Ok(Some(ex.clone())));
    let blob = &p.iter().find(|(k, _)| k == "hidden").expect("a hidden= pair").1;
    assert_eq!(hidden_pairs(blob), Ok(vec![("ms".into(), "317".into()), ("ks".into(), "23400".into())]));
    // Its answers on screen: ms is hidden, f1 is on the modes panel, which is not shown.
    let on_screen =
        |ex: &Ex| ex.answers_on_screen(&case).into_iter().map(|o| (o.quantity, o.panel)).collect::<Vec<_>>();
    assert!(on_screen(&ex).is_empty());
    let shown = Ex { panels: vec!["modes"], hidden: vec![], ..ex };
    assert_eq!(
        on_screen(&shown),
        vec![(QcQuantity::Param(CarParam::SprungMass), "params"), (QcQuantity::BodyBounceHz, "modes")]
    );
}

#[test]
fn a_panel_that_prints_an_answer_in_another_unit_or_near_it_is_named() {
    // The lecturer's read: exercise 1 asked for f1 "by hand" beside the equations panel, which
    // prints ω1 = 8.65257 rad/s, and the frequency response, which has a resonance at 1.3677 Hz
    // (0.7 % from f1 = 1.3771 Hz: within a 2 % tolerance, not within 0.5 %).
    let case = report_case();
    let ask = |tolerance, panels: Vec<&'static str>| Ex {
        title: None,
        questions: vec![Question { quantity: QcQuantity::BodyBounceHz, tolerance, hint: None }],
        hidden: vec![],
        panels,
        tries: 3,
        reveal: true,
        predict: None,
    };
    let warned = |ex: Ex| ex.answers_on_screen(&case).into_iter().map(|o| (o.panel, o.text("f1"))).collect::<Vec<_>>();
    assert_eq!(
        warned(ask(Tolerance::Relative(0.02), vec!["equations"])),
        [("equations", "f1: the equations panel prints ω1 = 8.65257 rad/s, the answer within its tolerance".into())]
    );
    let frf = warned(ask(Tolerance::Relative(0.02), vec!["frf", "bump"]));
    assert_eq!(frf.len(), 1);
    assert_eq!(frf[0].0, "frf");
    assert!(frf[0].1.starts_with("f1: the frf panel prints a resonance at 1.36"), "{frf:?}");
    assert!(warned(ask(Tolerance::Relative(0.005), vec!["frf", "bump"])).is_empty());
    assert!(warned(ask(Tolerance::Relative(0.02), vec!["bump"])).is_empty());
}

#[test]
fn a_link_without_questions_is_no_exercise_and_bad_ones_name_the_key() {
    assert_eq!(Ex::from_pairs(&pairs("ms=250&ks=16000")), Ok(None));
    let cases = [
        ("q1=nonsense", "q1 \"nonsense\": not a quantity"),
        ("q1=ms&tol1=abc", "tol1: tolerance \"abc\""),
        ("q1=ms&tries=-1", "tries \"-1\": a whole number from 0 to 20"),
        ("q1=ms&reveal=maybe", "reveal \"maybe\": 0 or 1"),
        ("q1=ms&hide=colour", "hide \"colour\": a parameter's key (ms, mu, ks, kt, ct, cc, cr, cs)"),
        ("q1=ms&show=everything", "show \"everything\": panels from equations, modes"),
        ("q1=ms&predict=ms&change=cr*2", "predict \"ms\": a computed quantity"),
        ("q1=ms&predict=peak-body-accel", "give the change too"),
        ("change=cr*2", "give the quantity to predict too"),
        (
            "predict=peak-body-accel&change=cr+2",
            "change \"cr+2\": a parameter's key (ms, mu, ks, kt, ct, cc, cr, cs) and *FACTOR or :VALUE",
        ),
        ("predict=peak-body-accel&change=cr*1", "the factor must be positive and not 1"),
        ("q1=ms&hide=ms&show=equations", "the equations panel shows ms, which the exercise hides"),
        ("q1=cs&hide=cs&show=bump,random", "the random panel shows cc"),
    ];
    for (q, msg) in cases {
        let e = Ex::from_pairs(&pairs(q)).expect_err(q);
        assert!(e.contains(msg), "{q}: {e}");
    }
    for bad in ["!!!", "Zg", "bXM"] {
        assert!(hidden_pairs(bad).is_err(), "{bad}");
    }
    // `cs` hides both damper coefficients; the default panels are those that show no hidden value.
    let ex = Ex::from_pairs(&pairs("q1=cs&hide=cs")).expect("valid").expect("an exercise");
    assert_eq!(ex.hidden, vec!["cc", "cr"]);
    assert_eq!(ex.panels, vec!["frf", "bump"]);
    let ms = Ex::from_pairs(&pairs("q1=ms&hide=ms")).expect("valid").expect("an exercise");
    assert_eq!(ms.panels, vec!["modes", "frf", "bump", "random"]);
    let open = Ex::from_pairs(&pairs("q1=ms")).expect("valid").expect("an exercise");
    assert_eq!(open.panels, panels());
}

#[test]
fn the_askable_quantities_match_the_report_cars_reference_numbers() {
    // docs/model.md "Reference numbers (report car)", computed there from the closed forms and
    // checked against the source report: quoted to the digits printed, so the tolerance is half
    // a unit of the last digit.
    let case = report_case();
    let s = SolverSettings::default();
    let v = |q: QcQuantity| q.value(&case, &s).expect("a value");
    assert!((v(QcQuantity::BodyBounceHz) - 1.37710).abs() < 5e-6);
    assert!((v(QcQuantity::WheelHopHz) - 10.9925).abs() < 5e-5);
    assert!((v(QcQuantity::BodyDampingRatio) - 0.09763).abs() < 5e-6);
    assert!((v(QcQuantity::WheelDampingRatio) - 0.12373).abs() < 5e-6);
    assert!((v(QcQuantity::PeakBodyAccel) - 7.456).abs() < 5e-4);
    assert!((v(QcQuantity::AirborneTime) - 13.1).abs() < 0.05);
    assert_eq!(v(QcQuantity::Param(CarParam::SprungMass)), case.input.car.sprung_mass_kg);
    let c = &case.input.car;
    assert_eq!(v(QcQuantity::MeanDamping), (c.compression_damping_n_s_per_m + c.rebound_damping_n_s_per_m) / 2.0);
    // Every quantity has a value on the report car, a unit, a panel and a working.
    for q in QcQuantity::all() {
        assert!(q.value(&case, &s).is_ok_and(f64::is_finite), "{}", q.key());
        assert_eq!(QcQuantity::from_key(q.key()), Some(q));
        assert!(!q.working().is_empty() && !q.label().is_empty());
        assert!(q.panel() == "params" || panels().contains(&q.panel()), "{}", q.key());
    }
}

#[test]
fn variants_are_seeded_in_range_and_typeable() {
    let vary = [
        Vary::parse::<QuarterCar>("ms=200..320").expect("valid"),
        Vary::parse::<QuarterCar>("cs=400..900").expect("valid"),
    ];
    let a = variants::<QuarterCar>(&report_case(), &vary, 30, 7).expect("variants");
    assert_eq!(a, variants::<QuarterCar>(&report_case(), &vary, 30, 7).expect("variants"));
    assert_ne!(a, variants::<QuarterCar>(&report_case(), &vary, 30, 8).expect("variants"));
    for c in &a {
        let ms = c.input.car.sprung_mass_kg;
        assert!((200.0..=320.0).contains(&ms) && round3(ms) == ms, "{ms}");
        assert_eq!(c.input.car.compression_damping_n_s_per_m, c.input.car.rebound_damping_n_s_per_m);
        assert_eq!(c.input.car.unsprung_mass_kg, report_case().input.car.unsprung_mass_kg);
    }
    let distinct: std::collections::BTreeSet<u64> = a.iter().map(|c| c.input.car.sprung_mass_kg.to_bits()).collect();
    assert!(distinct.len() > 15, "{} distinct masses in 30", distinct.len());
    assert_eq!(round3(23_456.0), 23_500.0);
    assert_eq!(round3(0.012345), 0.0123);
    for (bad, msg) in [
        ("ms", "KEY=LO..HI"),
        ("colour=1..2", "a parameter (ms, mu, ks, kt, ct, cc, cr, cs)"),
        ("ms=300..200", "above its high end"),
        ("ms=1..2", "Sprung mass"),
    ] {
        let e = Vary::parse::<QuarterCar>(bad).expect_err(bad);
        assert!(e.contains(msg), "{bad}: {e}");
    }
}

#[test]
fn predict_then_reveal_doubling_cr_on_the_report_car() {
    // docs/model.md's reference numbers: Cc = Cr = 500 gives 7.456 m/s², Cr = 750 / Cc = 250
    // 7.677 m/s² (to their printed digits). Here Cr doubled from the asymmetric case's 750.
    let ex = Ex::from_pairs(&pairs("predict=peak-body-accel&change=cr*2")).expect("valid").expect("an exercise");
    let p = ex.predict.expect("a prediction");
    assert_eq!(
        p.question(),
        "Doubling Cr: will the peak body acceleration over the bump go up or down, and by about how much?"
    );
    let mut case = report_case();
    case.input.car.compression_damping_n_s_per_m = 250.0;
    case.input.car.rebound_damping_n_s_per_m = 375.0;
    let s = SolverSettings::default();
    let o = p.outcome(&case, &s).expect("both runs");
    let mut doubled = case;
    doubled.input.car.rebound_damping_n_s_per_m = 750.0;
    assert_eq!(o.after, QcQuantity::PeakBodyAccel.value(&doubled, &s).expect("a run"));
    assert!((o.after - 7.677).abs() < 5e-4, "{}", o.after);
    assert_eq!(o.before, QcQuantity::PeakBodyAccel.value(&case, &s).expect("a run"));
    for (before, after, way) in [
        (1.0, 1.5, Direction::Up),
        (1.0, 1.01, Direction::Same),
        (1.0, 0.5, Direction::Down),
        (0.0, 0.0, Direction::Same),
        (0.0, 3.0, Direction::Up),
    ] {
        assert_eq!(Outcome { before, after }.direction(), way, "{before} → {after}");
    }
    // A change past the table's range is refused with the table's message.
    let far = Change::<QuarterCar>::parse("ms*1000").expect("valid");
    assert!(far.apply(&case).is_err_and(|e| e.contains("Sprung mass")));
    // Words never name the old value (it may be hidden); a set value is named.
    assert_eq!(
        Change::<QuarterCar>::parse("cs:900").expect("valid").words(),
        "Setting the damper (Cc and Cr) to 900 N·s/m"
    );
    assert_eq!(Change::<QuarterCar>::parse("ks*0.5").expect("valid").words(), "Halving Ks");
    // It survives the link.
    let back = Ex::from_pairs(&ex.to_pairs(&case)).expect("valid").expect("an exercise");
    assert_eq!(back.predict, ex.predict);
}
