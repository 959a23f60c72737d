//! state → URL → state is the identity for random valid states (native; no DOM involved).
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use qcar_plot::{FreqUnit, FrfView};
use qcar_sim::ride::RoadClass;
use qcar_sim::{BumpInput, BumpParam, CarParam, FrfOutput, QuarterCar, RoadProfile, RoadShape};
use qcar_web::state::{AppState, DamperMode, RandomRoadView, default_range};
use qcar_web::url::{Embed, Panel, decode, encode};

fn any_input() -> impl Strategy<Value = BumpInput> {
    let car = CarParam::ALL.map(|p| p.spec().min..=p.spec().max);
    let road = BumpParam::ALL.map(|p| p.spec().min..=p.spec().max);
    (car, road, prop::sample::select(RoadShape::ALL.to_vec())).prop_map(|(c, r, shape)| BumpInput {
        car: QuarterCar::new(c).expect("in range"),
        road: RoadProfile::new(shape, r[0], r[1]).expect("in range"),
        speed_m_per_s: r[2],
        duration_s: r[3],
    })
}

fn any_view() -> impl Strategy<Value = FrfView> {
    (
        prop::sample::select(FrfOutput::ALL.to_vec()),
        any::<bool>(),
        any::<bool>(),
        any::<bool>(),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(|(output, rad, x_log, y_log, phase, report)| {
            if report {
                FrfView::report()
            } else {
                let unit = if rad { FreqUnit::RadPerS } else { FreqUnit::Hz };
                FrfView { output, unit, x_log, y_log, phase, range: Some(default_range(unit)) }
            }
        })
}

proptest! {
    #[test]
    fn state_url_state_is_identity(
        input in any_input(),
        base in prop::option::of(any_input()),
        view in any_view(),
        asym in any::<bool>(),
        panel in prop::option::of(prop::sample::select(Panel::ALL.to_vec())),
        class in prop::sample::select(RoadClass::ALL.to_vec()),
        seed in any::<u64>(),
    ) {
        let damper_mode = if asym || input.car.is_asymmetric() { DamperMode::Asymmetric } else { DamperMode::Symmetric };
        let random = RandomRoadView { class, seed };
        let state = AppState { input, damper_mode, frf_view: view, baseline: base, preset: None, notice: None, random };
        let embed = Embed { panel, controls: panel.map(|_| vec!["cc".to_string(), "speed".to_string()]) };
        let (back, back_embed, notices) = decode(&encode(&state, &embed));
        prop_assert!(notices.is_empty(), "{:?}", notices);
        prop_assert_eq!(back, state);
        prop_assert_eq!(back_embed, embed);
    }
}
