//! What the worker does with each [`Job`]: plain Rust over `qcar_sim` and `qcar_plot`, tested
//! natively. Every export is computed again from its inputs by the code the page uses to show
//! them (the same solver settings, the same chart grid), so a download carries the numbers on
//! screen, formatted as the CLI's `--csv` and `--json`.

use plotters::prelude::{IntoDrawingArea, SVGBackend};
use qcar_plot::Figure;
use qcar_sim::control::Control;
use qcar_sim::control::export as ctl_export;
use qcar_sim::control::time as control_time;
use qcar_sim::export;
use qcar_sim::profile::Profile;
use qcar_sim::profile::iri::{IriOptions, iri};
use qcar_sim::profile::parse::{ReadOptions, read_profile, to_csv};
use qcar_sim::profile::ride::{RideSummary, ride_road};
use qcar_sim::quarter_car::export as qc_export;
use qcar_sim::quarter_car::{BumpInput, BumpResponse, LinearModel, analyse, simulate_with};
use qcar_sim::random_road::{DESIGN_MAP_POINTS, TimeDomainRun, design_map, time_domain_run};

use super::protocol::{Answer, Export, Format, HalfCarRandomJob, Job, RandomRoadJob, RideJob, Run};

/// The models' data sets by (model, data set, the page's link) (`crate::models::data`, given by
/// the worker's binary: the worker imports no model).
pub type DataSets = fn(&str, &str, &str) -> Result<String, String>;

/// Runs `job`. `data` makes a model's data set ([`Export::Data`]); `file_text` reads the file
/// that came with a [`Job::ReadProfile`]; `progress` hears the fraction done of a long run.
pub fn run(
    job: Job,
    data: DataSets,
    file_text: impl FnOnce() -> Result<(String, String), String>,
    progress: &mut dyn FnMut(f64),
) -> Result<Answer, String> {
    match job {
        Job::RandomRoad(j) => random_road(&j, progress).map(Answer::RandomRoad),
        Job::ControlRandomRoad(j, control) => {
            control_random_road(&j, &control, progress).map(|r| Answer::ControlRandomRoad(Box::new(r)))
        }
        Job::HalfCarRandomRoad(j) => half_car_random_road(&j, progress).map(|r| Answer::HalfCarRandomRoad(Box::new(r))),
        Job::Svg { figure, size, caption } => figure_svg(&figure, size, &caption).map(Answer::Svg),
        Job::ReadProfile { unit } => {
            let (name, text) = file_text()?;
            let options = ReadOptions { elevation_unit: Some(unit), distance_unit: None };
            read_profile(text.as_bytes(), &options).map(Answer::Profile).map_err(|e| format!("{name}: {e}"))
        }
        Job::Ride(j) => ride(&j, progress).map(|r| Answer::Ride(Box::new(r))),
        Job::Export(e) => export_text(e, data).map(Answer::Text),
    }
}

/// The figure as SVG text, `width` px wide and `height` px for the figure, with `caption`
/// under it (an SVG download).
pub fn figure_svg(figure: &Figure, (width, height): (u32, u32), caption: &str) -> Result<String, String> {
    let lines = qcar_plot::caption::wrap(caption, f64::from(width));
    let full_h = height + qcar_plot::caption::height_px(lines.len()).round() as u32;
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, full_h)).into_drawing_area();
        qcar_plot::caption::draw_with_caption(&root, figure, 1.0, &lines)
            .map_err(|e| format!("SVG drawing failed: {e}"))?;
        root.present().map_err(|e| format!("SVG drawing failed: {e}"))?;
    }
    Ok(out)
}

