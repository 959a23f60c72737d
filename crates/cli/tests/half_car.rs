//! End-to-end tests of `qcar half-car`: the JSON shapes other tools read, docs/model.md's check
//! values (two quarter cars at dynamic index 1, the wheelbase-filtering nulls), and bad input
//! that exits with code 2 naming the flag.

mod common;

use common::{json, num, qcar};

#[test]
fn modal_names_four_modes_and_checks_olley() {
    let v = json(&["half-car", "modal", "--json"]);
    let names: Vec<&str> = v["undamped"].as_array().expect("array").iter().filter_map(|m| m["mode"].as_str()).collect();
    assert_eq!(names, ["bounce", "pitch", "rear_wheel_hop", "front_wheel_hop"]);
    for m in v["undamped"].as_array().expect("array") {
        for key in ["omega_rad_s", "freq_hz", "shape"] {
            assert!(!m[key].is_null(), "undamped.{key}");
        }
        let body = matches!(m["mode"].as_str(), Some("bounce" | "pitch"));
        assert_eq!(m["node_m"].is_null(), !body, "node_m only for the body modes: {m}");
    }
    for key in ["omega_n_rad_s", "omega_d_rad_s", "zeta", "mode"] {
        assert!(!v["damped"][0][key].is_null(), "damped.{key}");
    }
    let fr = &v["flat_ride"];
    for key in ["front_ride_hz", "rear_ride_hz", "dynamic_index", "body_hz", "body_nodes_m"] {
        assert!(!fr[key].is_null(), "flat_ride.{key}");
    }
    let rules: Vec<&str> = fr["olley"].as_array().expect("array").iter().filter_map(|o| o["rule"].as_str()).collect();
    assert_eq!(rules, ["front_softer", "bounce_near_pitch", "below_1_3_hz"]);
    // A front stiffer than the rear breaks the first rule.
    let stiff = json(&["half-car", "modal", "--json", "--ks-front", "30000"]);
    assert_eq!(stiff["flat_ride"]["olley"][0]["holds"], false);
    assert_eq!(num(&stiff["parameters"]["ks-front"]), 30000.0);
    // Damped modes give their point of least motion, not a "node".
    assert!(v["damped"][0]["node_m"].is_null() && num(&v["damped"][0]["least_motion_m"]) < 0.0);
}

