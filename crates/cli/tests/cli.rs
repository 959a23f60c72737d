//! End-to-end tests of the `qcar` binary: JSON that parses and carries SPEC.md's values, and
//! bad input that exits with code 2 and a one-line message.

use std::process::Command;

fn qcar(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_qcar")).args(args).output().expect("qcar runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(args: &[&str]) -> serde_json::Value {
    let (code, stdout, stderr) = qcar(args);
    assert_eq!(code, 0, "{args:?}: {stderr}");
    serde_json::from_str(&stdout).expect("stdout is JSON")
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().expect("a number")
}

#[test]
fn modal_json_has_spec_values() {
    let v = json(&["modal", "--json"]);
    let und = &v["undamped"];
    assert_eq!(und[0]["mode"], "body_bounce");
    assert_eq!(und[1]["mode"], "wheel_hop");
    // SPEC.md: 8.65257 and 69.0679 rad/s (rounded: half a unit in the last digit).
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
