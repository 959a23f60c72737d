//! The real-road panel: a measured profile (a file picked or dropped, read in the browser) or a
//! synthetic ISO 8608 one, its International Roughness Index per segment and overall, and the
//! car riding a stretch of it with the bump panel's charts and animation. The ride waits for
//! the sliders to rest (a stretch takes tens of milliseconds to simulate).

use std::rc::Rc;

use qcar_plot::ticks::{format_number, format_sig as fmt};
use qcar_plot::{Figure, iri_segments_chart, profile_chart};
use qcar_sim::profile::iri::{IN_PER_MI_PER_M_PER_KM, IriOptions, IriReport, iri, roughness_band};
use qcar_sim::profile::parse::to_csv;
use qcar_sim::profile::ride::{ProfileRoad, RideSummary, RideWindow, ride, window_road};
use qcar_sim::profile::synthetic::{class_iri_m_per_km, iso8608_profile};
use qcar_sim::profile::{LengthUnit, Profile};
use qcar_sim::ride::RoadClass;
use qcar_sim::{BumpInput, BumpResponse, QuarterCar};
use yew::prelude::*;

use super::bump_playback::BumpPlayback;
use crate::components::chart_canvas::ChartCanvas;
use crate::components::export_bar::{export_bar, picture_buttons, teaching, text_button};
use crate::components::file_drop::FileDrop;
use crate::components::form::{number_input, paragraphs, select_field, use_draft, value_table};
use crate::dom::{input_value, select_value};
use crate::export::car_stem_of;
use crate::hooks::use_debounced;
use crate::results::Shared;

/// Properties of [`RealRoadPanel`].
#[derive(Properties, PartialEq)]
pub struct RealRoadPanelProps {
    /// The car that rides the road.
    pub car: QuarterCar,
}

/// A profile on the page and where it came from.
#[derive(Debug, PartialEq)]
pub struct Loaded {
    /// File name, or the synthetic profile's description.
    pub name: String,
    /// The profile.
    pub profile: Profile,
}

/// Segment lengths offered, (m, label).
const SEGMENTS: [(f64, &str); 5] =
    [(10.0, "10 m"), (20.0, "20 m"), (100.0, "100 m"), (160.9344, "0.1 mi"), (1000.0, "1 km")];
/// Ride lengths offered, m.
const RIDE_LENGTHS: [f64; 4] = [50.0, 100.0, 200.0, 300.0];
/// Synthetic lengths offered, m.
const SYNTH_LENGTHS: [f64; 4] = [200.0, 500.0, 1000.0, 5000.0];

/// `(value, "N m")` options.
fn metres(values: &[f64]) -> Vec<(String, String)> {
    values.iter().map(|v| (v.to_string(), format!("{} m", format_number(*v)))).collect()
}

fn synthetic(class: RoadClass, length_m: f64, seed: u64) -> Result<Loaded, String> {
    iso8608_profile(class, length_m, 0.25, seed)
        .map(|profile| Loaded {
            name: format!("synthetic ISO 8608 class {} ({} m, seed {seed})", class.key(), format_number(length_m)),
            profile,
        })
        .map_err(|e| e.to_string())
}

/// A name fit for a file: letters, digits and dashes.
fn stem_of(name: &str) -> String {
    let s: String =
        name.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '-' }).collect();
    let s = s.split('-').filter(|p| !p.is_empty()).collect::<Vec<_>>().join("-");
    s.chars().take(48).collect()
}

/// A ride: its response, summary and the road it rode (for the animation).
type RideRun = (Shared<BumpResponse>, RideSummary, Shared<ProfileRoad>, QuarterCar);

