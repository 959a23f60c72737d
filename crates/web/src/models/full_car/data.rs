//! The full car's data sets, made by its runs worker (`super::runs`: the page's bundle carries
//! no exporter, the page's worker none of the full car's code) with the CLI's
//! (`qcar full-car … --json`, `--csv`) keys.

use qcar_sim::FrequencyGrid;
use qcar_sim::full_car::{export, frequency_response, full_car_modes, spectral_rms};

use super::state::FullCarState;

/// The data sets.
pub const DATA: [&str; 8] =
    ["frf-csv", "frf-json", "modes-json", "bump-csv", "bump-json", "random-json", "coherence-csv", "bars-csv"];

/// The data set `what` of the state `s`.
pub fn make(what: &str, s: &FullCarState) -> Result<String, String> {
    let car = s.input.car;
    let v = s.input.speed_m_per_s;
    let frf = || frequency_response(&car, v, s.frf_input, s.seat, &FrequencyGrid::default_hz());
    let bump = || -> Result<_, String> {
        let r = qcar_sim::model::simulate(&s.input).map_err(|e| e.to_string())?;
        let t = r.traces(&s.input);
        Ok((r, t))
    };
    Ok(match what {
        "frf-csv" => qcar_sim::export::frf_csv(&frf()),
        "frf-json" => format!("{:#}\n", export::frf_json(&car, &frf(), v, s.frf_input, s.seat)),
        "modes-json" => format!("{:#}\n", export::modal_json(&car, &full_car_modes(&car))),
        "bump-csv" => bump()?.1.to_csv(),
        "bump-json" => {
            let (r, t) = bump()?;
            format!("{:#}\n", export::bump_json(&s.input, &r, &t))
        }
        "random-json" => format!(
            "{:#}\n",
            export::random_json(&car, s.class, v, &spectral_rms(&car, s.class, v, s.coherence, s.seat), None)
        ),
        "coherence-csv" => super::panels::random::coherence_csv(s.coherence, car.mean_track_m()),
        "bars-csv" => qcar_sim::full_car::bars::trade_csv(
            &qcar_sim::full_car::bars::bar_trade(&s.input, &s.trade_road()).map_err(|e| e.to_string())?,
        ),
        other => {
            return Err(format!(
                "no full-car data set '{}': allowed {}",
                qcar_sim::params::shortened(other),
                DATA.join(", ")
            ));
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_data_set_is_the_clis_of_the_car() {
        let mut s = FullCarState::default();
        s.input.car.arb_front_n_m_per_rad = 20_000.0;
        for what in DATA {
            assert!(make(what, &s).is_ok_and(|t| !t.is_empty()), "{what}");
        }
        let modes = make("modes-json", &s).expect("made");
        assert_eq!(modes, format!("{:#}\n", export::modal_json(&s.input.car, &full_car_modes(&s.input.car))));
        assert!(make("nope", &s).is_err_and(|e| e.contains("allowed frf-csv")));
    }
}
