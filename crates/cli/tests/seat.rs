//! End-to-end tests of `qcar seat`: the JSON keys other tools read (as the seat's issue lists
//! them), the published check values (the report car with its seat: 1.1303, 2.8904, 10.9927 Hz
//! and SEAT 70.33 % on class C at 20 m/s), a seat bolted down being the quarter car with the
//! added mass, the occupant's models and file, and bad input named with its range (exit 2).

mod common;

use common::{json, num, qcar};

#[test]
fn modal_names_its_modes_and_meets_the_published_frequencies() {
    let v = json(&["seat", "modal", "--json"]);
    let u = v["undamped"].as_array().expect("array");
    let names: Vec<&str> = u.iter().filter_map(|m| m["mode"].as_str()).collect();
    assert_eq!(names, ["body_bounce", "seat_bounce", "wheel_hop"]);
    for (m, want) in u.iter().zip([1.1303, 2.8904, 10.9927]) {
        assert!((num(&m["freq_hz"]) - want).abs() < 5e-5, "{m}");
        assert_eq!(m["shape"].as_array().map(Vec::len), Some(3));
    }
    for key in ["mode", "omega_n_rad_s", "omega_d_rad_s", "zeta"] {
        assert!(!v["damped"][0][key].is_null(), "damped.{key}");
    }
    // Giacomin's one-mass body adds the head's mode, near 4–5 Hz on the seat.
    let g = json(&["seat", "modal", "--json", "--occupant", "giacomin"]);
    let names: Vec<&str> = g["undamped"].as_array().expect("array").iter().filter_map(|m| m["mode"].as_str()).collect();
    assert!(names.contains(&"head"), "{names:?}");
    assert_eq!(g["occupant"]["model"], "giacomin");
}

#[test]
fn random_has_the_floors_keys_and_the_seats_with_the_published_seat_value() {
    let v = json(&["seat", "random", "--json", "--class", "C", "--speed", "20"]);
    for key in ["weighted_sprung_accel_m_s2", "sprung_accel_m_s2", "travel_m", "dynamic_tire_load_n", "comfort"] {
        assert!(!v["rms"][key].is_null(), "rms.{key}");
    }
    let s = &v["rms"]["seat"];
    for key in ["accel_m_s2", "weighted_accel_m_s2", "weighted_head_accel_m_s2", "travel_m", "seat_value_percent"] {
        assert!(s[key].is_f64(), "rms.seat.{key}");
    }
    assert!((num(&s["seat_value_percent"]) - 70.33).abs() < 5e-3, "{s}");
    let ratio = num(&s["weighted_accel_m_s2"]) / num(&v["rms"]["weighted_sprung_accel_m_s2"]);
    assert!((100.0 * ratio - num(&s["seat_value_percent"])).abs() < 1e-9);
}

#[test]
fn a_seat_bolted_down_is_the_quarter_car_with_the_added_mass() {
    // The table's stiffest seat (1e8 N/m): its mode near 200 Hz, far above the Wk band and the
    // corner; the floor's numbers are the quarter car's with Ms + m_seat + m_occupant = 330 kg
    // to the seat's compliance (0.2 %).
    let seat = json(&["seat", "random", "--json", "--seat-ks", "1e8"]);
    let qc = json(&["random", "--json", "--ms", "330"]);
    let (a, b) = (num(&seat["rms"]["weighted_sprung_accel_m_s2"]), num(&qc["rms"]["weighted_sprung_accel_m_s2"]));
    assert!((a / b - 1.0).abs() < 2e-3, "{a} vs {b}");
    assert!((num(&seat["rms"]["seat"]["seat_value_percent"]) - 100.0).abs() < 0.2);
    let sb = json(&["seat", "bump", "--json", "--seat-ks", "1e8"]);
    let qb = json(&["bump", "--json", "--ms", "330"]);
    let (a, b) = (num(&sb["metrics"]["peak_sprung_accel_m_s2"]), num(&qb["metrics"]["peak_sprung_accel_m_s2"]));
    assert!((a / b - 1.0).abs() < 5e-3, "{a} vs {b}");
}

#[test]
fn frf_has_every_output_the_transmissibilities_and_iso_5982s_body() {
    let v = json(&["seat", "frf", "--json", "--occupant", "giacomin"]);
    let n = v["freq_hz"].as_array().map_or(0, Vec::len);
    for key in [
        "floor_accel",
        "seat_accel",
        "head_accel",
        "seat_travel",
        "travel",
        "tire_force",
        "seat_transmissibility",
        "stht",
    ] {
        let o = &v["outputs"][key];
        assert_eq!(o["mag"].as_array().map(Vec::len), Some(n), "outputs.{key}.mag");
        assert_eq!(o["phase_deg"].as_array().map(Vec::len), Some(n), "outputs.{key}.phase_deg");
    }
    // The ratio is the ratio of the curves.
    let at = |k: &str, i: usize| num(&v["outputs"][k]["mag"][i]);
    for i in [0, n / 2, n - 1] {
        assert!((at("seat_transmissibility", i) - at("seat_accel", i) / at("floor_accel", i)).abs() < 1e-9);
    }
    let target = &v["iso5982_stht"];
    let f: Vec<f64> = target["freq_hz"].as_array().expect("array").iter().map(num).collect();
    assert!(!f.is_empty() && f.iter().all(|f| (0.5..=20.0).contains(f)));
}

