//! `--control` on `frf` and `random`: the laws' JSON, the invariant points, the trade-off, and
//! the usage errors that name the flag.

mod common;

use common::{json, num, qcar};

#[test]
fn every_linear_law_keeps_the_invariant_point_of_body_acceleration() {
    // Ct = 0: at ω = √(Kt/Mu) every law gives |z̈s/z0| = Kt/Ms = 750 s⁻² (docs/model.md); the
    // CLI's frequency list takes the point itself, to 1e-9 relative.
    let f = (180_000.0f64 / 42.0).sqrt() / std::f64::consts::TAU;
    let freqs = format!("{f}");
    for law in ["passive", "skyhook-ideal", "groundhook-ideal", "hybrid-ideal", "lqr"] {
        let v = json(&["frf", "--ct", "0", "--control", law, "--freqs-hz", &freqs, "--json"]);
        let mag = num(&v["outputs"]["sprung_accel"]["mag"][0]);
        assert!((mag / 750.0 - 1.0).abs() < 1e-9, "{law}: {mag}");
        if law != "passive" {
            assert_eq!(v["control"]["law"], law);
            assert_eq!(num(&v["control"]["invariant_points"]["body_accel_per_road_s2"]), 750.0);
            assert!(v["outputs"]["control_force"]["mag"][0].is_number(), "{law}: the control force is an output");
        } else {
            assert!(v.get("control").is_none(), "the passive JSON is unchanged");
        }
    }
}

#[test]
fn lqr_prints_its_gains_and_random_its_actuator() {
    let v = json(&["random", "--control", "lqr", "--class", "C", "--speed", "20", "--json"]);
    let c = &v["control"];
    assert_eq!(c["gains"].as_array().map(Vec::len), Some(4));
    assert!(num(&c["riccati_residual"]) < 1e-9);
    assert!(num(&c["closed_loop_abscissa_per_s"]) < 0.0);
    assert!(num(&c["rms_control_force_n"]) > 0.0);
    let share = num(&c["power_share"]);
    assert!((0.0..=1.0).contains(&share));
    // What a non-regenerative actuator supplies, beside the mean that hides it.
    assert!(num(&c["positive_power_w"]) > num(&c["mean_power_w"]).max(0.0));
    let (_, table, _) = qcar(&["random", "--control", "lqr"]);
    assert!(table.contains("E[max(u·v, 0)]") && table.contains("estimator"), "{table}");
    // The same rms keys as the passive car's.
    let passive = json(&["random", "--class", "C", "--speed", "20", "--json"]);
    let keys = |v: &serde_json::Value| v["rms"].as_object().map(|o| o.keys().cloned().collect::<Vec<_>>());
    assert_eq!(keys(&v), keys(&passive));
    // Skyhook is more comfortable than passive on the same road.
    let sky = json(&["random", "--control", "skyhook-ideal", "--class", "C", "--speed", "20", "--json"]);
    let w = |v: &serde_json::Value| num(&v["rms"]["weighted_sprung_accel_m_s2"]);
    assert!(w(&sky) < w(&passive), "{} vs {}", w(&sky), w(&passive));
}

#[test]
fn the_tradeoff_has_a_front_per_law() {
    let v = json(&["random", "--tradeoff", "--json"]);
    let fronts = v["tradeoff"].as_array().expect("fronts");
    let laws: Vec<&str> = fronts.iter().filter_map(|f| f["law"].as_str()).collect();
    assert_eq!(laws, ["passive", "skyhook-ideal", "groundhook-ideal", "hybrid-ideal", "lqr", "lqr"]);
    // The last LQR front is the Wk-weighted one (the key only on it).
    let wk: Vec<bool> = fronts.iter().map(|f| f["wk_weighted_cost"] == true).collect();
    assert_eq!(wk, [false, false, false, false, false, true]);
    assert!(fronts[..5].iter().all(|f| f.get("wk_weighted_cost").is_none()), "the other fronts' JSON as it was");
    for f in fronts {
        let n = |k: &str| f[k].as_array().map_or(0, Vec::len);
        assert_eq!(n("points") + n("unstable"), 15, "{}", f["law"]);
        // Only the groundhook past its crossing (≈ 4.45 kN·s/m) loses designs to instability.
        let expect_unstable = f["law"] == "groundhook-ideal";
        assert_eq!(n("unstable") > 0, expect_unstable, "{}", f["law"]);
    }
    let (code, out, _) = qcar(&["random", "--tradeoff"]);
    assert_eq!(code, 0);
    assert!(out.contains("Trade-off") && out.contains("LQR active (lqr-tire-weight)"), "{out}");
    assert!(out.contains("LQR active, Wk-weighted cost (lqr-tire-weight)"), "{out}");
    // A free force has no Wk-weighted design: its front is left out, the others stay.
    let free = json(&["random", "--tradeoff", "--json", "--control", "lqr", "--lqr-force-weight", "0"]);
    assert_eq!(free["tradeoff"].as_array().map(Vec::len), Some(5));
    assert!(out.contains("unstable (no RMS exists), left out: c-ground ="), "{out}");
}

