//! The quarter car's nonlinear model as it runs, line by line with the current numbers: the two
//! equations of motion (the stop force only with a stop), the corner's laws
//! ([`crate::corner::laws`]: the damper as configured, the tire in contact only while
//! compressed, the stops), and the start state. The page's equations panel and the CLI print
//! these lines; the tests hold them to the model's own choices.

use super::car::QuarterCar;
use crate::bump_test::StartState;
use crate::corner::laws::{CornerNames, Law, corner_laws, printed};

/// The quarter car's laws for a run from `start`.
pub fn nonlinear_laws(car: &QuarterCar, start: StartState) -> Vec<Law> {
    let fst = car.static_tire_load_n();
    let stop = if car.suspension.has_stops() { " + Fstop" } else { "" };
    let minus_stop = if car.suspension.has_stops() { " − Fstop" } else { "" };
    let mut laws = vec![
        Law {
            name: "body",
            text: format!(
                "{} z̈s = −{}·x − Fd(v){stop},  x = zs − zu",
                printed(car.sprung_mass_kg),
                printed(car.spring_rate_n_per_m)
            ),
        },
        Law {
            name: "wheel",
            text: format!(
                "{} z̈u = {}·x + Fd(v){minus_stop} + Ft − {} (Fst = (Ms + Mu)·g, N)",
                printed(car.unsprung_mass_kg),
                printed(car.spring_rate_n_per_m),
                printed(fst)
            ),
        },
    ];
    laws.extend(corner_laws(
        &car.corner(),
        fst,
        &CornerNames { suffix: "", travel: "zs − zu", wheel: "zu", road: "z0" },
    ));
    laws.push(Law {
        name: "start",
        text: match start {
            StartState::StaticEquilibrium => {
                "zs(0) = zu(0) = 0, at rest: static equilibrium, coordinates from it, up positive".to_string()
            }
            StartState::UnloadedSprings => {
                let zu = car.static_tire_deflection_m();
                format!(
                    "released at rest from unloaded springs: zu(0) = Fst/Kt = {} m, zs(0) = zu(0) + Ms·g/Ks = {} m",
                    printed(zu),
                    printed(zu + car.spring_free_extension_m())
                )
            }
        },
    });
    laws
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::corner::suspension::SuspensionParam;

    fn text(laws: &[Law], name: &str) -> String {
        laws.iter().find(|l| l.name == name).map(|l| l.text.clone()).unwrap_or_default()
    }

    #[test]
    fn every_combination_shows_the_laws_that_run() {
        // Two-stage or not, each stop or none, both start states, symmetric or asymmetric: the
        // lines follow the same choices as the model (CornerParams's knee, the gaps, the start).
        for two_stage in [false, true] {
            for (gc, gr) in [(None, None), (Some(0.03), None), (None, Some(0.02)), (Some(0.03), Some(0.02))] {
                for start in StartState::ALL {
                    for (cc, cr) in [(500.0, 500.0), (250.0, 750.0)] {
                        let mut car = QuarterCar {
                            compression_damping_n_s_per_m: cc,
                            rebound_damping_n_s_per_m: cr,
                            ..QuarterCar::report_car()
                        };
                        if two_stage {
                            car.suspension.set(SuspensionParam::HighSpeedRebound, Some(300.0)).expect("in range");
                        }
                        car.suspension.set(SuspensionParam::StopGapCompression, gc).expect("in range");
                        car.suspension.set(SuspensionParam::StopGapRebound, gr).expect("in range");
                        let laws = nonlinear_laws(&car, start);
                        let damper = text(&laws, "damper");
                        assert_eq!(damper.contains("blow-off"), two_stage, "{damper}");
                        assert_eq!(
                            damper.contains("(compression)") || damper.contains("compression,"),
                            cc != cr || two_stage
                        );
                        assert!(text(&laws, "tire").contains("only while δ > 0"));
                        let stops = text(&laws, "stops");
                        assert_eq!(stops.contains("bump stop"), gc.is_some());
                        assert_eq!(stops.contains("rebound stop"), gr.is_some());
                        assert_eq!(text(&laws, "body").contains("Fstop"), gc.is_some() || gr.is_some());
                        assert_eq!(text(&laws, "start").contains("unloaded"), start == StartState::UnloadedSprings);
                    }
                }
            }
        }
    }

    #[test]
    fn the_numbers_are_the_cars() {
        let car = QuarterCar::report_car();
        let laws = nonlinear_laws(&car, StartState::StaticEquilibrium);
        assert_eq!(text(&laws, "body"), "240 z̈s = −20\u{2009}000·x − Fd(v),  x = zs − zu");
        assert!(
            text(&laws, "wheel").starts_with("42 z̈u = 20\u{2009}000·x + Fd(v) + Ft − 2766.42"),
            "{}",
            text(&laws, "wheel")
        );
        assert_eq!(text(&laws, "damper"), "Fd(v) = 500·v,  v = d(zs − zu)/dt");
        // δ's static part is Fst/Kt = 2766.42/180 000 = 0.0153690 m.
        assert!(text(&laws, "tire").contains("δ = 0.015369 + z0 − zu"), "{}", text(&laws, "tire"));
        let released = nonlinear_laws(&car, StartState::UnloadedSprings);
        assert!(text(&released, "start").contains("zu(0) = Fst/Kt = 0.015369 m"), "{}", text(&released, "start"));
    }
}