fn iri_table(report: &IriReport, ms: f64) -> Html {
    html! {
        <table id="iri-table" data-ms={format!("{ms:.2}")}>
            <caption>{ "IRI: the Golden Car at 80 km/h over the 250 mm moving average (Sayers 1995, ASTM E1926)" }</caption>
            <thead><tr><th>{ "channel" }</th><th>{ "length (m)" }</th><th>{ "IRI (m/km)" }</th><th>{ "IRI (in/mi)" }</th><th>{ "band" }</th></tr></thead>
            <tbody>
                { for report.channels.iter().map(|c| html! {
                    <tr>
                        <th scope="row">{ c.name.clone() }</th>
                        <td class="num">{ format_number((c.length_m * 100.0).round() / 100.0) }</td>
                        <td class="num" data-q="iri">{ fmt(c.iri_m_per_km, 4) }</td>
                        <td class="num">{ fmt(c.iri_in_per_mi, 4) }</td>
                        <td>{ roughness_band(c.iri_m_per_km) }</td>
                    </tr>
                }) }
                if report.channels.len() > 1 {
                    <tr><th scope="row">{ "MRI (mean of the wheel paths)" }</th><td></td>
                        <td class="num" data-q="mri">{ fmt(report.mri_m_per_km, 4) }</td>
                        <td class="num">{ fmt(report.mri_m_per_km * IN_PER_MI_PER_M_PER_KM, 4) }</td>
                        <td>{ roughness_band(report.mri_m_per_km) }</td></tr>
                }
            </tbody>
        </table>
    }
}

fn ride_table(s: &RideSummary) -> Html {
    let rows = vec![
        ("accel", "RMS body acceleration (m/s²)".to_string(), fmt(s.rms_sprung_accel_m_s2, 4)),
        (
            "weighted",
            "Wk-weighted RMS, ISO 2631-1 (m/s²)".to_string(),
            format!("{} ({}, indicative)", fmt(s.weighted_rms_sprung_accel_m_s2, 4), s.comfort),
        ),
        ("travel", "RMS suspension travel (mm)".to_string(), fmt(s.rms_travel_m * 1e3, 4)),
        ("tire", "RMS dynamic tire load (N)".to_string(), fmt(s.rms_dynamic_tire_load_n, 4)),
        ("airborne", "Time airborne (%)".to_string(), fmt(s.airborne_fraction * 100.0, 3)),
    ];
    let caption = format!(
        "The car on '{}' from {} m, {} m at {} km/h ({} s)",
        s.channel,
        format_number((s.from_m * 100.0).round() / 100.0),
        format_number((s.length_m * 100.0).round() / 100.0),
        crate::export::kmh_text(s.speed_m_per_s),
        fmt(s.duration_s, 3)
    );
    value_table("ride-table", caption, rows)
}

