//! End-to-end tests of `qcar full-car`: the JSON keys other tools read (as the full car's issue
//! lists them), the EoM.jl car's modes (an independent 7-DOF eigen-solution's), identical tracks
//! giving the half car with half the body, a one-sided bump rolling the car, the plots, and bad
//! input named with its range (exit 2).

mod common;

use common::{json, num, qcar};

#[test]
fn modal_names_seven_modes_and_reports_the_warp_stiffness() {
    let v = json(&["full-car", "modal", "--json"]);
    let u = v["undamped"].as_array().expect("array");
    assert_eq!(u.len(), 7);
    let names: Vec<&str> = u.iter().filter_map(|m| m["mode"].as_str()).collect();
    assert_eq!(names, ["bounce", "pitch", "roll", "front_tramp", "front_hop", "rear_tramp", "rear_hop"]);
    for (m, want) in u.iter().zip([0.8903, 1.1273, 1.1483, 11.9428, 11.9436, 12.9653, 12.9676]) {
        assert!((num(&m["freq_hz"]) - want).abs() < 5e-5, "{m}");
        assert_eq!(m["shape"].as_array().map(Vec::len), Some(7));
    }
    for key in ["mode", "omega_n_rad_s", "omega_d_rad_s", "zeta"] {
        assert!(!v["damped"][0][key].is_null(), "damped.{key}");
    }
    assert!(num(&v["warp_stiffness_n_per_m"]) > 0.0);
    // Bars stiffen roll and warp.
    let b = json(&["full-car", "modal", "--json", "--arb-front", "30000", "--arb-rear", "10000"]);
    let roll = |v: &serde_json::Value| {
        v["undamped"].as_array().and_then(|u| u.iter().find(|m| m["mode"] == "roll")).map(|m| num(&m["freq_hz"]))
    };
    assert!(roll(&b) > roll(&v));
    assert!(num(&b["warp_stiffness_n_per_m"]) > num(&v["warp_stiffness_n_per_m"]));
}

#[test]
fn frf_has_every_output_and_in_phase_is_the_half_cars() {
    let v = json(&["full-car", "frf", "--json", "--speed", "15", "--seat-x", "0.4", "--points", "60"]);
    assert_eq!(v["input"], "in-phase");
    assert_eq!(num(&v["speed_m_s"]), 15.0);
    for key in ["heave", "pitch", "roll", "seat_accel", "travel_fl", "travel_rr", "tire_force_fl", "tire_force_rr"] {
        assert!(v["outputs"][key]["mag"].is_array() && v["outputs"][key]["phase_deg"].is_array(), "outputs.{key}");
    }
    // The half car with half the body on the same corners, the same seat.
    let h = json(&[
        "half-car",
        "frf",
        "--json",
        "--speed",
        "15",
        "--seat",
        "0.4",
        "--points",
        "60",
        "--mass",
        "865.1885830784913",
        "--iy",
        "1633.5",
        "--a",
        "1.189",
        "--b",
        "1.696",
        "--mu-front",
        "35",
        "--ks-front",
        "17000",
        "--kt-front",
        "180000",
        "--cc-front",
        "1000",
        "--cr-front",
        "1000",
        "--mu-rear",
        "30",
        "--ks-rear",
        "19000",
        "--kt-rear",
        "180000",
        "--cc-rear",
        "1200",
        "--cr-rear",
        "1200",
    ]);
    let (a, b) =
        (v["outputs"]["heave"]["mag"].as_array().expect("mag"), h["outputs"]["heave"]["mag"].as_array().expect("mag"));
    for (x, y) in a.iter().zip(b) {
        assert!((num(x) / num(y) - 1.0).abs() < 1e-9, "{x} vs {y}");
    }
    assert!(v["outputs"]["roll"]["mag"].as_array().expect("mag").iter().all(|m| num(m) < 1e-12));
    let anti = json(&["full-car", "frf", "--json", "--input", "anti-phase", "--points", "40"]);
    assert!(
        anti["outputs"]["heave"]["mag"].as_array().expect("mag").iter().all(|m| num(m) < 1e-12),
        "anti-phase: no heave"
    );
}