#[test]
fn near_dynamic_index_one_the_body_modes_are_named_by_their_ends() {
    let v = json(&["half-car", "modal", "--json", "--iy", "870"]);
    let names: Vec<&str> = v["undamped"].as_array().expect("array").iter().filter_map(|m| m["mode"].as_str()).collect();
    assert_eq!(names, ["front_end", "rear_end", "rear_wheel_hop", "front_wheel_hop"]);
    let fr = &v["flat_ride"];
    assert_eq!(fr["body_modes"], serde_json::json!(["front_end", "rear_end"]));
    assert!((num(&fr["centre_product_m2"]) + 870.0 / 420.0).abs() < 1e-12);
    let (_, table, _) = qcar(&["half-car", "modal", "--iy", "870"]);
    assert!(table.contains("named by the end that moves") && table.contains("front-end motion 1.057 Hz"), "{table}");
    // An exercise asking for this car's bounce says why there is none.
    let (code, _, err) = qcar(&["exercise", "--model", "half-car", "--ask", "bounce-hz", "--iy", "870"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("front-end and rear-end"), "{err}");
}

#[test]
fn dynamic_index_one_is_two_quarter_cars() {
    let v = json(&["half-car", "modal", "--json", "--preset", "report-corners"]);
    let omegas: Vec<f64> = v["undamped"].as_array().expect("array").iter().map(|m| num(&m["omega_rad_s"])).collect();
    // docs/model.md's 8.65257 and 69.0679 rad/s, each twice: half a unit of the last digit.
    for (w, (want, half_unit)) in
        omegas.iter().zip([(8.65257, 5e-6), (8.65257, 5e-6), (69.0679, 5e-5), (69.0679, 5e-5)])
    {
        assert!((w - want).abs() <= half_unit, "{w} vs {want}");
    }
    assert!((num(&v["flat_ride"]["dynamic_index"]) - 1.0).abs() < 1e-12);
    let b = json(&["half-car", "bump", "--json", "--preset", "report-corners"]);
    for axle in ["front", "rear"] {
        let m = &b["metrics"][axle];
        assert!((num(&m["peak_sprung_accel_m_s2"]) - 7.456).abs() <= 5e-4, "{axle}: {m}");
        assert!((num(&m["peak_unsprung_accel_m_s2"]) - 71.09).abs() <= 5e-3, "{axle}");
        assert!((num(&m["airborne_time_s"]) * 1e3 - 13.1).abs() <= 0.05, "{axle}");
    }
    for key in ["peak_heave_accel_m_s2", "peak_pitch_accel_rad_s2", "peak_pitch_rad"] {
        assert!(!b["metrics"][key].is_null(), "metrics.{key}");
    }
    let events = b["events"].as_array().expect("array");
    assert!(events.iter().all(|e| matches!(e["axle"].as_str(), Some("front" | "rear"))));
    let series = &b["series"];
    for key in ["t_s", "heave_m", "pitch_rad", "body_accel_front_m_s2", "in_contact_rear"] {
        assert_eq!(series[key].as_array().map(Vec::len), Some(2001), "series.{key}");
    }
}

#[test]
fn frf_shows_the_wheelbase_filtering_nulls() {
    // L = 2.5 m at 20 m/s: heave null at 4 Hz, pitch null at 8 Hz (docs/model.md).
    let v =
        json(&["half-car", "frf", "--json", "--preset", "report-corners", "--speed", "20", "--freqs-hz", "3,4,8,9"]);
    assert_eq!(num(&v["speed_m_s"]), 20.0);
    let heave = v["outputs"]["heave"]["mag"].as_array().expect("array");
    let pitch = v["outputs"]["pitch"]["mag"].as_array().expect("array");
    assert!(num(&heave[1]) < 1e-12 * num(&heave[0]), "heave null at 4 Hz");
    assert!(num(&pitch[2]) < 1e-12 * num(&pitch[3]), "pitch null at 8 Hz");
    for key in [
        "heave",
        "pitch",
        "body_accel_front",
        "body_accel_rear",
        "body_accel_seat",
        "travel_front",
        "travel_rear",
        "tire_force_front",
        "tire_force_rear",
    ] {
        assert_eq!(v["outputs"][key]["phase_deg"].as_array().map(Vec::len), Some(4), "{key}");
    }
    assert_eq!(num(&v["wheelbase_nulls_hz"]["heave"][0]), 4.0);
    assert_eq!(num(&v["wheelbase_nulls_hz"]["pitch"][0]), 8.0);
}

#[test]
fn frf_lists_resonances_not_the_lobes_between_the_nulls() {
    // At 10 m/s the heave curve has a lobe every V/L = 4 Hz up to 100 Hz; the peaks listed are
    // the car's resonances (docs/model.md, "Resonances, not lobes"): body and wheel, each near
    // a natural frequency of `qcar half-car modal`.
    let v = json(&["half-car", "frf", "--json", "--speed", "10"]);
    let modes = json(&["half-car", "modal", "--json"]);
    let freqs: Vec<f64> = modes["undamped"].as_array().expect("modes").iter().map(|m| num(&m["freq_hz"])).collect();
    let peaks = v["peaks"].as_array().expect("peaks");
    let heave: Vec<f64> = peaks.iter().filter(|p| p["output"] == "heave").map(|p| num(&p["freq_hz"])).collect();
    assert!(!heave.is_empty() && heave.len() <= 4, "heave peaks {heave:?}");
    for p in peaks {
        let f = num(&p["freq_hz"]);
        assert!(freqs.iter().any(|m| (f / m - 1.0).abs() < 0.3), "{p} near none of {freqs:?}");
    }
    let (_, text, _) = qcar(&["half-car", "frf", "--speed", "10"]);
    assert!(text.contains("Resonances: the maxima of each output's envelope"), "{text}");
}

#[test]
fn random_gives_both_axles_and_the_seat() {
    let v = json(&["half-car", "random", "--json", "--class", "D", "--seat", "-0.5"]);
    assert_eq!(v["road_class"], "D");
    let rms = &v["rms"];
    assert_eq!(num(&rms["seat_m"]), -0.5);
    for key in ["heave_m", "pitch_rad", "seat_accel_m_s2", "weighted_seat_accel_m_s2", "comfort"] {
        assert!(!rms[key].is_null(), "rms.{key}");
    }
    for axle in ["front", "rear"] {
        for key in
            ["body_accel_m_s2", "weighted_body_accel_m_s2", "travel_m", "dynamic_tire_load_n", "damper_velocity_m_s"]
        {
            assert!(num(&rms[axle][key]) > 0.0, "rms.{axle}.{key}");
        }
    }
}

#[test]
fn csv_and_svg_are_written() {
    let (code, csv, err) = qcar(&["half-car", "bump", "--csv", "--duration", "0.5"]);
    assert_eq!(code, 0, "{err}");
    let header = csv.lines().next().expect("a header");
    assert!(header.starts_with("t_s,z0_front_m,z0_rear_m,heave_m,pitch_rad"), "{header}");
    let dir = std::env::temp_dir().join(format!("qcar-half-car-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp dir");
    for (args, name) in [
        (vec!["half-car", "plot", "frf", "--output", "pitch", "--speed", "20"], "frf.svg"),
        (vec!["half-car", "plot", "bump", "--chart", "pitch"], "bump.svg"),
    ] {
        let path = dir.join(name);
        let path_text = path.to_string_lossy().into_owned();
        let mut a = args.clone();
        a.extend(["--svg", &path_text]);
        let (code, _, err) = qcar(&a);
        assert_eq!(code, 0, "{a:?}: {err}");
        let svg = std::fs::read_to_string(&path).expect("written");
        assert!(svg.starts_with("<svg") && svg.contains("</svg>"), "{name}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn bad_input_exits_2_naming_the_flag_and_its_range() {
    for (args, needle) in [
        (vec!["half-car", "bump", "--ks-front", "-1"], "ks-front"),
        (vec!["half-car", "modal", "--iy", "nan"], "iy"),
        (vec!["half-car", "frf", "--seat", "2"], "seat"),
        (vec!["half-car", "bump", "--stop-gap-compression-rear", "0"], "stop-gap-compression-rear"),
        (vec!["half-car", "modal", "--ms", "300"], "--ms"),
        (vec!["half-car", "bump", "--preset", "nope"], "preset"),
    ] {
        let (code, out, err) = qcar(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty(), "{args:?}: nothing on stdout");
        assert!(err.contains(needle) && err.lines().count() == 1, "{args:?}: {err}");
    }
}

#[test]
fn a_law_on_each_axle_and_the_quarter_car_under_its_own_name() {
    // `qcar half-car bump --control …`: the seam's bump with the law on each axle.
    let v = json(&["half-car", "bump", "--json", "--control", "skyhook-ideal"]);
    assert_eq!(v["control"]["law"], "skyhook-ideal");
    for axle in ["front", "rear"] {
        assert!(num(&v["actuators"][axle]["work_j"]).is_finite(), "{axle}");
        assert!(num(&v["actuators"][axle]["peak_force_n"]) > 0.0, "{axle}");
        assert_eq!(v["series"][format!("control_force_{axle}_n")].as_array().map(Vec::len), Some(2001));
    }
    // The LQR's gains are each axle's (its quarter car's), different front and rear.
    let lqr = json(&["half-car", "bump", "--json", "--control", "lqr"]);
    assert_ne!(lqr["control"]["gains"]["front"], lqr["control"]["gains"]["rear"]);
    // On the random road the law rides the time-domain run only: without it, a usage error.
    let (code, out, err) = qcar(&["half-car", "random", "--control", "lqr"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert!(err.contains("give --time-domain"), "{err}");
    let r = json(&["half-car", "random", "--json", "--control", "skyhook", "--time-domain", "--duration", "10"]);
    assert!(num(&r["time_domain"]["front"]["body_accel_m_s2"]) > 0.0);
    assert_eq!(r["control"]["law"], "skyhook");
    // `qcar quarter-car …` is the top level's `qcar …`, flag for flag and number for number.
    for line in [&["modal", "--json"][..], &["bump", "--json", "--cr", "800"], &["frf", "--json", "--points", "20"]] {
        let named: Vec<&str> = std::iter::once("quarter-car").chain(line.iter().copied()).collect();
        assert_eq!(json(line), json(&named), "{line:?}");
    }
    let (code, _, err) = qcar(&["quarter-car", "bump", "--mass", "400"]);
    assert_eq!(code, 2);
    assert!(err.contains("unexpected argument '--mass'"), "{err}");
}

#[test]
fn repeated_body_modes_are_said_in_the_table_and_the_json() {
    // The lecturer's read: at dynamic index 1 on equal corners the two body modes share one
    // frequency, and any combination of them is a mode; the preset was said to centre them
    // over the axles while the solver returned pure heave and pure pitch.
    let v = json(&["half-car", "modal", "--preset", "report-corners", "--json"]);
    assert_eq!(v["body_modes_repeated"], true);
    assert_eq!(json(&["half-car", "modal", "--json"])["body_modes_repeated"], false);
    let (code, out, _) = qcar(&["half-car", "modal", "--preset", "report-corners"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("The two body modes are repeated (one frequency): any combination of them is a mode"),
        "{out}"
    );
}

#[test]
fn an_undamped_cars_damping_ratios_print_as_zero_not_minus_zero() {
    let args = ["half-car", "modal", "--cc-front", "0", "--cr-front", "0", "--cc-rear", "0", "--cr-rear", "0"];
    let (code, out, _) = qcar(&[&args[..], &["--ct-front", "0", "--ct-rear", "0"]].concat());
    assert_eq!(code, 0);
    assert!(!out.contains("-0.00000") && out.contains(" 0.00000"), "{out}");
}

#[test]
fn a_law_on_each_axle_is_checked_on_the_coupled_car() {
    let v = json(&["half-car", "bump", "--control", "groundhook-ideal", "--c-ground", "20000", "--json"]);
    let cl = &v["control"]["closed_loop"];
    assert_eq!(cl["stable"], false);
    assert!(num(&cl["max_real_per_s"]) > 0.3, "{cl}");
    assert_eq!(cl["poles"].as_array().map(Vec::len), Some(8), "the four-degree-of-freedom car's eight poles");
    let (_, table, _) = qcar(&["half-car", "bump", "--control", "groundhook-ideal", "--c-ground", "20000"]);
    assert!(table.contains("closed loop UNSTABLE"), "{table}");
    let sky = json(&["half-car", "bump", "--control", "skyhook-ideal", "--json"]);
    assert_eq!(sky["control"]["closed_loop"]["stable"], true);
    // A semi-active damper has no linear closed loop, and says none.
    let semi = json(&["half-car", "bump", "--control", "skyhook", "--json"]);
    assert!(semi["control"]["closed_loop"].is_null());
}

#[test]
fn sweep_runs_the_bump_at_each_speed_and_marks_the_null_speeds() {
    let v = json(&["half-car", "sweep", "--from", "3", "--to", "9", "--points", "7", "--json"]);
    let s = &v["sweep"];
    let speeds: Vec<f64> = s["points"].as_array().expect("points").iter().map(|p| num(&p["speed_m_per_s"])).collect();
    assert_eq!(speeds, [3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    // Jazar's car: the bounce null 2·L·f_b = 6.389 m/s and the pitch null L·f_p = 4.200 m/s in range.
    let (fb, fp) = (num(&s["body_hz"][0]), num(&s["body_hz"][1]));
    assert!((num(&s["bounce_null_speeds_m_per_s"][0]) - 2.0 * 2.87 * fb).abs() < 1e-12);
    assert!((num(&s["pitch_null_speeds_m_per_s"][0]) - 2.87 * fp).abs() < 1e-12);
    // Each speed's peaks are the bump test's at that speed.
    let at5 =
        json(&["half-car", "bump", "--speed", "5", "--duration", &format!("{}", (2.87 + 1.95) / 5.0 + 3.0), "--json"]);
    assert_eq!(num(&s["points"][2]["peak_pitch_accel_rad_s2"]), num(&at5["metrics"]["peak_pitch_accel_rad_s2"]));
    let (_, table, _) = qcar(&["half-car", "sweep", "--points", "3"]);
    assert!(table.contains("bounce V = 2·L·f_b/(2k + 1)") && table.contains("6.389 m/s (23.0 km/h)"), "{table}");
    let csv = qcar(&["half-car", "sweep", "--points", "3", "--csv"]).1;
    assert_eq!(csv.lines().count(), 4);
    for (args, says) in [
        (vec!["half-car", "sweep", "--from", "30", "--to", "10"], "must be below --to"),
        (vec!["half-car", "sweep", "--to", "900"], "--to: "),
        (vec!["half-car", "sweep", "--points", "1"], "allowed 2 to 200"),
        (vec!["half-car", "sweep", "--speed", "3"], "--speed"),
        (vec!["half-car", "sweep", "--start", "unloaded-springs"], "--start"),
        (vec!["half-car", "sweep", "--from", "0.5", "--length", "11"], "lowest speed = 0.5 m/s"),
    ] {
        let (code, _, err) = qcar(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}
