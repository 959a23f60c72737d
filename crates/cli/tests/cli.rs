//! End-to-end tests of the `qcar` binary: JSON that parses and carries docs/model.md's reference values, and
//! bad input that exits with code 2 and a one-line message.

mod common;

use common::{json, num, qcar};

#[test]
fn modal_json_has_spec_values() {
    let v = json(&["modal", "--json"]);
    let und = &v["undamped"];
    assert_eq!(und[0]["mode"], "body_bounce");
    assert_eq!(und[1]["mode"], "wheel_hop");
    // docs/model.md: 8.65257 and 69.0679 rad/s (rounded: half a unit in the last digit).
    assert!((num(&und[0]["omega_rad_s"]) - 8.65257).abs() <= 5e-6);
    assert!((num(&und[1]["omega_rad_s"]) - 69.0679).abs() <= 5e-5);
    assert!((num(&v["damped"][0]["zeta"]) - 0.09763).abs() <= 5e-6);
    assert!((num(&v["damped"][1]["zeta"]) - 0.12373).abs() <= 5e-6);
    for key in ["mode", "omega_n_rad_s", "omega_d_rad_s", "freq_hz", "zeta"] {
        assert!(!v["damped"][0][key].is_null(), "damped.{key}");
    }
    assert_eq!(v["damping_is_equivalent"], false);
}

#[test]
fn asymmetric_damper_is_flagged_as_equivalent() {
    let v = json(&["modal", "--json", "--cr", "750", "--cc", "250"]);
    assert_eq!(v["damping_is_equivalent"], true);
    assert_eq!(num(&v["damping_n_s_per_m"]), 500.0);
    assert_eq!(num(&v["parameters"]["cr"]), 750.0);
}

#[test]
fn frf_json_at_given_frequencies() {
    let v = json(&["frf", "--json", "--freqs-hz", "0.001,1.377,10"]);
    let f = v["freq_hz"].as_array().expect("array");
    assert_eq!(f.len(), 3);
    for key in ["zs", "zu", "travel", "sprung_accel", "tire_force"] {
        let out = &v["outputs"][key];
        assert_eq!(out["mag"].as_array().map(Vec::len), Some(3), "{key}");
        assert_eq!(out["phase_deg"].as_array().map(Vec::len), Some(3), "{key}");
    }
    // At 1 mHz the body follows the road: |Zs/Z0| = 1 to within ω² Ms/Ks ≈ 5e-7.
    assert!((num(&v["outputs"]["zs"]["mag"][0]) - 1.0).abs() < 1e-5);
}