#[test]
fn bump_has_the_quarter_cars_keys_and_the_seats_with_its_stops_and_the_spine() {
    let v = json(&[
        "seat",
        "bump",
        "--json",
        "--preset",
        "soft-seat-stops",
        "--shape",
        "pothole",
        "--height",
        "0.1",
        "--length",
        "1",
        "--speed",
        "5",
    ]);
    for key in ["peak_sprung_accel_m_s2", "min_tire_force_n", "max_compression_m", "vdv_m_s1_75"] {
        assert!(!v["metrics"][key].is_null(), "metrics.{key}");
    }
    let s = &v["metrics"]["seat"];
    for key in [
        "peak_accel_m_s2",
        "peak_head_accel_m_s2",
        "max_compression_m",
        "max_extension_m",
        "peak_stop_force_n",
        "stop_contacts",
        "vdv_m_s1_75",
        "seat_value_vdv_percent",
        "spine_dose_m_s2",
    ] {
        assert!(!s[key].is_null(), "metrics.seat.{key}");
    }
    assert!(num(&s["stop_contacts"]) >= 1.0, "the soft seat reaches its stops over the pothole: {s}");
    assert!(num(&s["peak_stop_force_n"]) > 0.0);
    let kinds: Vec<&str> = v["events"].as_array().expect("array").iter().filter_map(|e| e["kind"].as_str()).collect();
    assert!(kinds.iter().any(|k| k.starts_with("seat_stop_")), "{kinds:?}");
    for c in ["seat_accel_m_s2", "head_accel_m_s2", "seat_travel_m", "seat_stop_force_n"] {
        assert_eq!(v["series"][c].as_array().map(Vec::len), v["series"]["t_s"].as_array().map(Vec::len), "series.{c}");
    }
}

#[test]
fn an_occupant_file_is_read_and_bad_ones_named() {
    let dir = std::env::temp_dir().join(format!("qcar-seat-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let good = dir.join("two.json");
    std::fs::write(
        &good,
        r#"{"masses_kg": [40, 6], "links": [[0, -1, 45000, 1000], [1, 0, 90000, 400]], "rigid_kg": 25}"#,
    )
    .expect("write");
    let v = json(&["seat", "modal", "--json", "--occupant-file", good.to_str().expect("path")]);
    assert_eq!(v["occupant"]["model"], "file");
    assert_eq!(num(&v["occupant"]["total_kg"]), 71.0);
    assert_eq!(v["undamped"].as_array().map(Vec::len), Some(5));
    let bad = dir.join("bad.json");
    std::fs::write(&bad, r#"{"masses_kg": [40], "links": [[0, -3, 45000, 1000]]}"#).expect("write");
    let (code, _, err) = qcar(&["seat", "modal", "--occupant-file", bad.to_str().expect("path")]);
    assert_eq!(code, 2);
    assert!(err.contains("links[0] j = -3: allowed -1 (the seat) to 0"), "{err}");
    let (code, _, err) =
        qcar(&["seat", "modal", "--occupant-file", good.to_str().expect("path"), "--occupant-mass", "80"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--occupant-mass"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_is_named_with_its_range() {
    for (args, says) in [
        (vec!["seat", "modal", "--seat-mass", "-1"], "seat-mass"),
        (vec!["seat", "modal", "--seat-ks", "nan"], "seat-ks"),
        (vec!["seat", "bump", "--seat-stop-gap-compression", "5"], "seat-stop-gap-compression"),
        (vec!["seat", "modal", "--occupant", "nobody"], "allowed rigid, giacomin"),
        (vec!["seat", "modal", "--occupant", "boileau-rakheja"], "not offered"),
        (vec!["seat", "modal", "--occupant-file", "/no/such/file.json"], "cannot read it"),
        (vec!["seat", "bump", "--control", "skyhook"], "--control"),
    ] {
        let (code, _, err) = qcar(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

#[test]
fn the_charts_are_drawn() {
    let dir = std::env::temp_dir();
    for (args, file) in [
        (vec!["seat", "plot", "frf", "--occupant", "giacomin"], "qcar-seat-frf.svg"),
        (vec!["seat", "plot", "bump", "--chart", "seat-travel"], "qcar-seat-bump.svg"),
    ] {
        let path = dir.join(format!("{}-{file}", std::process::id()));
        let p = path.to_str().expect("path").to_string();
        let mut a = args.clone();
        a.extend(["--svg", p.as_str()]);
        let (code, _, err) = qcar(&a);
        assert_eq!(code, 0, "{err}");
        let svg = std::fs::read_to_string(&path).expect("written");
        assert!(svg.contains("<svg"), "{file}");
        let _ = std::fs::remove_file(&path);
    }
}