/// The real-road panel.
#[function_component(RealRoadPanel)]
pub fn real_road_panel(props: &RealRoadPanelProps) -> Html {
    crate::perf::count_render("real-road-panel");
    let car = props.car;
    let loaded = use_state(|| None::<Shared<Loaded>>);
    let error = use_state(|| None::<String>);
    let class = use_state(|| RoadClass::C);
    let synth_len = use_state(|| 500.0f64);
    let seed = use_state(|| 1u64);
    let unit = use_state(|| LengthUnit::M);
    let segment = use_state(|| 100.0f64);
    let channel = use_state(|| 0usize);
    let speed = use_state(|| 20.0f64);
    let from = use_state(|| 0.0f64);
    let ride_len = use_state(|| 200.0f64);

    let generate = {
        let (loaded, error, class, synth_len, seed, channel) =
            (loaded.clone(), error.clone(), class.clone(), synth_len.clone(), seed.clone(), channel.clone());
        Callback::from(move |_: ()| match synthetic(*class, *synth_len, *seed) {
            Ok(l) => {
                loaded.set(Some(Shared(Rc::new(l))));
                channel.set(0);
                error.set(None);
            }
            Err(e) => error.set(Some(e)),
        })
    };
    {
        // A road to start from: synthetic class C.
        let generate = generate.clone();
        use_effect_with((), move |_| generate.emit(()));
    }
    let on_file = {
        let (loaded, error, unit, channel) = (loaded.clone(), error.clone(), unit.clone(), channel.clone());
        Callback::from(move |file: web_sys::File| {
            let (loaded, error, channel) = (loaded.clone(), error.clone(), channel.clone());
            let name = file.name();
            crate::offload::read_profile(file, *unit, move |result| match result {
                Ok(profile) => {
                    loaded.set(Some(Shared(Rc::new(Loaded { name: name.clone(), profile }))));
                    channel.set(0);
                    error.set(None);
                }
                // The last good profile stays.
                Err(e) => error.set(Some(e)),
            });
        })
    };
    let on_error = {
        let error = error.clone();
        Callback::from(move |msg: String| error.set(Some(msg)))
    };

    // The IRI and how long it took, ms (`data-ms` on the table: the browser benchmark reads it).
    let report = use_memo(((*loaded).clone(), segment.to_bits()), |(l, seg)| {
        l.as_ref().map(|l| {
            let t0 = crate::perf::now_ms();
            let r = iri(&l.profile, &IriOptions { segment_m: Some(f64::from_bits(*seg)), running: false });
            r.map(|r| (r, crate::perf::now_ms() - t0)).map_err(|e| e.to_string())
        })
    });
    let window = RideWindow { channel: (*channel + 1).to_string(), from_m: *from, length_m: Some(*ride_len) };
    let settled = use_debounced(((*loaded).clone(), car, window.clone(), speed.to_bits()), 250);
    let run = use_memo(settled, |(l, car, window, v)| {
        let l = l.as_ref()?;
        let p = &l.profile;
        // The stretch, shortened to what the profile has from its start.
        let left = (p.length_m() - window.from_m).max(0.0);
        let w = RideWindow { length_m: window.length_m.map(|len| len.min(left)), ..window.clone() };
        let result = ride(car, p, &w, f64::from_bits(*v), &mut |_| {}).map_err(|e| e.to_string()).and_then(|(r, s)| {
            let road = window_road(p, &w).map_err(|e| e.to_string())?.0;
            Ok((Shared(Rc::new(r)), s, Shared(Rc::new(road)), *car))
        });
        Some(result)
    });
    // The last good ride stays on screen while a bad window is refused.
    let last_ride = use_mut_ref(|| None::<RideRun>);
    let ride_error = match run.as_ref() {
        Some(Ok(r)) => {
            *last_ride.borrow_mut() = Some(r.clone());
            None
        }
        Some(Err(e)) => Some(e.clone()),
        None => None,
    };
    let shown_ride = last_ride.borrow().clone();

    let loaded_now = (*loaded).clone();
    let name = loaded_now.as_ref().map_or_else(String::new, |l| l.name.clone());
    let stem = stem_of(&name);
    let ride_span = shown_ride
        .as_ref()
        .map(|(_, s, _, _)| (s.from_m - loaded_now.as_ref().map_or(0.0, |l| l.profile.start_m), s.length_m));
    let profile_figure =
        use_memo((loaded_now.clone(), ride_span.map(|(a, b)| (a.to_bits(), b.to_bits()))), |(l, span)| {
            l.as_ref().map(|l| {
                let span = span.map(|(a, b)| (f64::from_bits(a), f64::from_bits(b)));
                Rc::new(Figure::Xy(profile_chart(&l.profile, "Road profile", span)))
            })
        });
    let iri_figure = use_memo(Rc::clone(&report), |r| match r.as_ref() {
        Some(Ok((r, _))) => Some(Rc::new(Figure::Xy(iri_segments_chart(r)))),
        _ => None,
    });

    let on_class = {
        let class = class.clone();
        Callback::from(move |e: Event| {
            if let Some(c) = RoadClass::from_key(&select_value(&e)) {
                class.set(c);
            }
        })
    };
    let on_synth_len = {
        let synth_len = synth_len.clone();
        Callback::from(move |e: Event| {
            if let Ok(v) = select_value(&e).parse::<f64>() {
                synth_len.set(v);
            }
        })
    };
    let seed_draft = use_draft();
    let on_seed = {
        let seed = seed.clone();
        Callback::from(move |e: Event| {
            if let Ok(v) = input_value(&e).trim().parse::<u64>() {
                seed.set(v);
            }
        })
    };
    let on_generate = {
        let generate = generate.clone();
        Callback::from(move |_: MouseEvent| generate.emit(()))
    };
    let on_unit = {
        let unit = unit.clone();
        Callback::from(move |e: Event| {
            if let Some(u) = LengthUnit::from_key(&select_value(&e)) {
                unit.set(u);
            }
        })
    };
    let on_segment = {
        let segment = segment.clone();
        Callback::from(move |e: Event| {
            if let Ok(v) = select_value(&e).parse::<f64>() {
                segment.set(v);
            }
        })
    };
    let on_channel = {
        let channel = channel.clone();
        Callback::from(move |e: Event| {
            if let Ok(v) = select_value(&e).parse::<usize>() {
                channel.set(v);
            }
        })
    };
    let on_speed = {
        let speed = speed.clone();
        Callback::from(move |e: InputEvent| {
            let el: web_sys::HtmlInputElement = e.target_unchecked_into();
            let kmh = el.value_as_number();
            if kmh.is_finite() {
                speed.set((kmh / 3.6).clamp(1.0, 60.0));
            }
        })
    };
    let from_draft = use_draft();
    let on_from = {
        let (from, error) = (from.clone(), error.clone());
        Callback::from(move |e: Event| match input_value(&e).trim().parse::<f64>() {
            Ok(v) if v.is_finite() && v >= 0.0 => from.set(v),
            _ => error.set(Some("Ride from: enter a distance in metres, 0 or more".into())),
        })
    };
    let on_ride_len = {
        let ride_len = ride_len.clone();
        Callback::from(move |e: Event| {
            if let Ok(v) = select_value(&e).parse::<f64>() {
                ride_len.set(v);
            }
        })
    };

    let channels: Vec<String> =
        loaded_now.as_ref().map(|l| l.profile.channels.iter().map(|c| c.name.clone()).collect()).unwrap_or_default();
    let kmh = (*speed * 36.0).round() / 10.0;
    let report_html = match report.as_ref() {
        Some(Ok((r, ms))) => iri_table(r, *ms),
        Some(Err(e)) => html! { <div class="notice" role="alert">{ e.clone() }</div> },
        None => html! {},
    };
    let mut profile_buttons = Vec::new();
    if let (Some(fig), Some(l)) = (profile_figure.as_ref(), loaded_now.as_ref()) {
        let caption = format!("Profile {name}{}Quarter-Car Lab", qcar_plot::caption::SEPARATOR);
        profile_buttons = picture_buttons("profile-chart", fig, &format!("profile-{stem}"), caption);
        let l = l.clone();
        profile_buttons.push(text_button("CSV", format!("profile-{stem}.csv"), "text/csv", move || to_csv(&l.profile)));
    }
    let mut iri_buttons = Vec::new();
    if let (Some(fig), Some(Ok((r, _)))) = (iri_figure.as_ref(), report.as_ref()) {
        let caption = format!("IRI of profile {name}{}Quarter-Car Lab", qcar_plot::caption::SEPARATOR);
        iri_buttons = picture_buttons("iri-chart", fig, &format!("iri-{stem}"), caption);
        let (r1, r2) = (r.clone(), r.clone());
        iri_buttons
            .push(text_button("CSV", format!("iri-{stem}.csv"), "text/csv", move || qcar_sim::export::iri_csv(&r1)));
        iri_buttons.push(text_button("JSON", format!("iri-{stem}.json"), "application/json", move || {
            qcar_sim::export::iri_json(&r2).to_string()
        }));
    }
    // The car the ride was run with (not the live one: while a slider moves, the shown ride
    // and its animation stay as they are until the ride is run again).
    let ride_html = shown_ride.map(|(r, s, road, car)| {
        let input = BumpInput { car, speed_m_per_s: s.speed_m_per_s, duration_s: s.duration_s, ..BumpInput::default() };
        let road_stem = format!("{stem}-from{}m-v{}kmh", format_number(s.from_m.round()), format_number(kmh));
        let road_words = format!(
            "Profile {name}, channel {}, {}–{} m, at {} km/h",
            s.channel,
            format_number(s.from_m.round()),
            format_number((s.from_m + s.length_m).round()),
            format_number(kmh)
        );
        let name = format!("ride-{}-{road_stem}", car_stem_of(&car));
        let (r1, r2, s2) = (r.clone(), r.clone(), s.clone());
        let buttons = vec![
            text_button("CSV", format!("{name}.csv"), "text/csv", move || qcar_sim::export::bump_csv(&r1)),
            text_button("JSON", format!("{name}.json"), "application/json", move || {
                qcar_sim::export::ride_json(&car, &s2, &r2).to_string()
            }),
        ];
        html! {
            <>
            { ride_table(&s) }
            { export_bar("ride-export", buttons) }
            <BumpPlayback {input} response={r} real_road={Some(road)} id_prefix="ride-" road_stem={AttrValue::from(road_stem)} road_words={AttrValue::from(road_words)} />
            </>
        }
    });
    let class_rows = RoadClass::ALL.into_iter().map(|c| {
        let v = class_iri_m_per_km(c);
        html! { <tr><th scope="row">{ format!("{}{}", c.key(), c.name().map(|n| format!(" ({n})")).unwrap_or_default()) }</th><td class="num">{ fmt(v, 3) }</td><td>{ roughness_band(v) }</td></tr> }
    });
    html! {
        <section class="panel real-road-panel" id="real-road-panel" aria-label="Real road and IRI">
            <h2>{ "Real road: a measured profile and its International Roughness Index" }</h2>
            <div class="controls">
                <FileDrop id="profile-file" label="Open a profile (CSV or ERD) " accept=".csv,.txt,.erd,.ERD,text/csv,text/plain"
                    {on_file} {on_error} />
                { select_field("profile-unit", "elevation unit if the file states none ",
                    LengthUnit::ALL.iter().map(|u| (u.key().to_string(), u.key().to_string())).collect(), unit.key(), on_unit) }
            </div>
            <div class="controls">
                { select_field("synthetic-class", "or a synthetic ISO 8608 road: class ",
                    RoadClass::ALL.iter().map(|c| (c.key().to_string(), format!("{}{}", c.key(), c.name().map(|n| format!(" {n}")).unwrap_or_default()))).collect(), class.key(), on_class) }
                { select_field("synthetic-length", "length ", metres(&SYNTH_LENGTHS), &synth_len.to_string(), on_synth_len) }
                <label>{ "seed " }{ number_input("synthetic-seed", ("0", "1"), seed.to_string(), &seed_draft, on_seed) }</label>
                <button type="button" id="synthetic-generate" onclick={on_generate}>{ "Make this road" }</button>
            </div>
            if let Some(e) = (*error).clone() { <div class="notice" role="alert" id="real-road-error">{ e }</div> }
            <p class="note" id="profile-name">{ format!("Profile: {name}") }</p>
            { report_html }
            <div class="controls">
                { select_field("iri-segment", "IRI segments ",
                    SEGMENTS.iter().map(|(v, l)| (v.to_string(), l.to_string())).collect(), &segment.to_string(), on_segment) }
            </div>
            <div class="chart-pair">
                if let Some(fig) = profile_figure.as_ref() {
                    <div>
                        <ChartCanvas id="profile-chart" figure={Rc::clone(fig)} aria_label="Road profile: elevation against distance" />
                        { export_bar("profile-export", profile_buttons) }
                    </div>
                }
                if let Some(fig) = iri_figure.as_ref() {
                    <div>
                        <ChartCanvas id="iri-chart" figure={Rc::clone(fig)} aria_label="IRI per segment with the overall value and the roughness bands" />
                        { export_bar("iri-export", iri_buttons) }
                    </div>
                }
            </div>
            <h3>{ "The car on this road" }</h3>
            <div class="controls">
                if channels.len() > 1 {
                    { select_field("ride-channel", "wheel path ",
                        channels.iter().enumerate().map(|(i, c)| (i.to_string(), c.clone())).collect(), &channel.to_string(), on_channel) }
                }
                <label>{ "from (m) " }{ number_input("ride-from", ("0", "10"), from.to_string(), &from_draft, on_from) }</label>
                { select_field("ride-length", "stretch ", metres(&RIDE_LENGTHS), &ride_len.to_string(), on_ride_len) }
                <label>{ "speed " }
                    <input type="range" id="ride-speed" min="10" max="150" step="1" value={kmh.to_string()} oninput={on_speed}
                        aria-label="Ride speed (km/h)" />
                    { format!("{} km/h", format_number(kmh)) }
                </label>
            </div>
            if let Some(e) = ride_error { <div class="notice" role="alert" id="ride-error">{ e }</div> }
            { for ride_html }
            { teaching("What is the IRI?", paragraphs(&[
                "The International Roughness Index is what road agencies report for every measured profile: a standard quarter car, the Golden Car (per unit body mass: tire 653 s⁻², spring 63.3 s⁻², damper 6 s⁻¹, wheel 0.15), drives the profile at 80 km/h, and the IRI is how far its suspension moves, accumulated, per distance driven: metres per kilometre (or inches per mile). A road with IRI 2 m/km makes the Golden Car's suspension travel 2 m up and down over each kilometre.",
                "The profile is first averaged over 250 mm (a tire's footprint bridges the texture), then fed to the car as a slope. Between two samples the slope is constant, so the car's motion over one sample interval is exact: the state moves by a fixed matrix, the state-transition matrix exp(A·Δt). The car starts moving with the mean slope of the first 11 m. Grade does not count: a constant slope moves body and wheel together.",
                "The Golden Car is a filter: it responds most to wavelengths near 15 m (body bounce at 80 km/h) and 2.3 m (wheel hop) and little to very long waves (hills) or very short ones. Your car, at your speed, is another filter: compare its ride below with the IRI.",
                "Bands: the US federal rating of highways (23 CFR 490.313): good below 95 in/mi (1.50 m/km), fair to 170 in/mi (2.68 m/km), poor above. Streets and unpaved roads are judged on other scales.",
            ])) }
            { teaching("ISO 8608 classes and the IRI", html! {
                <>
                <p>{ "An ISO 8608 road of class A to H has a displacement spectrum Gd(n0)·(n/n0)⁻², a white spectrum of slope; through the linear Golden Car a Gaussian profile of that spectrum has an IRI of √(2/π)·σ, σ the RMS of the suspension's rate. Each class quadruples Gd(n0) and doubles the IRI. The figures below are that expectation, over 0.011–2.83 cycles/m; a finite stretch scatters about it (try a few seeds)." }</p>
                <table id="class-iri"><thead><tr><th>{ "ISO 8608 class" }</th><th>{ "expected IRI (m/km)" }</th><th>{ "band" }</th></tr></thead>
                    <tbody>{ for class_rows }</tbody></table>
                <p>{ "So a class A road (very good by ISO 8608) is already fair by the highway rating, and class C (average) is poor: the classes were written for vehicle testing, the IRI bands for highway maintenance." }</p>
                </>
            }) }
            { teaching("How the car rides a measured road", paragraphs(&[
                "The stretch is averaged over 250 mm like the IRI's (the tire's enveloping), its grade (the straight line fitted to the stretch) is removed and the car starts at rest at its static height on the first point; between samples the road is a straight line. The charts, the metrics and the animation are the bump panel's, over the stretch; the comfort figure is the Wk-weighted RMS of the body acceleration over the whole ride.",
            ])) }
        </section>
    }
}