#[test]
fn random_has_each_corners_keys_and_the_coherence_matters() {
    let v = json(&["full-car", "random", "--json", "--class", "C", "--speed", "20"]);
    let r = &v["rms"];
    for key in ["heave_m", "pitch_rad", "roll_rad", "seat_accel_m_s2", "weighted_seat_accel_m_s2"] {
        assert!(r[key].is_f64(), "rms.{key}");
    }
    for c in ["fl", "fr", "rl", "rr"] {
        assert!(r[c]["travel_m"].is_f64() && r[c]["dynamic_tire_load_n"].is_f64(), "rms.{c}");
    }
    assert_eq!(r["coherence"], "isotropic");
    let same = json(&["full-car", "random", "--json", "--coherence", "identical", "--speed", "20"]);
    let ind = json(&["full-car", "random", "--json", "--coherence", "independent", "--speed", "20"]);
    let roll = |v: &serde_json::Value| num(&v["rms"]["roll_rad"]);
    assert!(roll(&same) < 1e-6 * roll(&ind) && roll(&v) < roll(&ind), "{} {} {}", roll(&same), roll(&v), roll(&ind));
}

#[test]
fn a_two_track_run_measures_beside_the_linear_model_on_its_road() {
    // The EoM car (symmetric dampers) on a class A road: no lift-off, so the nonlinear car is
    // linear and measures what the linear model gives on the same road, within the 20 s record's
    // cross terms (a few per cent; the simulation crate's test says why).
    let v = json(&["full-car", "random", "--json", "--class", "A", "--speed", "20", "--time-domain", "--seed", "3"]);
    let td = &v["time_domain"];
    assert_eq!((td["seed"].as_u64(), td["coherence"].as_str()), (Some(3), Some("isotropic")));
    let e = &td["linear_expectation"];
    for (got, want) in [("heave_m", "heave_m"), ("roll_rad", "roll_rad"), ("seat_accel_m_s2", "seat_accel_m_s2")] {
        let (g, w) = (num(&td[got]), num(&e[want]));
        assert!((g / w - 1.0).abs() < 0.1, "{got}: {g} against {w}");
    }
    for c in ["fl", "fr", "rl", "rr"] {
        let w = &td[c];
        assert!(num(&w["travel_m"]) > 0.0 && num(&w["airborne_fraction"]) == 0.0, "{c}: {w}");
        assert!((num(&w["travel_m"]) / num(&w["linear_expectation"][0]) - 1.0).abs() < 0.1, "{c}: {w}");
    }
    assert!(num(&td["seat_shocks"]["weighted_rms_m_s2"]) > 0.0);
    // Identical tracks do not roll the car; the run's record and seed are the flags'.
    let same = json(&["full-car", "random", "--json", "--coherence", "identical", "--time-domain", "--duration", "10"]);
    assert!(num(&same["time_domain"]["roll_rad"]) < 1e-12, "{}", same["time_domain"]["roll_rad"]);
    assert_eq!((num(&same["time_domain"]["record_s"]), same["time_domain"]["seed"].as_u64()), (5.0, Some(1)));
    let (code, out, _) = qcar(&["full-car", "random", "--time-domain", "--duration", "10"]);
    assert_eq!(code, 0);
    assert!(out.contains("Time domain") && out.contains("rear right"), "{out}");
    for (args, needle) in [
        (vec!["full-car", "random", "--seed", "4"], "time-domain"),
        (vec!["full-car", "random", "--time-domain", "--duration", "2"], "duration"),
    ] {
        let (code, out, err) = qcar(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty() && err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn a_one_sided_bump_rolls_the_car() {
    let v = json(&["full-car", "bump", "--json", "--side", "left"]);
    let m = &v["metrics"];
    for key in [
        "peak_heave_accel_m_s2",
        "peak_pitch_accel_rad_s2",
        "peak_roll_accel_rad_s2",
        "peak_pitch_rad",
        "peak_roll_rad",
    ] {
        assert!(m[key].is_f64(), "metrics.{key}");
    }
    for c in ["fl", "fr", "rl", "rr"] {
        assert!(m[c]["max_compression_m"].is_f64() && m[c]["min_tire_force_n"].is_f64(), "metrics.{c}");
    }
    assert!(num(&m["peak_roll_rad"]) > 1e-3);
    assert_eq!(v["road"]["side"], "left");
    assert!(v["series"]["roll_rad"].is_array() && v["series"]["travel_fl_m"].is_array());
    let both = json(&["full-car", "bump", "--json"]);
    assert!(num(&both["metrics"]["peak_roll_rad"]) < 1e-12);
    let (code, _, err) = qcar(&["full-car", "bump", "--control", "skyhook-ideal"]);
    assert_eq!(code, 2, "no law on the full car: {err}");
}

#[test]
fn the_plots_are_written() {
    let dir = std::env::temp_dir().join(format!("qcar-full-car-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a folder");
    for (args, name) in [
        (vec!["frf", "--input", "left"], "frf.svg"),
        (vec!["bump", "--side", "right", "--chart", "travel"], "bump.svg"),
    ] {
        let path = dir.join(name);
        let p = path.to_str().expect("utf-8");
        let mut a = vec!["full-car", "plot"];
        a.extend(args);
        a.extend(["--svg", p]);
        let (code, out, err) = qcar(&a);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains("wrote"), "{out}");
        assert!(std::fs::read_to_string(&path).expect("svg").contains("<svg"));
    }
}

#[test]
fn bad_input_is_named_with_its_range() {
    for (args, needle) in [
        (vec!["full-car", "bump", "--side", "up"], "side"),
        (vec!["full-car", "frf", "--seat-y", "1.2"], "seat-y"),
        (vec!["full-car", "modal", "--ix", "-5"], "ix"),
        (vec!["full-car", "random", "--coherence", "some"], "coherence"),
        (vec!["full-car", "modal", "--arb-front", "1e9"], "arb-front"),
        (vec!["full-car", "bars", "--coherence", "some"], "coherence"),
        (vec!["full-car", "bars", "--seat-x", "9"], "seat-x"),
    ] {
        let (code, out, err) = qcar(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty() && err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn an_exercise_on_the_full_car_answers_with_its_analyses() {
    let ex =
        json(&["exercise", "--model", "full-car", "--ask", "warp-stiffness,roll-hz", "--arb-front", "20000", "--json"]);
    let modal = json(&["full-car", "modal", "--json", "--arb-front", "20000"]);
    assert_eq!(num(&ex["answers"]["warp-stiffness"]), num(&modal["warp_stiffness_n_per_m"]));
    let roll =
        modal["undamped"].as_array().and_then(|u| u.iter().find(|m| m["mode"] == "roll")).map(|m| num(&m["freq_hz"]));
    assert_eq!(Some(num(&ex["answers"]["roll-hz"])), roll);
    assert!(ex["query"].as_str().is_some_and(|q| q.starts_with("?model=full-car&exercise=1&")), "{}", ex["query"]);
}

#[test]
fn bars_trade_ride_for_roll_stiffness_and_name_this_car() {
    // docs/model.md, "The anti-roll bars' trade": a row per ratio, the car's own bars apart;
    // the bars' roll stiffness is the ratio's; the seat's ride worsens with every step; a seat
    // on the centre line feels none of it.
    let v = json(&["full-car", "bars", "--json", "--arb-front", "20000"]);
    let sweep = v["sweep"].as_array().expect("sweep");
    let ratios: Vec<f64> = v["ratios"].as_array().expect("ratios").iter().map(num).collect();
    assert_eq!(ratios, [0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0]);
    assert_eq!(sweep.len(), ratios.len());
    assert_eq!(num(&v["this_car"]["arb_front_n_m_per_rad"]), 20000.0);
    // EoM's car: springs 17 kN/m on a 1.595 m track, Ks·t²/2 = 21 624.2 N·m/rad at the front.
    let spring_f = 17000.0 * 1.595f64.powi(2) / 2.0;
    for (p, r) in sweep.iter().zip(&ratios) {
        assert!((num(&p["arb_front_n_m_per_rad"]) - r * spring_f).abs() < 1e-6, "{p}");
    }
    let ride: Vec<f64> = sweep.iter().map(|p| num(&p["weighted_seat_accel_m_s2"])).collect();
    assert!(ride.windows(2).all(|w| w[1] > w[0]), "{ride:?}");
    let centre = json(&["full-car", "bars", "--json", "--seat-y", "0"]);
    let on_axis: Vec<f64> =
        centre["sweep"].as_array().expect("sweep").iter().map(|p| num(&p["weighted_seat_accel_m_s2"])).collect();
    assert!(on_axis.iter().all(|a| (a / on_axis[0] - 1.0).abs() < 1e-9), "{on_axis:?}");
    let (code, text, _) = qcar(&["full-car", "bars"]);
    assert_eq!(code, 0);
    assert!(
        text.contains("this car") && text.lines().filter(|l| l.trim_start().starts_with("0.25")).count() == 1,
        "{text}"
    );
    let (_, csv, _) = qcar(&["full-car", "bars", "--csv"]);
    assert_eq!(csv.lines().count(), 9);
}
