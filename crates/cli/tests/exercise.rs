//! `qcar exercise`: the link and its answers, the variants as CSV and JSON, and the usage
//! errors that name the flag; the answers are the other commands' numbers.

mod common;

use common::{json, num, qcar};

#[test]
fn the_answers_are_the_other_commands_numbers() {
    let v = json(&[
        "exercise",
        "--ask",
        "body-bounce-hz,wheel-hop-hz,body-damping-ratio,peak-body-accel,rms-comfort",
        "--ms",
        "290",
        "--json",
    ]);
    let modal = json(&["modal", "--ms", "290", "--json"]);
    let bump = json(&["bump", "--ms", "290", "--json"]);
    let random = json(&["random", "--ms", "290", "--json"]);
    let a = &v["answers"];
    let body =
        modal["undamped"].as_array().and_then(|m| m.iter().find(|m| m["mode"] == "body_bounce")).expect("body bounce");
    assert_eq!(num(&a["body-bounce-hz"]), num(&body["freq_hz"]));
    let damped =
        modal["damped"].as_array().and_then(|m| m.iter().find(|m| m["mode"] == "body_bounce")).expect("damped");
    assert_eq!(num(&a["body-damping-ratio"]), num(&damped["zeta"]));
    assert_eq!(num(&a["peak-body-accel"]), num(&bump["metrics"]["peak_sprung_accel_m_s2"]));
    assert_eq!(num(&a["rms-comfort"]), num(&random["rms"]["weighted_sprung_accel_m_s2"]));
    // The link: the exercise page's, the questions in order, every value plain (nothing hidden).
    let q = v["query"].as_str().expect("query");
    assert!(q.starts_with("?model=exercise&q1=body-bounce-hz&tol1=2%25&q2=wheel-hop-hz"), "{q}");
    assert!(q.contains("&ms=290&"), "{q}");
    // Asked while the modes panel shows them: the author is warned.
    let warnings = v["warnings"].as_array().expect("warnings");
    assert!(
        warnings
            .iter()
            .any(|w| w.as_str().is_some_and(|w| w.contains("body-bounce-hz: the modes panel shows the answer")))
    );
}

#[test]
fn hidden_values_leave_the_link_and_variants_give_one_per_student() {
    let v = json(&["exercise", "--ask", "ms", "--hide", "ms", "--ms", "317", "--json"]);
    let q = v["query"].as_str().expect("query");
    assert!(!q.contains("317") && q.contains("hide=ms") && q.contains("hidden="), "{q}");
    assert_eq!(num(&v["answers"]["ms"]), 317.0);
    assert_eq!(v["warnings"].as_array().map(Vec::len), Some(0));
    let args = [
        "exercise",
        "--ask",
        "ms,body-bounce-hz",
        "--hide",
        "ms",
        "--variants",
        "30",
        "--seed",
        "9",
        "--vary",
        "ms=200..320",
    ];
    let (code, csv, err) = qcar(&args);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows[0], "student,link,ms (kg),body-bounce-hz (Hz)");
    assert_eq!(rows.len(), 31);
    let mut masses = std::collections::BTreeSet::new();
    for (i, row) in rows[1..].iter().enumerate() {
        let cells: Vec<&str> = row.split(',').collect();
        assert_eq!(cells.len(), 4, "{row}");
        assert_eq!(cells[0], (i + 1).to_string());
        let ms: f64 = cells[2].parse().expect("a mass");
        assert!((200.0..=320.0).contains(&ms));
        assert!(!cells[1].contains(&format!("ms={ms}")), "{row}");
        // Each student's frequency is the modal analysis of their car (both numbers read by
        // serde_json, whose float parsing can differ from Rust's by an ulp).
        let modal = json(&["modal", "--ms", cells[2], "--json"]);
        let f = modal["undamped"]
            .as_array()
            .and_then(|m| m.iter().find(|m| m["mode"] == "body_bounce"))
            .map(|m| num(&m["freq_hz"]));
        assert_eq!(Some(serde_json::from_str::<f64>(cells[3]).expect("a frequency")), f);
        masses.insert(cells[2].to_string());
    }
    assert!(masses.len() > 15, "{} distinct masses", masses.len());
    // The same seed, the same set.
    assert_eq!(qcar(&args).1, csv);
}

