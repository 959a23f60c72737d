//! The seat car's data sets, made by the page's worker from the page's link
//! (`crate::models::data`): the CLI's (`qcar seat … --json`, `--csv`) keys, each named by its
//! key here.

use qcar_sim::FrequencyGrid;
use qcar_sim::seat::design::design_map;
use qcar_sim::seat::export;
use qcar_sim::seat::shocks::seat_shocks;
use qcar_sim::seat::{seat_modes, spectral_rms};

use super::link::read;

/// The data sets: `frf-csv`, `frf-json`, `modes-json`, `bump-csv`, `bump-json`, `random-json`,
/// `design-csv`.
pub const DATA: [&str; 7] = ["frf-csv", "frf-json", "modes-json", "bump-csv", "bump-json", "random-json", "design-csv"];

/// The data set `what` of the state the link `query` describes.
pub fn make(what: &str, query: &str) -> Result<String, String> {
    let (pairs, _) = crate::page::link::query_pairs(query);
    let mut notices = Vec::new();
    let s = read(&pairs, &mut notices);
    if let Some(n) = notices.first() {
        return Err(n.clone());
    }
    let car = s.input.car;
    let v = s.input.speed_m_per_s;
    let bump = || -> Result<_, String> {
        let r = qcar_sim::model::simulate(&s.input).map_err(|e| e.to_string())?;
        let t = r.traces(&s.input);
        Ok((r, t))
    };
    Ok(match what {
        "frf-csv" => qcar_sim::export::frf_csv(&export::frequency_response_of(&car, &FrequencyGrid::default_hz())),
        "frf-json" => format!(
            "{:#}\n",
            export::frf_json(&car, &export::frequency_response_of(&car, &FrequencyGrid::default_hz()))
        ),
        "modes-json" => format!("{:#}\n", export::modal_json(&car, &seat_modes(&car))),
        "bump-csv" => bump()?.1.to_csv(),
        "bump-json" => {
            let (r, t) = bump()?;
            debug_assert!(seat_shocks(&t).vdv_m_s1_75.is_finite());
            format!("{:#}\n", export::bump_json(&s.input, &r, &t))
        }
        "random-json" => format!("{:#}\n", export::random_json(&car, s.class, v, &spectral_rms(&car, s.class, v))),
        "design-csv" => {
            let map = design_map(&car, s.class, v);
            let mut out = String::from("seat_ks_n_per_m,seat_cs_n_s_per_m,seat_value_percent,seat_travel_rms_m\n");
            for d in map.sweeps.iter().flatten() {
                out.push_str(&format!(
                    "{},{},{},{}\n",
                    d.spring_n_per_m, d.damping_n_s_per_m, d.seat_value_percent, d.travel_m
                ));
            }
            out
        }
        other => {
            return Err(format!(
                "no seat data set '{}': allowed {}",
                qcar_sim::params::shortened(other),
                DATA.join(", ")
            ));
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::page::link::query;

    #[test]
    fn every_data_set_is_the_clis_of_the_links_car() {
        let mut s = super::super::state::SeatState::default();
        s.input.car.seat.spring_n_per_m = 15_000.0;
        let mut pairs = crate::page::Pairs::new();
        super::super::link::write(&s, &mut pairs);
        let q = query(&pairs);
        for what in DATA {
            assert!(make(what, &q).is_ok_and(|t| !t.is_empty()), "{what}");
        }
        let modes = make("modes-json", &q).expect("made");
        assert_eq!(modes, format!("{:#}\n", export::modal_json(&s.input.car, &seat_modes(&s.input.car))));
        assert!(make("nope", &q).is_err_and(|e| e.contains("allowed frf-csv")));
        assert!(make("modes-json", "model=seat&seat-ks=-1").is_err_and(|e| e.contains("seat-ks")));
    }
}
