//! What the full car's runs worker (`qcar-full-car-runs`) serves: the bump test (every
//! model's, `crate::page::runs`), the anti-roll bars' sweep, the run over two synthesised tracks
//! and the page's data sets, so that the page runs no nonlinear solver and carries no exporter.

use qcar_sim::full_car::FullCar;

use crate::page::runs::{encode_with, serve_data, serve_model};

/// Serves `what` (`bars`, `two-track`, `data`, the exercises' answers, or every model's runs).
pub fn serve(what: &str, input: &[u8], progress: &mut dyn FnMut(f64)) -> Result<Vec<u8>, String> {
    if let Some(answered) = crate::exercise::served::serve::<super::FullCarPage>(what, input) {
        return answered;
    }
    match what {
        "bars" => encode_with(input, |asked| super::panels::bars::sweep(&asked, progress)),
        "two-track" => encode_with(input, |asked| super::panels::two_track::run(&asked, progress)),
        "data" => serve_data::<super::FullCarPage>(input, super::data::make),
        other => serve_model::<FullCar>(other, input, progress),
    }
}

#[cfg(test)]
mod tests {
    use qcar_sim::full_car::FullCarBumpInput;
    use qcar_sim::full_car::bars::bar_trade;

    use super::*;
    use crate::page::Page;
    use crate::worker::protocol::{decode, encode};

    #[test]
    fn the_bars_sweep_is_the_simulation_crates_trade() {
        let state = super::super::state::FullCarState::default();
        let (input, road) = (state.input, state.trade_road());
        let mut pinned = input.car;
        pinned.arb_front_n_m_per_rad = 30_000.0;
        let asked: super::super::panels::bars::Asked = (input, road, Some(pinned));
        let mut seen = Vec::new();
        let bytes = serve("bars", &encode(&asked).expect("encodes"), &mut |f| seen.push(f)).expect("runs");
        let found: super::super::panels::bars::Found = decode(&bytes).expect("decodes");
        let direct = bar_trade(&input, &road).expect("runs");
        let current = qcar_sim::full_car::bars::bar_point(&input, &road).expect("runs");
        let pin = qcar_sim::full_car::bars::bar_point(&FullCarBumpInput { car: pinned, ..input }, &road).expect("runs");
        assert_eq!(found, super::super::panels::bars::Found::of(direct, Some(current), Some(pin)));
        assert_eq!(seen.len(), 2 + qcar_sim::full_car::bars::BAR_RATIOS.len(), "one step per car");
    }

    #[test]
    fn the_two_track_run_is_the_panels() {
        use super::super::panels::two_track::{TwoTrackAsked, run};
        let asked = TwoTrackAsked {
            car: qcar_sim::full_car::FullCar::default(),
            class: qcar_sim::iso8608::RoadClass::C,
            coherence: qcar_sim::full_car::Coherence::Isotropic,
            speed_m_per_s: 20.0,
            seat: (0.3, 0.35),
        };
        let bytes = serve("two-track", &encode(&asked).expect("encodes"), &mut |_| {}).expect("runs");
        let answer: qcar_sim::full_car::two_track::FullCarTimeDomain = decode(&bytes).expect("decodes");
        assert_eq!(answer, run(&asked, &mut |_| {}).expect("runs"));
    }

    #[test]
    fn a_data_set_is_the_one_of_the_link_the_page_writes() {
        let mut state = super::super::state::FullCarState::default();
        state.input.car.arb_rear_n_m_per_rad = 12_000.0;
        let mut pairs = crate::page::Pairs::new();
        super::super::FullCarPage::write_link(&state, &mut pairs);
        let query = crate::page::link::query(&pairs);
        for what in ["modes-json", "frf-csv", "bump-json"] {
            let bytes = serve("data", &encode(&(what, &query)).expect("encodes"), &mut |_| {}).expect("made");
            let text: String = decode(&bytes).expect("decodes");
            assert_eq!(text, super::super::data::make(what, &state).expect("made"), "{what}");
        }
        let bad = serve("data", &encode(&("modes-json", "model=full-car&mass=-5")).expect("encodes"), &mut |_| {});
        assert!(bad.as_ref().is_err_and(|e| e.contains("mass")), "{bad:?}");
    }
}