#[test]
fn usage_errors_name_the_flag_and_what_it_allows() {
    for (args, says) in [
        (vec!["exercise", "--ask", "colour"], "--ask \"colour\": not a quantity"),
        (vec!["exercise", "--ask", "ms,colour"], "--ask \"colour\": not a quantity"),
        (vec!["exercise", "--ask", "ms", "--tolerance", "abc"], "tolerance \"abc\": a percentage from 0.1% to 100%"),
        (vec!["exercise", "--ask", "ms,ks", "--tolerance", "1%,2%,3%"], "one for all questions, or one per --ask"),
        (vec!["exercise", "--ask", "ms", "--hide", "colour"], "hide \"colour\": a parameter's key"),
        (vec!["exercise", "--ask", "ms", "--hide", "ms", "--show", "equations"], "the equations panel shows ms"),
        (vec!["exercise", "--ask", "ms", "--variants", "3", "--vary", "ms=300..200"], "above its high end"),
        (vec!["exercise", "--ask", "ms", "--variants", "3", "--vary", "ms=1..2"], "Sprung mass"),
        (vec!["exercise", "--ask", "ms", "--ms", "-5"], "Sprung mass"),
    ] {
        let (code, out, err) = qcar(&args);
        assert_eq!(code, 2, "{args:?}: {out}");
        assert!(out.is_empty());
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

/// The words of a shell command line: double quotes group, `\` + newline continues.
fn words(line: &str) -> Vec<String> {
    let line = line.replace("\\\n", " ");
    let (mut out, mut word, mut quoted) = (Vec::new(), String::new(), false);
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            c if c.is_whitespace() && !quoted => {
                if !word.is_empty() {
                    out.push(std::mem::take(&mut word));
                }
            }
            c => word.push(c),
        }
    }
    if !word.is_empty() {
        out.push(word);
    }
    out
}

#[test]
fn the_instructors_pages_exercises_are_what_their_commands_print() {
    // docs/instructors.md: each `qcar exercise` block is followed by the query it prints.
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/instructors.md")).expect("the page");
    let mut checked = 0;
    // Each piece: a block's code, its closing fence, the text up to the next block.
    for (i, piece) in doc.split("```sh\n").skip(1).enumerate() {
        let Some((code, after)) = piece.split_once("\n```") else { continue };
        let w = words(code);
        if w.get(1).map(String::as_str) != Some("exercise") || w.iter().any(|a| a == "--variants") {
            continue;
        }
        let Some(query) = after.split('`').find(|s| s.starts_with("?model=exercise")) else { continue };
        let args: Vec<&str> = w[1..].iter().map(String::as_str).chain(["--json"]).collect();
        assert_eq!(json(&args)["query"].as_str(), Some(query), "block {i}: {code}");
        checked += 1;
    }
    assert_eq!(checked, 3, "the three ready exercises");
}