#[test]
fn a_bad_control_flag_is_named() {
    for (args, says) in [
        (vec!["frf", "--c-sky", "100"], "--c-sky: the passive law does not read it"),
        (vec!["frf", "--control", "skyhook-ideal", "--c-sky", "-5"], "allowed 0 to 20000 N·s/m"),
        (vec!["frf", "--control", "lqr", "--lqr-travel-weight", "0"], "allowed 1 to 1000000000"),
        (vec!["frf", "--control", "sky"], "invalid value 'sky' for '--control"),
        (vec!["random", "--control", "lqr", "--force-limit", "100"], "--force-limit: only the time-domain run"),
    ] {
        let (code, out, err) = qcar(&args);
        assert_eq!(code, 2, "{args:?}: {out}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

#[test]
fn bump_runs_each_law_with_its_actuator() {
    let passive = json(&["bump", "--json"]);
    assert!(passive.get("actuator").is_none() && passive["series"].get("control_force_n").is_none());
    for law in ["skyhook-ideal", "groundhook-ideal", "hybrid-ideal", "lqr"] {
        let v = json(&["bump", "--control", law, "--json"]);
        assert_eq!(v["control"]["law"], law);
        let a = &v["actuator"];
        assert!(num(&a["peak_force_n"]) > 0.0, "{law}");
        // The balance closes with the actuator's work while the tire stays on the road (a lift-off
        // with the tire damped leaves its spring's energy at that instant as a residual).
        let small = json(&["bump", "--control", law, "--height", "0.02", "--json"]);
        assert_eq!(num(&small["metrics"]["n_liftoffs"]), 0.0);
        let r = num(&small["actuator"]["energy_residual_j"]);
        assert!(r.abs() < 1e-6 * num(&small["actuator"]["work_j"]).abs().max(1.0), "{law}: {r}");
        assert!(v["series"]["control_force_n"].as_array().is_some_and(|s| s.len() == 2001), "{law}");
    }
    // Skyhook softens the body's motion after the bump: a smaller peak extension than passive.
    let sky = json(&["bump", "--control", "skyhook-ideal", "--c-sky", "4000", "--json"]);
    let ext = |v: &serde_json::Value| num(&v["metrics"]["max_extension_m"]);
    assert!(ext(&sky) < ext(&passive), "{} vs {}", ext(&sky), ext(&passive));
    // The limit holds.
    let v = json(&["bump", "--control", "lqr", "--force-limit", "300", "--json"]);
    assert!(num(&v["actuator"]["peak_force_n"]) <= 300.0 + 1e-9);
    let (code, _, err) = qcar(&["bump", "--force-limit", "300"]);
    assert_eq!(code, 2);
    assert!(err.contains("--force-limit: the passive car has no actuator"), "{err}");
}

#[test]
fn random_runs_a_law_in_the_time_domain() {
    // A smooth road and a symmetric damper: the controlled run's RMS is its linear expectation
    // (the controlled car's) within a few per cent (docs/model.md).
    let args = [
        "random",
        "--control",
        "skyhook-ideal",
        "--class",
        "A",
        "--speed",
        "20",
        "--time-domain",
        "--cc",
        "1000",
        "--cr",
        "1000",
        "--json",
    ];
    let v = json(&args);
    let td = &v["time_domain"];
    let (got, want) = (num(&td["rms"]["sprung_accel_m_s2"]), num(&td["linear_expectation"]["sprung_accel_m_s2"]));
    assert!((got / want - 1.0).abs() < 0.1, "{got} vs {want}");
    // And not the passive car's expectation.
    let passive =
        json(&["random", "--class", "A", "--speed", "20", "--time-domain", "--cc", "1000", "--cr", "1000", "--json"]);
    assert!(num(&passive["time_domain"]["linear_expectation"]["sprung_accel_m_s2"]) > 1.2 * want);
}

#[test]
fn plot_draws_a_law_against_the_passive_car_with_the_invariant_points() {
    let path = std::env::temp_dir().join(format!("qcar-control-{}.svg", std::process::id()));
    let p = path.to_string_lossy().into_owned();
    let (code, _, err) = qcar(&["plot", "frf", "--control", "skyhook-ideal", "--output", "sprung_accel", "--svg", &p]);
    assert_eq!(code, 0, "{err}");
    let svg = std::fs::read_to_string(&path).expect("written");
    std::fs::remove_file(&path).ok();
    for label in ["Skyhook (ideal)", "passive", "invariant z̈s", "invariant travel"] {
        assert!(svg.contains(label), "{label} missing");
    }
    let (code, _, err) = qcar(&["plot", "frf", "--control", "lqr", "--report-view", "--svg", &p]);
    assert_eq!(code, 2);
    assert!(err.contains("--report-view: the report's figure is of the passive car"), "{err}");
}

#[test]
fn plot_draws_the_tradeoff_with_every_law() {
    let path = std::env::temp_dir().join(format!("qcar-tradeoff-{}.svg", std::process::id()));
    let p = path.to_string_lossy().into_owned();
    let (code, _, err) = qcar(&["plot", "tradeoff", "--control", "lqr", "--class", "D", "--speed", "25", "--svg", &p]);
    assert_eq!(code, 0, "{err}");
    let svg = std::fs::read_to_string(&path).expect("written");
    std::fs::remove_file(&path).ok();
    for label in [
        "Passive, Cs",
        "Skyhook (ideal), c_sky",
        "Groundhook (ideal)",
        "Hybrid (ideal)",
        "LQR active, q_tire",
        "LQR active, Wk-weighted cost, q_tire",
        "this car, passive",
    ] {
        assert!(svg.contains(label), "{label} missing");
    }
}

#[test]
fn a_semi_active_damper_runs_in_the_bump_and_is_refused_where_it_has_no_meaning() {
    for law in ["skyhook", "skyhook-on-off", "groundhook", "add"] {
        let v = json(&["bump", "--control", law, "--json"]);
        assert_eq!(v["control"]["law"], law);
        assert!(v["actuator"]["force_limit_n"].is_null(), "{law}: bounded by its c range, not a force limit");
        assert!(num(&v["actuator"]["work_j"]) < 0.0, "{law}: a damper only dissipates");
        let power = v["series"]["control_power_w"].as_array().expect("series");
        assert!(power.iter().all(|p| num(p) <= 0.0), "{law}: u·v ≤ 0 at every sample");
        let c = v["series"]["damper_coeff_n_s_per_m"].as_array().expect("series");
        assert!(c.iter().all(|k| (200.0..=3000.0).contains(&num(k))), "{law}: c within [c_min, c_max]");
    }
    for (args, says) in [
        (vec!["bump", "--control", "skyhook", "--c-min", "4000"], "c_min = 4000 N·s/m is above c_max = 3000"),
        (vec!["bump", "--control", "skyhook", "--force-limit", "100"], "limited by --c-min and --c-max"),
        (vec!["frf", "--control", "skyhook"], "skyhook is a semi-active damper"),
        (vec!["random", "--control", "add", "--force-limit", "100"], "limited by --c-min and --c-max"),
        (
            vec!["bump", "--control", "skyhook-ideal", "--c-min", "100"],
            "--c-min: the skyhook-ideal law does not read it",
        ),
    ] {
        let (code, _, err) = qcar(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

#[test]
fn a_semi_active_damper_rides_the_random_road_in_the_time_domain() {
    // Its RMS can only come from the nonlinear run, so `random` runs it without --time-domain;
    // the linear figures beside it are the passive car's, and said to be.
    let passive = json(&["random", "--time-domain", "--json"]);
    for law in ["skyhook", "skyhook-on-off", "groundhook", "add"] {
        let v = json(&["random", "--control", law, "--json"]);
        assert_eq!(v["control"]["law"], law);
        assert!(v["control"]["linear_figures"].as_str().is_some_and(|s| s.contains("passive car's")));
        let (td, p) = (&v["time_domain"], &passive["time_domain"]);
        assert_eq!(td["seed"], p["seed"], "{law}: the same road");
        assert_eq!(td["linear_expectation"], p["linear_expectation"], "{law}: the passive car's expectation");
        let (a, a0) = (num(&td["rms"]["shocks"]["weighted_rms_m_s2"]), num(&p["rms"]["shocks"]["weighted_rms_m_s2"]));
        assert!(a > 0.0 && (a / a0 - 1.0).abs() > 0.02, "{law}: the damper changes the ride ({a} vs {a0})");
        // The car's damper (and its knee) is replaced: no share beyond a knee it does not have.
        assert!(td["rms"]["above_knee_fraction"].is_null(), "{law}: {}", td["rms"]["above_knee_fraction"]);
        let (_, table, _) = qcar(&["random", "--control", law]);
        assert!(table.contains("airborne") && !table.contains("damper beyond the knee"), "{law}: {table}");
    }
    assert!(num(&passive["time_domain"]["rms"]["above_knee_fraction"]) > 0.2);
    // Skyhook's aim is comfort, groundhook's road holding, on the same road.
    let rms = |law: &str, key: &str| {
        let v = json(&["random", "--control", law, "--json"]);
        if key == "aw" {
            num(&v["time_domain"]["rms"]["shocks"]["weighted_rms_m_s2"])
        } else {
            num(&v["time_domain"]["rms"][key])
        }
    };
    assert!(rms("skyhook", "aw") < rms("groundhook", "aw"));
    assert!(rms("groundhook", "dynamic_tire_load_n") < rms("skyhook", "dynamic_tire_load_n"));
}

#[test]
fn plot_draws_a_law_over_the_bump_against_the_passive_car() {
    let path = std::env::temp_dir().join(format!("qcar-law-bump-{}.svg", std::process::id()));
    let p = path.to_string_lossy().into_owned();
    for (law, chart, labels) in [
        ("skyhook-on-off", "control-fv", vec!["c_min·v", "c_max·v", "Force against damper velocity"]),
        ("add", "damper-coeff", vec!["(passive)", "Acceleration-driven damper"]),
        ("lqr", "control-force", vec!["force of the law (LQR active)", "damper force (passive)"]),
    ] {
        let (code, _, err) = qcar(&["plot", "bump", "--control", law, "--chart", chart, "--svg", &p]);
        assert_eq!(code, 0, "{law} {chart}: {err}");
        let svg = std::fs::read_to_string(&path).expect("written");
        for label in labels {
            assert!(svg.contains(label), "{law} {chart}: {label} missing");
        }
    }
    std::fs::remove_file(&path).ok();
    for (args, says) in [
        (vec!["plot", "bump", "--control", "lqr", "--chart", "damper-coeff"], "a semi-active damper's"),
        (vec!["plot", "bump", "--chart", "control-fv"], "give --control"),
        (vec!["plot", "bump", "--control", "add", "--chart", "damper-fv"], "with --control, one of"),
    ] {
        let mut args = args;
        args.extend(["--svg", &p]);
        let (code, _, err) = qcar(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

#[test]
fn an_unstable_law_is_named_and_its_rms_refused() {
    // The ideal groundhook past c_g ≈ 4.45 kN·s/m: the frequency response says so, the random
    // road refuses the RMS (exit 2, the largest real part named), the trade-off leaves it out.
    let v = json(&["frf", "--json", "--control", "groundhook-ideal", "--c-ground", "10000", "--points", "10"]);
    assert_eq!(v["closed_loop"]["stable"], false);
    assert!((num(&v["closed_loop"]["max_real_per_s"]) - 0.80813).abs() < 1e-4);
    assert_eq!(v["closed_loop"]["poles"].as_array().map(Vec::len), Some(4));
    let (code, out, err) = qcar(&["random", "--control", "groundhook-ideal", "--c-ground", "10000"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert!(err.contains("unstable") && err.contains("+0.808 1/s"), "{err}");
    let ok = json(&["random", "--json", "--control", "groundhook-ideal"]);
    assert_eq!(ok["closed_loop"]["stable"], true);
    let t = json(&["random", "--json", "--control", "skyhook-ideal", "--tradeoff"]);
    let ground =
        t["tradeoff"].as_array().expect("fronts").iter().find(|f| f["law"] == "groundhook-ideal").expect("groundhook");
    assert!(
        ground["unstable"].as_array().is_some_and(|u| !u.is_empty() && u.iter().all(|c| num(c) > 4450.0)),
        "{ground}"
    );
}

#[test]
fn plot_poles_draws_the_closed_loop_beside_the_passive_car_with_the_locus() {
    let path = std::env::temp_dir().join(format!("qcar-poles-{}.svg", std::process::id()));
    let p = path.to_string_lossy().into_owned();
    let (code, _, err) = qcar(&["plot", "poles", "--control", "groundhook-ideal", "--c-ground", "10000", "--svg", &p]);
    assert_eq!(code, 0, "{err}");
    let svg = std::fs::read_to_string(&path).expect("written");
    for label in [
        "Closed-loop poles",
        "UNSTABLE",
        "as c_ground runs 100 → 20000",
        "left of 0 decays, right of it grows",
        "passive",
    ] {
        assert!(svg.contains(label), "{label} missing");
    }
    std::fs::remove_file(&path).ok();
    let (code, _, err) = qcar(&["plot", "poles", "--control", "skyhook", "--svg", &p]);
    assert_ne!(code, 0);
    assert!(err.contains("no linear closed loop"), "{err}");
    // The frequency response's JSON carries both cars' poles and the law's locus.
    let v = json(&["frf", "--control", "lqr", "--json"]);
    assert_eq!(v["locus"]["swept"], "lqr-tire-weight");
    assert_eq!(v["locus"]["values"].as_array().map(Vec::len), Some(40));
    assert_eq!(v["passive_closed_loop"]["poles"].as_array().map(Vec::len), Some(4));
}