/// The half car's speed sweep of `test` (its car and bump) over the page's speeds (`qcar
/// half-car sweep`'s defaults): what its runs worker runs and its downloads carry.
pub fn half_car_sweep(
    test: &qcar_sim::half_car::HalfCarBumpInput,
    progress: &mut dyn FnMut(f64),
) -> Result<qcar_sim::half_car::speed_sweep::SpeedSweep, String> {
    use qcar_sim::half_car::speed_sweep::{SWEEP_POINTS, SWEEP_SPEEDS_M_S, speed_sweep_watched, speeds};
    speed_sweep_watched(test, &speeds(SWEEP_SPEEDS_M_S, SWEEP_POINTS), &solver(), progress).map_err(|e| e.to_string())
}

/// The random road's run (the worker's longest job).
pub fn random_road(j: &RandomRoadJob, progress: &mut dyn FnMut(f64)) -> Result<TimeDomainRun, String> {
    time_domain_run(&j.car, j.class, j.seed, j.speed_m_per_s, j.duration_s, progress).map_err(|e| e.to_string())
}

/// The random road's run of the passive car, then of the car under `control` on the same road
/// (the progress: half each).
pub fn control_random_road(
    j: &RandomRoadJob,
    control: &Control,
    progress: &mut dyn FnMut(f64),
) -> Result<(TimeDomainRun, TimeDomainRun), String> {
    let passive = random_road(j, &mut |f| progress(0.5 * f))?;
    let actuator =
        control_time::actuator(&j.car, control, control_time::FORCE_LIMIT.default).map_err(|e| e.to_string())?;
    let road = (j.class, j.seed, j.speed_m_per_s, j.duration_s);
    let law = control_time::random_road_run(&j.car, &actuator, road, &mut |f| progress(0.5 + 0.5 * f))
        .map_err(|e| e.to_string())?;
    Ok((passive, law))
}

/// The half car's run over the random road (`qcar half-car random --time-domain`'s).
pub fn half_car_random_road(
    j: &HalfCarRandomJob,
    progress: &mut dyn FnMut(f64),
) -> Result<qcar_sim::half_car::random::HalfCarTimeDomain, String> {
    qcar_sim::half_car::random::time_domain_run(&j.car, j.class, j.seed, j.speed_m_per_s, j.duration_s, progress)
        .map_err(|e| e.to_string())
}

/// The ride over a stretch.
pub fn ride(j: &RideJob, progress: &mut dyn FnMut(f64)) -> Result<(BumpResponse, RideSummary), String> {
    ride_road(&j.car, &j.road, (j.channel.clone(), j.from_m), j.speed_m_per_s, progress).map_err(|e| e.to_string())
}

fn bump(input: &BumpInput) -> Result<BumpResponse, String> {
    simulate_with(input, &[], &super::protocol::solver_settings()).map_err(|e| e.to_string())
}

fn iri_of(profile: &Profile, segment_m: f64) -> Result<qcar_sim::profile::iri::IriReport, String> {
    iri(profile, &IriOptions { segment_m: Some(segment_m), running: false }).map_err(|e| e.to_string())
}