#[test]
fn an_exercise_on_the_half_car_and_on_the_control_page_from_their_own_flags() {
    let hc =
        json(&["exercise", "--model", "half-car", "--ask", "pitch-hz", "--tolerance", "2%", "--hide", "iy", "--json"]);
    let query = hc["query"].as_str().expect("a query");
    assert!(query.starts_with("?model=half-car&exercise=1&q1=pitch-hz"), "{query}");
    assert!(!query.contains("&iy=") && query.contains("hide=iy&hidden="), "{query}");
    // The answer is the half car's modal analysis, as `qcar half-car modal` prints it.
    let modal = json(&["half-car", "modal", "--json"]);
    let pitch = modal["undamped"].as_array().and_then(|m| m.iter().find(|m| m["mode"] == "pitch")).expect("pitch");
    assert_eq!(hc["answers"]["pitch-hz"], pitch["freq_hz"]);
    let ct = json(&[
        "exercise",
        "--model",
        "control",
        "--control",
        "skyhook-ideal",
        "--c-sky",
        "4000",
        "--ask",
        "law-comfort",
        "--json",
    ]);
    let random = json(&["random", "--control", "skyhook-ideal", "--c-sky", "4000", "--speed", "10", "--json"]);
    assert_eq!(ct["answers"]["law-comfort"], random["rms"]["weighted_sprung_accel_m_s2"]);
    // Each model's own flags, and its own names in a message.
    let (code, _, err) = qcar(&["exercise", "--model", "half-car", "--ask", "pitch-hz", "--ms", "300"]);
    assert_eq!(code, 2, "the quarter car's --ms is not the half car's: {err}");
    let (code, _, err) = qcar(&["exercise", "--model", "half-car", "--ask", "pitch-hz", "--hide", "ms"]);
    assert_eq!(code, 2);
    assert!(err.contains("hide \"ms\": a parameter's key (mass, iy, a, b, mu-front"), "{err}");
    let (code, out, _) = qcar(&["exercise", "--model", "control", "--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("invariant-accel-hz") && out.contains("--c-sky"), "{out}");
}

#[test]
fn each_ready_exercises_hint_leads_to_its_answer_within_the_tolerance() {
    // docs/instructors.md's three exercises: each hint's formula worked as a student would, on
    // what the page shows (the sliders; the bump record's period and decrement, which are the
    // damped body mode's), against the answer and the tolerance its command sets. The lecturer's
    // read found exercise 2's hint "too high" and exercise 3's passing only by a 20 % tolerance.
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/instructors.md")).expect("the page");
    let hint = |text: &str| assert!(doc.contains(&format!("--hint \"{text}\"")), "the hint is shipped: {text}");
    let within = |estimate: f64, answer: f64, tol: f64, what: &str| {
        assert!((estimate / answer - 1.0).abs() <= tol, "{what}: {estimate} against {answer} within {tol}");
    };
    let off = |estimate: f64, answer: f64, tol: f64| (estimate / answer - 1.0).abs() > tol;
    let (mu, kt, g): (f64, f64, f64) = (42.0, 180_000.0, 9.81);
    let two_pi = 2.0 * std::f64::consts::PI;

    // 1. The report car: the roots of det(K − ω²M) = 0; the wheel on Ks + Kt.
    assert!(doc.contains("--ask body-bounce-hz,wheel-hop-hz --tolerance 2% --show bump"));
    hint("The two roots of det(K − ω²M) = 0, with M and K from the sliders' Ms, Mu, Ks and Kt");
    hint("The wheel on the tire and the spring in parallel: √((Ks + Kt)/Mu)");
    let a = json(&["exercise", "--ask", "body-bounce-hz,wheel-hop-hz", "--show", "bump", "--json"]);
    let (ms, ks): (f64, f64) = (240.0, 20_000.0);
    let (b, c) = (ms * (ks + kt) + mu * ks, ks * kt);
    let disc = (b * b - 4.0 * ms * mu * c).sqrt();
    let f1 = ((b - disc) / (2.0 * ms * mu)).sqrt() / two_pi;
    within(f1, num(&a["answers"]["body-bounce-hz"]), 1e-9, "f1 from the characteristic equation");
    within(((ks + kt) / mu).sqrt() / two_pi, num(&a["answers"]["wheel-hop-hz"]), 0.02, "f2 ≈ √((Ks + Kt)/Mu)/2π");
    assert!(a["warnings"].as_array().is_some_and(Vec::is_empty), "nothing shown gives them away: {a}");

    // 2. The asymmetric damper: the body on the ride rate, the damper's stroke.
    assert!(doc.contains("--tolerance 5%,2%,1 --show equations,bump"));
    hint(
        "The linear analyses use the mean Cs = (Cc + Cr)/2; the body rides on the ride rate Kr = Ks·Kt/(Ks + Kt) and the damper strokes Kt/(Ks + Kt) of its motion: ζ ≈ Cs·(Kt/(Ks + Kt))²/(2√(Kr·Ms))",
    );
    let a = json(&["exercise", "--cc", "250", "--cr", "750", "--ask", "body-damping-ratio", "--json"]);
    let zeta = num(&a["answers"]["body-damping-ratio"]);
    let (cs, kr): (f64, f64) = (500.0, ks * kt / (ks + kt));
    within(cs * (kt / (ks + kt)).powi(2) / (2.0 * (kr * ms).sqrt()), zeta, 0.05, "ζ by the hint");
    assert!(off(cs / (2.0 * (ks * ms).sqrt()), zeta, 0.05), "the old hint, the body on the spring alone, fails");

    // 3. The mystery car: Ms from the static load, Ks from the damped period, Cs from ζ.
    assert!(doc.contains("--ask ms,ks,cs --tolerance 10%,10%,10%"));
    hint("The tire force at rest is (Ms + Mu)·g; Mu is on its slider");
    hint(
        "The body's period T on the bump record gives the ride rate Kr = (2π/T)²·Ms, the spring and the tire in series: Ks = Kr·Kt/(Kt − Kr)",
    );
    hint(
        "The logarithmic decrement δ of the body's oscillation gives ζ = δ/√(4π² + δ²); the damper strokes Kt/(Ks + Kt) of the body's motion: Cs ≈ 2ζ√(Kr·Ms)·((Ks + Kt)/Kt)²",
    );
    let args = ["--ms", "290", "--ks", "23000", "--cc", "900", "--cr", "900"];
    let modal = json(&[&["modal"][..], &args, &["--json"]].concat());
    let body = modal["damped"].as_array().and_then(|m| m.iter().find(|m| m["mode"] == "body_bounce")).expect("body");
    let ms = num(&modal["static_tire_load_n"]) / g - mu;
    within(ms, 290.0, 0.10, "Ms from the static tire load");
    let kr = num(&body["omega_d_rad_s"]).powi(2) * ms;
    let ks = kr * kt / (kt - kr);
    within(ks, 23_000.0, 0.10, "Ks from the damped period");
    let zeta = num(&body["zeta"]);
    within(2.0 * zeta * (kr * ms).sqrt() * ((ks + kt) / kt).powi(2), 900.0, 0.10, "Cs from ζ and the stroke");
    assert!(off(2.0 * zeta * (23_000.0 * 290.0f64).sqrt(), 900.0, 0.10), "2ζ√(Ks·Ms) is 16 % low: fails");
    assert!(off(2.0 * zeta * (kr * ms).sqrt(), 900.0, 0.10), "without the stroke, 21 % low: fails");
}