#[test]
fn frf_peaks_and_csv() {
    let v = json(&["frf", "--json"]);
    let peaks = v["peaks"].as_array().expect("peaks");
    let zs_peak = peaks.iter().filter(|p| p["output"] == "zs").map(|p| num(&p["mag"])).fold(0.0, f64::max);
    assert!((zs_peak - 5.3440).abs() <= 5e-5, "{zs_peak}");
    let (code, csv, _) = qcar(&["frf", "--csv", "--points", "10"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 11);
    assert!(lines[0].starts_with("freq_hz,omega_rad_s,zs_mag,zs_phase_deg"));
    assert_eq!(lines[1].split(',').count(), 12);
}

#[test]
fn bad_input_exits_2_with_one_line() {
    for args in [
        vec!["modal", "--ms", "-5"],
        vec!["modal", "--ms", "abc"],
        vec!["modal", "--kt", "1e400"],
        vec!["frf", "--points", "0"],
        vec!["frf", "--from", "NaN"],
        vec!["frf", "--bogus", "1"],
        vec!["nonsense"],
    ] {
        let (code, stdout, stderr) = qcar(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(stdout.is_empty(), "{args:?}: stdout {stdout}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.starts_with("qcar: error: "), "{stderr}");
    }
    let (_, _, stderr) = qcar(&["modal", "--mu", "0"]);
    assert!(stderr.contains("Unsprung mass (mu)") && stderr.contains("allowed 5 to 500 kg"), "{stderr}");
}

#[test]
fn bump_json_has_metrics_series_and_events() {
    let v = json(&["bump", "--json"]);
    let m = &v["metrics"];
    for key in [
        "peak_sprung_accel_m_s2",
        "peak_unsprung_accel_m_s2",
        "rms_sprung_accel_m_s2",
        "max_compression_m",
        "max_extension_m",
        "min_tire_force_n",
        "n_liftoffs",
        "airborne_time_s",
        "settling_time_s",
    ] {
        assert!(m.get(key).is_some(), "metrics.{key}");
    }
    // docs/model.md default bump: ≈ 7.46 and ≈ 71.1 m/s², one lift-off.
    assert!((num(&m["peak_sprung_accel_m_s2"]) - 7.46).abs() <= 0.005);
    assert!((num(&m["peak_unsprung_accel_m_s2"]) - 71.1).abs() <= 0.05);
    assert_eq!(m["n_liftoffs"], 1);
    assert!(m["settling_time_s"].is_null(), "not settled within 2 s");
    let s = &v["series"];
    for key in [
        "t_s",
        "z0_m",
        "zs_m",
        "zu_m",
        "sprung_accel_m_s2",
        "unsprung_accel_m_s2",
        "travel_m",
        "tire_force_n",
        "in_contact",
    ] {
        assert_eq!(s[key].as_array().map(Vec::len), Some(2001), "series.{key}");
    }
    let kinds: Vec<&str> = v["events"].as_array().expect("events").iter().filter_map(|e| e["kind"].as_str()).collect();
    assert!(kinds.contains(&"lift_off") && kinds.contains(&"touch_down"));
    assert!(v["events"][0]["t_s"].is_f64());
}

#[test]
fn bump_json_with_stops_and_a_two_stage_damper() {
    let v = json(&["bump", "--json", "--stop-gap-compression", "0.03", "--crh", "300", "--knee", "0.25"]);
    let m = &v["metrics"];
    for key in [
        "stop_contacts",
        "stop_contact_time_s",
        "peak_stop_force_n",
        "damper_energy_compression_j",
        "damper_energy_rebound_j",
    ] {
        assert!(m[key].is_number(), "metrics.{key}: {}", m[key]);
    }
    assert!(m["stop_contacts"].as_u64().is_some_and(|n| n >= 1));
    assert!(num(&m["peak_stop_force_n"]) > 1000.0);
    // The parameters carry the elements that are on, and only those.
    assert_eq!(num(&v["parameters"]["crh"]), 300.0);
    assert_eq!(num(&v["parameters"]["knee"]), 0.25);
    assert_eq!(num(&v["parameters"]["stop-gap-compression"]), 0.03);
    assert!(v["parameters"].get("stop-gap-rebound").is_none() && v["parameters"].get("cch").is_none());
    let kinds: Vec<&str> = v["events"].as_array().expect("events").iter().filter_map(|e| e["kind"].as_str()).collect();
    assert!(kinds.contains(&"bump_stop_contact") && kinds.contains(&"high_speed_start"), "{kinds:?}");
    // Off by default: the parameters are the report car's seven.
    let plain = json(&["bump", "--json"]);
    assert_eq!(plain["parameters"].as_object().map(|o| o.len()), Some(7));
    assert_eq!(plain["metrics"]["stop_contacts"], 0);
    let (code, _, err) = qcar(&["bump", "--stop-gap-compression", "-0.01"]);
    assert_eq!(code, 2);
    assert!(err.contains("allowed 0.001 to 0.5 m"), "{err}");
}

#[test]
fn bump_csv_and_shapes() {
    let (code, csv, err) =
        qcar(&["bump", "--csv", "--shape", "pothole", "--height", "0.04", "--length", "0.6", "--duration", "0.5"]);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 2002);
    assert!(lines[0].starts_with("t_s,z0_m,"));
    let cols = lines[0].split(',').count();
    assert!(lines[1..].iter().all(|l| l.split(',').count() == cols));
    let v = json(&["bump", "--json", "--preset", "report-asymmetric"]);
    assert_eq!(num(&v["parameters"]["cr"]), 750.0);
    assert_eq!(num(&v["parameters"]["cc"]), 250.0);
}

#[test]
fn bump_bad_input_exits_2() {
    for args in [
        vec!["bump", "--speed", "0"],
        vec!["bump", "--length", "0"],
        vec!["bump", "--height", "NaN"],
        vec!["bump", "--duration", "100000"],
        vec!["bump", "--shape", "square"],
        vec!["bump", "--preset", "nope"],
    ] {
        let (code, stdout, stderr) = qcar(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(stdout.is_empty());
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
    }
}

#[test]
fn plot_writes_svg_with_the_charts_labels() {
    let dir = std::env::temp_dir().join(format!("qcar-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    for (args, labels) in [
        (vec!["plot", "frf"], vec!["Frequency f (Hz)", "Body displacement |Zs/Z0| (m/m)", "body bounce"]),
        (vec!["plot", "frf", "--report-view"], vec!["Angular frequency ω (rad/s)"]),
        (vec!["plot", "bump", "--chart", "tire-force", "--speed", "12"], vec!["Time t (s)", "Ft (N)", "airborne"]),
        (vec!["plot", "modes", "--ms", "300"], vec!["body bounce", "wheel hop", "zs/zu"]),
        (
            vec!["plot", "bump", "--chart", "damper-fv", "--crh", "300"],
            vec!["Damper force against velocity", "damper law F(v)", "knee vk", "run: rebound"],
        ),
    ] {
        let path = dir.join("out.svg");
        let path_s = path.to_string_lossy().into_owned();
        let mut full = args.clone();
        full.extend(["--svg", path_s.as_str()]);
        let (code, _, err) = qcar(&full);
        assert_eq!(code, 0, "{full:?}: {err}");
        let svg = std::fs::read_to_string(&path).expect("svg written");
        // It parses as XML, its root is <svg>, and its text elements carry the chart's labels.
        let doc = roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{args:?}: not XML: {e}"));
        assert_eq!(doc.root_element().tag_name().name(), "svg");
        let texts: Vec<String> = doc
            .descendants()
            .filter(|n| n.tag_name().name() == "text")
            .filter_map(|n| n.text().map(|t| t.trim().to_string()))
            .collect();
        for label in labels {
            assert!(texts.iter().any(|t| t.contains(label)), "{args:?}: no text element with '{label}'");
        }
    }
    // A file that cannot be written is a failure to write (exit code 1), not bad usage.
    let (code, _, err) = qcar(&["plot", "frf", "--svg", "/nonexistent-dir/x.svg"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("cannot write") && err.lines().count() == 1, "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn random_road_rms_scales_with_the_class() {
    let c = json(&["random", "--json", "--class", "C", "--speed", "20"]);
    let d = json(&["random", "--json", "--class", "D", "--speed", "20"]);
    assert_eq!(c["road_class"], "C");
    // One class up multiplies Gd(n0) by 4, so every RMS by 2 (linear model).
    let ratio = num(&d["rms"]["sprung_accel_m_s2"]) / num(&c["rms"]["sprung_accel_m_s2"]);
    assert!((ratio - 2.0).abs() < 1e-9, "{ratio}");
    assert!(c["rms"]["comfort"].is_string());
    let m = json(&["random", "--json", "--design-map"]);
    let points = m["design_map"]["points"].as_array().expect("points");
    assert_eq!(points.len(), 25);
    let comfort = num(&m["design_map"]["comfort_optimum"]["damping_n_s_per_m"]);
    let holding = num(&m["design_map"]["road_holding_optimum"]["damping_n_s_per_m"]);
    assert!(comfort < holding, "comfort wants less damping than road holding ({comfort} vs {holding})");
    let (code, _, err) = qcar(&["random", "--class", "Q"]);
    assert_eq!(code, 2);
    assert!(err.contains("possible values: A, B, C, D, E, F, G, H"), "{err}");
}

#[test]
fn help_and_completions_as_rust_tools_do() {
    // `qcar`, `qcar --help` and `qcar SUB --help` print usage on stdout and exit 0.
    for args in [vec![], vec!["--help"], vec!["bump", "--help"], vec!["plot", "frf", "--help"]] {
        let (code, stdout, stderr) = qcar(&args);
        assert_eq!(code, 0, "{args:?}: {stderr}");
        assert!(stdout.contains("Usage: qcar"), "{args:?}: {stdout}");
    }
    // Subcommand help lists the flags generated from the parameter table, with range and unit.
    let (_, help, _) = qcar(&["bump", "-h"]);
    for fragment in ["--ms <kg>", "Sprung mass Ms, 20 to 2000 kg [default: 240]", "--duration <s>", "--preset <NAME>"] {
        assert!(help.contains(fragment), "bump -h lacks '{fragment}':\n{help}");
    }
    let (_, long, _) = qcar(&["bump", "--help"]);
    assert!(long.contains("Allowed 20 to 2000 kg; default 240."), "{long}");
    let (code, version, _) = qcar(&["--version"]);
    assert_eq!(code, 0);
    assert!(version.starts_with("qcar "), "{version}");
    for (shell, marker) in [("bash", "complete -F"), ("zsh", "#compdef qcar"), ("fish", "complete -c qcar")] {
        let (code, script, err) = qcar(&["completions", shell]);
        assert_eq!(code, 0, "{shell}: {err}");
        assert!(script.contains(marker), "{shell} script lacks '{marker}'");
        assert!(script.contains("ms"), "{shell}: the car flags are completed");
    }
}

#[test]
fn long_runs_keep_stdout_and_a_piped_stderr_clean() {
    // Progress goes to stderr only when it is a terminal: here it is a pipe, so nothing.
    let (code, stdout, stderr) = qcar(&["random", "--json", "--time-domain", "--duration", "10", "--class", "A"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stderr.is_empty(), "stderr: {stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).expect("stdout is JSON only");
    assert!(num(&v["time_domain"]["rms"]["sprung_accel_m_s2"]) > 0.0);
}

fn temp_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("qcar-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, text).expect("writes");
    path.to_string_lossy().into_owned()
}

#[test]
fn profile_iri_and_ride_read_each_other() {
    // A synthetic class D profile written by `qcar profile`, read back by `qcar iri` and
    // `qcar ride`; the IRI of the CSV (6 decimals of metres) equals the IRI of the profile the
    // library makes, to the CSV's rounding (1 µm against slopes of mm per 0.25 m: < 1e-3 relative).
    let (code, csv, err) =
        qcar(&["profile", "--class", "D", "--length", "500", "--dx", "0.25", "--seed", "3", "--csv"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(csv.lines().count(), 2002);
    let path = temp_file("d.csv", &csv);
    let v = json(&["iri", &path, "--segment", "100", "--running", "--json"]);
    let c = &v["channels"][0];
    let p =
        qcar_sim::profile::synthetic::iso8608_profile(qcar_sim::iso8608::RoadClass::D, 500.0, 0.25, 3).expect("valid");
    let lib = qcar_sim::profile::iri::iri(&p, &Default::default()).expect("ok").mri_m_per_km;
    assert!((num(&c["iri_m_per_km"]) / lib - 1.0).abs() < 1e-3, "{} vs {lib}", c["iri_m_per_km"]);
    assert!((num(&c["iri_in_per_mi"]) / num(&c["iri_m_per_km"]) - 63.36).abs() < 1e-9);
    assert_eq!(num(&c["length_m"]), 500.0);
    assert_eq!(num(&c["sample_interval_m"]), 0.25);
    assert_eq!(c["segments"].as_array().map(Vec::len), Some(5));
    for key in ["start_m", "end_m", "iri_m_per_km"] {
        assert!(c["segments"][0][key].is_number(), "{key}");
    }
    assert_eq!(c["running"].as_array().map(Vec::len), Some(2000));
    assert_eq!(num(&v["mri_m_per_km"]), num(&c["iri_m_per_km"]));
    let r = json(&["ride", &path, "--speed", "15", "--length", "200", "--json"]);
    assert_eq!(num(&r["ride"]["length_m"]), 200.0);
    assert!(num(&r["ride"]["weighted_rms_sprung_accel_m_s2"]) > 0.0);
    assert_eq!(r["series"]["t_s"].as_array().map(Vec::len), Some(6668));
    let (code, table, _) = qcar(&["ride", &path, "--speed", "15", "--length", "100"]);
    assert!(code == 0 && table.contains("Wk-weighted RMS (ISO 2631-1)"), "{table}");
}

#[test]
fn two_wheel_paths_give_the_mri_and_bad_files_name_the_line() {
    // Left and right of an ERD file: the MRI is their mean.
    let mut erd = String::from(
        "ERDFILEV2.00\n      2,    201,     -1,      1,      5,       0.1000,     -1,\n\
         TITLE   test\nSHORTNAMLeft    Right\nUNITSNAMmm      mm\nXUNITS  m\nEND\n",
    );
    for i in 0..201 {
        let x = i as f64 * 0.1;
        erd.push_str(&format!("{:.4} {:.4}\n", 3.0 * (x / 1.3).sin(), 5.0 * (x / 0.9).cos()));
    }
    let path = temp_file("lr.erd", &erd);
    let v = json(&["iri", &path, "--json"]);
    let (l, r) = (num(&v["channels"][0]["iri_m_per_km"]), num(&v["channels"][1]["iri_m_per_km"]));
    assert_eq!(v["channels"][1]["name"], "Right");
    assert!((num(&v["mri_m_per_km"]) - (l + r) / 2.0).abs() < 1e-12);
    let one = json(&["iri", &path, "--channel", "right", "--json"]);
    assert_eq!(one["channels"].as_array().map(Vec::len), Some(1));
    assert_eq!(num(&one["mri_m_per_km"]), r);
    let bad = temp_file("bad.csv", "distance_m,z_mm\n0,1\n0.25,2\n0.5,NaN\n");
    for (args, want) in [
        (vec!["iri", bad.as_str()], "bad.csv: line 4: column 'z': 'NaN' is not a finite number"),
        (vec!["iri", path.as_str(), "--channel", "3"], "channel: 3 is not a channel: allowed 1 to 2 ('Left', 'Right')"),
        (vec!["iri", "/nonexistent/p.csv"], "/nonexistent/p.csv: cannot open the profile"),
        (vec!["ride", path.as_str(), "--from", "50"], "ride start: 50 m: allowed 0 to 20.00 m"),
        (vec!["profile", "--length", "3"], "Profile length (length) = 3 m is out of range: allowed 11 to 200000 m"),
    ] {
        let (code, stdout, stderr) = qcar(&args);
        assert_eq!(code, 2, "{args:?}: {stderr}");
        assert!(stdout.is_empty() && stderr.lines().count() == 1 && stderr.contains(want), "{args:?}: {stderr}");
    }
}

#[test]
fn bump_metrics_carry_iso_2631_shock_measures_and_random_carries_the_damper_velocity() {
    // The bars of this project read these keys (issue: ISO 2631-1 for shocks).
    let v = json(&["bump", "--json"]);
    let m = &v["metrics"];
    for key in ["weighted_rms_sprung_accel_m_s2", "crest_factor", "mtvv_m_s2", "vdv_m_s1_75"] {
        assert!(num(&m[key]) > 0.0, "metrics.{key}");
    }
    // The weighted RMS is below the unweighted one (Wk < 1 at the body's 1.4 Hz), and the
    // crest factor is the weighted peak over it.
    assert!(num(&m["weighted_rms_sprung_accel_m_s2"]) < num(&m["rms_sprung_accel_m_s2"]));
    let peak = num(&m["iso2631"]["peak_weighted_m_s2"]);
    assert!((num(&m["crest_factor"]) - peak / num(&m["weighted_rms_sprung_accel_m_s2"])).abs() < 1e-12);
    // The estimated VDV 1.4·aw·T^¼ (aw·T^¼ = VDV over its ratio) and the bumps a day to
    // Annex B's 8.5 m/s^1.75.
    let aw_t = num(&m["vdv_m_s1_75"]) / num(&m["iso2631"]["vdv_ratio"]);
    assert!((num(&m["evdv_m_s1_75"]) - 1.4 * aw_t).abs() < 1e-9 * aw_t);
    assert!((aw_t / num(&m["weighted_rms_sprung_accel_m_s2"]) - 2.001f64.powf(0.25)).abs() < 1e-9, "T = 2001 samples");
    let n = num(&m["iso2631"]["events_to_health_caution"]);
    assert!((n - (8.5 / num(&m["vdv_m_s1_75"])).powi(4)).abs() < 1e-9 * n);
    // docs/model.md: σ_v 0.74 m/s on class D at 72 km/h against the 0.3 m/s knee.
    let r = json(&["random", "--json", "--class", "D", "--speed", "20"]);
    assert!((num(&r["rms_damper_velocity_m_s"]) - 0.74).abs() <= 0.005);
    assert_eq!(num(&r["knee_velocity_m_per_s"]), 0.3);
    assert!(num(&r["above_knee_share_estimate"]) > 0.5);
}