/// The text of an export (`data`: the models' data sets).
pub fn export_text(e: Export, data: DataSets) -> Result<String, String> {
    Ok(match e {
        Export::Frf(car, format) => {
            let frf = LinearModel::from_car(&car).frequency_response(&qcar_plot::frf::chart_grid());
            match format {
                Format::Csv => export::frf_csv(&frf),
                Format::Json => qc_export::frf_json(&car, &frf).to_string(),
            }
        }
        Export::Modal(car) => qc_export::modal_json(&car, &analyse(&LinearModel::from_car(&car))).to_string(),
        Export::Run(Run::Bump(input), format) => {
            let r = bump(&input)?;
            match format {
                Format::Csv => qc_export::bump_csv(&input, &r),
                Format::Json => qc_export::bump_json(&input, &r, &r.traces(&input)).to_string(),
            }
        }
        Export::Run(Run::Ride(j), format) => {
            let (r, summary) = ride(&j, &mut |_| {})?;
            let traces =
                qcar_sim::Traces::all(&qcar_sim::quarter_car::System::new(&j.car, &j.road, j.speed_m_per_s), &r.record);
            match format {
                Format::Csv => traces.to_csv(),
                Format::Json => qcar_sim::profile::ride::ride_json(&j.car, &summary, &r, &traces).to_string(),
            }
        }
        Export::DamperFv(run) => {
            let r = match &run {
                Run::Bump(input) => bump(input)?,
                Run::Ride(j) => ride(j, &mut |_| {})?.0,
            };
            qcar_plot::damper_fv_csv(&run.traces(&r))
        }
        Export::DesignMap(car, class, speed_m_per_s) => qcar_sim::random_road::export::design_map_csv(&design_map(
            &LinearModel::from_car(&car),
            class,
            speed_m_per_s,
            DESIGN_MAP_POINTS,
        )),
        Export::Profile(profile) => to_csv(&profile),
        Export::Iri(profile, segment_m, format) => {
            let report = iri_of(&profile, segment_m)?;
            match format {
                Format::Csv => qcar_sim::profile::iri::iri_csv(&report),
                Format::Json => qcar_sim::profile::iri::iri_json(&report).to_string(),
            }
        }
        Export::ControlFrf(car, control, format) => control_frf(&car, &control, format)?,
        Export::HalfCarFrf(car, v, seat, format) => {
            let frf = qcar_sim::half_car::frequency_response(&car, v, seat, &qcar_plot::frf::chart_grid());
            match format {
                Format::Csv => export::frf_csv(&frf),
                Format::Json => qcar_sim::half_car::export::frf_json(&car, v, seat, &frf).to_string(),
            }
        }
        Export::HalfCarModal(car) => {
            let (modes, flat) = (qcar_sim::half_car::half_car_modes(&car), qcar_sim::half_car::flat_ride(&car));
            qcar_sim::half_car::export::modal_json(&car, &modes, &flat).to_string()
        }
        Export::HalfCarBump(input, format) => {
            let r = qcar_sim::half_car::simulate(&input).map_err(|e| e.to_string())?;
            let traces = r.traces(&input);
            match format {
                Format::Csv => traces.to_csv(),
                Format::Json => qcar_sim::half_car::export::bump_json(&input, &r, &traces).to_string(),
            }
        }
        Export::HalfCarSweep(input, format) => {
            let s = half_car_sweep(&input, &mut |_| {})?;
            match format {
                Format::Csv => qcar_sim::half_car::export::sweep_csv(&s),
                Format::Json => qcar_sim::half_car::export::sweep_json(&input, &s).to_string(),
            }
        }
        Export::HalfCarRandom(car, class, v, seat) => {
            let rms = qcar_sim::half_car::random::spectral_rms(&car, class, v, seat);
            qcar_sim::half_car::export::random_json(&car, &rms, None).to_string()
        }
        Export::Data { model, what, query } => data(&model, &what, &query)?,
        Export::ControlBump(car, control, speed_m_per_s, format) => {
            let input = BumpInput { car, speed_m_per_s, ..BumpInput::default() };
            let law = control_time::simulate_law(&input, &control, control_time::FORCE_LIMIT.default, &solver())
                .map_err(|e| e.to_string())?;
            match format {
                Format::Csv => law.traces().to_csv(),
                Format::Json => {
                    ctl_export::controlled_bump_json(&law, &control).map_err(|e| e.to_string())?.to_string()
                }
            }
        }
        Export::ControlRide(car, control, class, speed_m_per_s) => {
            let lin = LinearModel::from_car(&car);
            let ride = qcar_sim::control::linear::ride(&lin, &control, class, speed_m_per_s).ok();
            let rms = match &ride {
                Some(r) => r.rms.clone(),
                None => qcar_sim::random_road::spectral_rms(&lin, class, speed_m_per_s),
            };
            ctl_export::controlled_random_json(&car, &control, ride.as_ref(), &rms, None, None)
                .map_err(|e| e.to_string())?
                .to_string()
        }
        Export::Tradeoff(car, control, class, speed_m_per_s, format) => {
            let lin = LinearModel::from_car(&car);
            let f = qcar_sim::control::tradeoff::every_front(
                &lin,
                &control,
                class,
                speed_m_per_s,
                qcar_sim::control::tradeoff::TRADEOFF_POINTS,
            );
            match format {
                Format::Csv => ctl_export::tradeoff_csv(&f),
                Format::Json => ctl_export::tradeoff_json(&f).to_string(),
            }
        }
        Export::Poles(car, control) => ctl_export::poles_csv(&car, &control).map_err(|e| e.to_string())?,
    })
}

/// The solver's settings of every run the page asks for.
fn solver() -> qcar_sim::SolverSettings {
    super::protocol::solver_settings()
}

/// The frequency response of `car` under `control` as the control page shows it: the law's
/// (the passive car's where a semi-active law has none).
fn control_frf(car: &qcar_sim::quarter_car::QuarterCar, control: &Control, format: Format) -> Result<String, String> {
    let lin = LinearModel::from_car(car);
    let grid = qcar_plot::frf::chart_grid();
    let control = if control.law.is_semi_active() { Control::passive() } else { *control };
    let frf = ctl_export::controlled_frf(&lin, &control, &grid).map_err(|e| e.to_string())?;
    Ok(match format {
        Format::Csv => export::frf_csv(&frf),
        Format::Json => ctl_export::controlled_frf_json(car, &control, &frf).map_err(|e| e.to_string())?.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use qcar_sim::iso8608::RoadClass;
    use qcar_sim::profile::LengthUnit;
    use qcar_sim::profile::synthetic::iso8608_profile;
    use qcar_sim::quarter_car::QuarterCar;

    fn no_file() -> Result<(String, String), String> {
        Err("no file".into())
    }

    #[test]
    fn exports_are_the_clis_formats_of_the_same_computation() {
        let car = QuarterCar::report_car();
        let input = BumpInput::default();
        let csv = export_text(Export::Run(Run::Bump(input), Format::Csv), crate::models::data).expect("runs");
        let r = simulate_with(&input, &[], &qcar_sim::SolverSettings::default()).expect("runs");
        assert_eq!(csv, qc_export::bump_csv(&input, &r));
        let json = export_text(Export::Frf(car, Format::Json), crate::models::data).expect("runs");
        let v: serde_json::Value = serde_json::from_str(&json).expect("JSON");
        assert_eq!(v["freq_hz"].as_array().map(Vec::len), Some(qcar_plot::frf::CHART_GRID_POINTS));
        let map = export_text(Export::DesignMap(car, RoadClass::C, 10.0), crate::models::data).expect("runs");
        assert_eq!(map.lines().count(), DESIGN_MAP_POINTS + 1);
        let p = iso8608_profile(RoadClass::C, 300.0, 0.25, 1).expect("valid");
        let iri_csv = export_text(Export::Iri(p.clone(), 100.0, Format::Csv), crate::models::data).expect("runs");
        assert_eq!(iri_csv.lines().count(), 1 + 3, "a header and three 100 m segments");
        assert_eq!(export_text(Export::Profile(p.clone()), crate::models::data).expect("runs"), to_csv(&p));
    }

    #[test]
    fn a_file_is_read_and_a_bad_one_named() {
        let read = |text: &str| {
            let text = text.to_string();
            run(
                Job::ReadProfile { unit: LengthUnit::Mm },
                crate::models::data,
                move || Ok(("road.csv".into(), text)),
                &mut |_| {},
            )
        };
        let p = iso8608_profile(RoadClass::B, 20.0, 0.25, 2).expect("valid");
        match read(&to_csv(&p)) {
            Ok(Answer::Profile(got)) => assert_eq!(got.n_samples(), p.n_samples()),
            other => panic!("{other:?}"),
        }
        let err = read("distance_m,z_mm\n0,1\nx,2\n").expect_err("a bad line");
        assert!(err.starts_with("road.csv: line 3"), "{err}");
        let err = run(Job::ReadProfile { unit: LengthUnit::M }, crate::models::data, no_file, &mut |_| {})
            .expect_err("no file");
        assert_eq!(err, "no file");
    }

    #[test]
    fn a_law_on_the_random_road_is_the_simulation_crates_run_beside_the_passive_one() {
        use qcar_sim::control::{Control, Law};
        let j = RandomRoadJob {
            car: QuarterCar::report_car(),
            class: RoadClass::C,
            seed: 1,
            speed_m_per_s: 10.0,
            duration_s: 12.0,
        };
        let control = Control::with_law(Law::Add);
        let mut last = 0.0;
        let (passive, law) = control_random_road(&j, &control, &mut |f| {
            assert!(f >= last - 1e-12 && f <= 1.0, "progress {f} after {last}");
            last = f;
        })
        .expect("runs");
        assert_eq!(passive, random_road(&j, &mut |_| {}).expect("runs"));
        let actuator = control_time::actuator(&j.car, &control, control_time::FORCE_LIMIT.default).expect("a law");
        let direct =
            control_time::random_road_run(&j.car, &actuator, (j.class, j.seed, 10.0, 12.0), &mut |_| {}).expect("runs");
        assert_eq!(law, direct);
        assert_ne!(law.rms, passive.rms, "the law moves the ride");
        // Progress is reported now and then: the law's half was reached.
        assert!(last > 0.75, "the progress went on through the law's run: {last}");
    }

    #[test]
    fn the_half_cars_random_road_is_the_simulation_crates_run() {
        use qcar_sim::half_car::HalfCar;
        let j = HalfCarRandomJob {
            car: HalfCar::default(),
            class: RoadClass::C,
            seed: 1,
            speed_m_per_s: 15.0,
            duration_s: 10.0,
        };
        let answer = run(Job::HalfCarRandomRoad(j.clone()), crate::models::data, no_file, &mut |_| {}).expect("runs");
        let direct =
            qcar_sim::half_car::random::time_domain_run(&j.car, j.class, 1, 15.0, 10.0, &mut |_| {}).expect("runs");
        assert_eq!(answer, Answer::HalfCarRandomRoad(Box::new(direct)));
    }

    #[test]
    fn a_ride_reports_its_stretch() {
        let p = iso8608_profile(RoadClass::C, 300.0, 0.25, 1).expect("valid");
        let window = qcar_sim::profile::ride::RideWindow { channel: "1".into(), from_m: 50.0, length_m: Some(100.0) };
        let (road, from_m, _) = qcar_sim::profile::ride::window_road(&p, &window).expect("a stretch");
        let job =
            RideJob { car: QuarterCar::report_car(), road, channel: "iso8608_C".into(), from_m, speed_m_per_s: 20.0 };
        let (r, s) = ride(&job, &mut |_| {}).expect("rides");
        // The same as riding the profile's window directly.
        let (r2, s2, _) = qcar_sim::profile::ride::ride(&job.car, &p, &window, 20.0, &mut |_| {}).expect("rides");
        assert_eq!((r, s), (r2, s2));
    }

    #[test]
    fn the_control_pages_downloads_are_the_clis_data() {
        use qcar_sim::control::{Control, Law};
        let (car, sky) = (QuarterCar::report_car(), Control::with_law(Law::SkyhookIdeal));
        let lin = LinearModel::from_car(&car);
        let grid = qcar_plot::frf::chart_grid();
        let frf = ctl_export::controlled_frf(&lin, &sky, &grid).expect("a linear law");
        let json = export_text(Export::ControlFrf(car, sky, Format::Json), crate::models::data).expect("made");
        assert_eq!(json, ctl_export::controlled_frf_json(&car, &sky, &frf).expect("made").to_string());
        assert!(json.contains("\"closed_loop\"") && json.contains("\"invariant_values\""));
        // A semi-active law has no frequency response: the passive car's, with no control keys.
        let on_off = Control::with_law(Law::SkyhookOnOff);
        let csv = export_text(Export::ControlFrf(car, on_off, Format::Csv), crate::models::data).expect("made");
        assert_eq!(csv, export::frf_csv(&lin.frequency_response(&grid)));
        let bump =
            export_text(Export::ControlBump(car, on_off, 10.0, Format::Json), crate::models::data).expect("runs");
        assert!(bump.contains("\"actuator\"") && bump.contains("\"control\""), "{}", &bump[..200]);
        let ride = export_text(Export::ControlRide(car, sky, RoadClass::C, 20.0), crate::models::data).expect("made");
        let want = qcar_sim::control::linear::ride(&lin, &sky, RoadClass::C, 20.0).expect("stable");
        assert_eq!(
            ride,
            ctl_export::controlled_random_json(&car, &sky, Some(&want), &want.rms, None, None)
                .expect("made")
                .to_string()
        );
        let csv = export_text(Export::Tradeoff(car, sky, RoadClass::C, 20.0, Format::Csv), crate::models::data)
            .expect("made");
        // Every law's front and the Wk-weighted LQR's, as the CLI's.
        assert_eq!(csv.lines().count(), 1 + 6 * qcar_sim::control::tradeoff::TRADEOFF_POINTS);
        let cli = qcar_sim::control::tradeoff::every_front(
            &LinearModel::from_car(&car),
            &sky,
            RoadClass::C,
            20.0,
            qcar_sim::control::tradeoff::TRADEOFF_POINTS,
        );
        assert_eq!(csv, ctl_export::tradeoff_csv(&cli));
        // The runs worker's front for the chart is the download's.
        let bytes = (crate::models::control::RUNS_SERVE)(
            "wk-front",
            &crate::worker::protocol::encode(&(car, sky, (RoadClass::C, 20f64.to_bits()))).expect("encodes"),
            &mut |_| {},
        )
        .expect("runs");
        let points: Vec<qcar_sim::control::tradeoff::TradeoffPoint> =
            crate::worker::protocol::decode(&bytes).expect("decodes");
        assert_eq!(points, cli[5].points);
        // The pole plot's CSV: the passive car's two pairs, the law's, its locus.
        let poles = export_text(Export::Poles(car, sky), crate::models::data).expect("made");
        assert_eq!(poles, ctl_export::poles_csv(&car, &sky).expect("made"));
        assert!(
            poles.lines().filter(|l| l.starts_with("passive,")).count() == 2 && poles.contains("\nlocus,0,c-sky,100,")
        );
    }

    #[test]
    fn the_half_cars_downloads_are_the_clis_data() {
        use qcar_sim::half_car::{HalfCar, HalfCarBumpInput, export as hc};
        let car = HalfCar::default();
        let grid = qcar_plot::frf::chart_grid();
        let frf = qcar_sim::half_car::frequency_response(&car, 15.0, 0.3, &grid);
        assert_eq!(
            export_text(Export::HalfCarFrf(car, 15.0, 0.3, Format::Csv), crate::models::data).expect("made"),
            export::frf_csv(&frf)
        );
        let input = HalfCarBumpInput::default();
        let r = qcar_sim::half_car::simulate(&input).expect("runs");
        let json = export_text(Export::HalfCarBump(input, Format::Json), crate::models::data).expect("runs");
        assert_eq!(json, hc::bump_json(&input, &r, &r.traces(&input)).to_string());
        let modal = export_text(Export::HalfCarModal(car), crate::models::data).expect("made");
        assert!(
            modal.contains("\"undamped\"") && modal.contains("\"flat_ride\"") || modal.contains("olley"),
            "{}",
            &modal[..120]
        );
        let rms = qcar_sim::half_car::random::spectral_rms(&car, RoadClass::D, 20.0, 0.0);
        assert_eq!(
            export_text(Export::HalfCarRandom(car, RoadClass::D, 20.0, 0.0), crate::models::data).expect("made"),
            hc::random_json(&car, &rms, None).to_string()
        );
    }
}
