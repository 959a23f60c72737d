//! Command-line parsing. Flags for the car come from the parameter table (`--ms`, `--mu`, …);
//! every rejected value produces one line naming the field and its allowed range.

use qcar_plot::{BumpChart, FreqUnit, FrfView};
use qcar_sim::ride::RoadClass;
use qcar_sim::{
    BumpInput, CAR_PARAMS, CarParam, FrequencyGrid, FrfOutput, ParamError, QuarterCar, ROAD_PARAMS, RoadParam,
    RoadProfile, RoadShape, presets,
};

/// How results are printed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// A readable table (default).
    Table,
    /// JSON on stdout.
    Json,
    /// CSV on stdout.
    Csv,
}

/// A parsed command line.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    /// `qcar modal`.
    Modal { car: QuarterCar, format: Format },
    /// `qcar frf`.
    Frf { car: QuarterCar, grid: FrequencyGrid, format: Format },
    /// `qcar bump`.
    Bump { input: BumpInput, format: Format },
    /// `qcar random`: analytic RMS on an ISO 8608 road.
    Random {
        car: QuarterCar,
        class: RoadClass,
        speed_m_per_s: f64,
        format: Format,
        /// Also run the nonlinear model over a synthesised road: (seed, duration s).
        time_domain: Option<(u64, f64)>,
        /// Also sweep the damper (comfort vs road holding).
        design_map: bool,
    },
    /// `qcar plot frf|bump|modes … --svg FILE`.
    Plot { plot: Plot, svg_path: String, size: (u32, u32) },
    /// `--help` or no subcommand: print this text and exit 0.
    Help(String),
}

/// What `qcar plot` draws: the same charts as the web page.
#[derive(Debug, Clone, PartialEq)]
pub enum Plot {
    /// The frequency-response chart.
    Frf { car: QuarterCar, grid: FrequencyGrid, view: FrfView },
    /// One bump chart.
    Bump { input: BumpInput, chart: BumpChart },
    /// The mode-shape picture.
    Modes { car: QuarterCar },
}

/// A usage error: printed as one line on stderr, exit code 2.
#[derive(Debug, Clone, PartialEq)]
pub struct UsageError(pub String);

impl From<ParamError> for UsageError {
    fn from(e: ParamError) -> Self {
        UsageError(e.to_string())
    }
}

/// Flags that take no value.
const SWITCHES: [&str; 10] =
    ["json", "csv", "help", "phase", "report-view", "lin-x", "lin-y", "png", "time-domain", "design-map"];

/// Splits `--key value` / `--key=value` pairs and switches, in order.
fn split_flags(args: &[String]) -> Result<Vec<(String, Option<String>)>, UsageError> {
    let mut out = Vec::new();
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let Some(flag) = arg.strip_prefix("--") else {
            return Err(UsageError(format!("unexpected argument '{arg}' (flags start with --; see qcar --help)")));
        };
        if let Some((k, v)) = flag.split_once('=') {
            out.push((k.to_string(), Some(v.to_string())));
        } else if SWITCHES.contains(&flag) || flag == "h" {
            out.push((flag.to_string(), None));
        } else {
            match it.next() {
                Some(v) => out.push((flag.to_string(), Some(v.clone()))),
                None => return Err(UsageError(format!("--{flag} needs a value"))),
            }
        }
    }
    Ok(out)
}

fn parse_count(field: &'static str, text: &str) -> Result<usize, UsageError> {
    text.trim().parse::<usize>().map_err(|_| UsageError(format!("{field}: '{text}' is not a whole number")))
}

fn parse_hz(field: &'static str, text: &str) -> Result<f64, UsageError> {
    text.trim().parse::<f64>().map_err(|_| UsageError(format!("{field}: '{text}' is not a number (Hz)")))
}

/// Help text, generated from the parameter table.
pub fn help() -> String {
    let mut s = String::from(
        "qcar: the quarter-car suspension model on the command line\n\n\
         USAGE:\n  qcar modal [CAR FLAGS] [--json]\n  qcar frf   [CAR FLAGS] [--json | --csv] \
         [--freqs-hz F1,F2,... | --from HZ --to HZ --points N]\n  qcar bump  [--preset NAME] [CAR FLAGS] \
         [ROAD FLAGS] [--json | --csv]\n  qcar random [CAR FLAGS] [--class A..H] [--speed M_PER_S] [--json] [--design-map]\n             \
         [--time-domain [--seed N] [--duration S]]   (ISO 8608 road; default class C, 10 m/s, 60 s)\n  qcar plot  frf|bump|modes [the flags of that command] --svg FILE [--width PX --height PX]\n             \
         frf: [--output zs|zu|travel|sprung_accel|tire_force] [--unit hz|rad_s] [--phase] [--lin-x] [--lin-y] [--report-view]\n             \
         bump: [--chart displacement|sprung-accel|unsprung-accel|travel|tire-force|damper-coeff]\n\nCAR FLAGS (SI units; default: the report car):\n",
    );
    for p in &CAR_PARAMS {
        s.push_str(&format!(
            "  --{:<3} {:<22} {} to {} {} (default {})\n",
            p.key, p.label, p.min, p.max, p.unit, p.default
        ));
    }
    s.push_str("\nROAD FLAGS (bump only; default: SPEC.md's default bump):\n");
    s.push_str(&format!("  --shape {}\n", RoadShape::ALL.map(RoadShape::key).join("|")));
    for p in &ROAD_PARAMS {
        s.push_str(&format!(
            "  --{:<8} {:<17} {} to {} {} (default {})\n",
            p.key, p.label, p.min, p.max, p.unit, p.default
        ));
    }
    s.push_str("\nPRESETS (--preset, applied before the other flags):\n");
    for p in presets() {
        s.push_str(&format!("  {:<18} {}\n", p.key, p.name));
    }
    s.push_str(
        "\nFRF GRID: default 0.1 to 100 Hz, 400 log-spaced points.\n\
         Linear analyses of an asymmetric damper use the mean (cc + cr)/2.\n\
         Damper convention: v = żs − żu; v > 0 is rebound (cr), v < 0 compression (cc).\n\
         Bad flags or values: one line on stderr naming the field and range, exit code 2.\n",
    );
    s
}

/// Parses `args` (without the program name).
pub fn parse(args: &[String]) -> Result<Command, UsageError> {
    let Some((sub, rest)) = args.split_first() else {
        return Ok(Command::Help(help()));
    };
    if sub == "--help" || sub == "-h" || sub == "help" {
        return Ok(Command::Help(help()));
    }
    // `qcar plot KIND …` takes the flags of KIND plus the plot flags.
    let (sub, rest, plot_kind): (&str, &[String], Option<&str>) = if sub == "plot" {
        match rest.split_first() {
            Some((k, r)) if ["frf", "bump", "modes"].contains(&k.as_str()) => (k.as_str(), r, Some(k.as_str())),
            Some((k, _)) if k == "--help" => return Ok(Command::Help(help())),
            Some((k, _)) => {
                return Err(UsageError(format!(
                    "plot: '{}' is not a chart: expected frf, bump or modes",
                    k.chars().take(40).collect::<String>()
                )));
            }
            None => return Err(UsageError("plot: expected frf, bump or modes".into())),
        }
    } else {
        (sub.as_str(), rest, None)
    };
    let sub = sub.to_string();
    let flags = split_flags(rest)?;
    if flags.iter().any(|(k, _)| k == "help" || k == "h") {
        return Ok(Command::Help(help()));
    }
    let mut view = FrfView::default();
    let mut class = RoadClass::C;
    let (mut time_domain, mut design, mut seed, mut td_duration) = (false, false, 1u64, 60.0f64);
    let mut chart = BumpChart::SprungAccel;
    let (mut svg_path, mut width, mut height_px) = (None, 900u32, 520u32);
    let mut input = BumpInput::default();
    if let Some((_, v)) = flags.iter().find(|(k, _)| k == "preset") {
        let name = v.as_deref().unwrap_or_default();
        input = presets().into_iter().find(|p| p.key == name).map(|p| p.input).ok_or_else(|| {
            let names: Vec<&str> = presets().iter().map(|p| p.key).collect();
            UsageError(format!("preset: '{name}' is not a preset: allowed {}", names.join(", ")))
        })?;
    }
    let mut car = input.car;
    let mut shape = input.road.shape;
    let mut format = Format::Table;
    let (mut from, mut to, mut points, mut list) = (None, None, None, None);
    for (key, value) in &flags {
        let v = value.as_deref().unwrap_or_default();
        if let Some(p) = CarParam::from_key(key) {
            car.set(p, p.spec().parse(v)?)?;
            continue;
        }
        if sub == "random" && key == "speed" {
            input.speed_m_per_s = RoadParam::Speed.spec().parse(v)?;
            continue;
        }
        if sub == "random" {
            match key.as_str() {
                "time-domain" => {
                    time_domain = true;
                    continue;
                }
                "design-map" => {
                    design = true;
                    continue;
                }
                "seed" => {
                    seed = v
                        .trim()
                        .parse()
                        .map_err(|_| UsageError(format!("seed: '{v}' is not a whole number 0 to 2^64−1")))?;
                    continue;
                }
                "duration" => {
                    let spec =
                        qcar_sim::ParamSpec { min: 10.0, max: 600.0, default: 60.0, ..*RoadParam::Duration.spec() };
                    td_duration = spec.parse(v)?;
                    continue;
                }
                _ => {}
            }
        }
        if sub == "random" && key == "class" {
            class = RoadClass::from_key(v).ok_or_else(|| {
                UsageError(format!(
                    "class: '{}' is not an ISO 8608 road class: allowed A to H",
                    v.chars().take(20).collect::<String>()
                ))
            })?;
            continue;
        }
        if sub == "bump"
            && let Some(p) = RoadParam::from_key(key)
        {
            input.set_road(p, p.spec().parse(v)?)?;
            continue;
        }
        if plot_kind.is_some() {
            match (sub.as_str(), key.as_str()) {
                (_, "svg") => {
                    svg_path = Some(v.to_string());
                    continue;
                }
                (_, "png") => {
                    return Err(UsageError(
                        "png: not built in (it would need fonts the project does not ship); use --svg FILE and convert it (e.g. rsvg-convert)".into(),
                    ));
                }
                (_, "width") => {
                    width = parse_count("width", v)?.clamp(200, 4000) as u32;
                    continue;
                }
                (_, "height") => {
                    height_px = parse_count("height", v)?.clamp(150, 4000) as u32;
                    continue;
                }
                ("frf", "output") => {
                    view.output = FrfOutput::from_key(v.trim()).ok_or_else(|| {
                        let keys: Vec<&str> = FrfOutput::ALL.iter().map(|o| o.key()).collect();
                        UsageError(format!("output: '{v}' is not an output: allowed {}", keys.join(", ")))
                    })?;
                    continue;
                }
                ("frf", "unit") => {
                    view.unit = match v.trim() {
                        "hz" => FreqUnit::Hz,
                        "rad_s" => FreqUnit::RadPerS,
                        _ => return Err(UsageError(format!("unit: '{v}' is not a unit: allowed hz, rad_s"))),
                    };
                    continue;
                }
                ("frf", "phase") => {
                    view.phase = true;
                    continue;
                }
                ("frf", "lin-x") => {
                    view.x_log = false;
                    continue;
                }
                ("frf", "lin-y") => {
                    view.y_log = false;
                    continue;
                }
                ("frf", "report-view") => {
                    view = FrfView::report();
                    continue;
                }
                ("bump", "chart") => {
                    chart = BumpChart::ALL.into_iter().find(|c| c.key() == v.trim()).ok_or_else(|| {
                        let keys: Vec<&str> = BumpChart::ALL.iter().map(|c| c.key()).collect();
                        UsageError(format!("chart: '{v}' is not a bump chart: allowed {}", keys.join(", ")))
                    })?;
                    continue;
                }
                (_, "json" | "csv") => {
                    return Err(UsageError(format!("unknown flag --{key} for 'qcar plot {sub}' (see qcar --help)")));
                }
                _ => {}
            }
        }
        match (sub.as_str(), key.as_str()) {
            (_, "json") => format = Format::Json,
            ("bump", "csv") => format = Format::Csv,
            (_, "preset") => {}
            ("bump", "shape") => shape = RoadShape::from_key(v.trim())?,
            ("frf", "csv") => format = Format::Csv,
            ("frf", "from") => from = Some(parse_hz("from", v)?),
            ("frf", "to") => to = Some(parse_hz("to", v)?),
            ("frf", "points") => points = Some(parse_count("points", v)?),
            ("frf", "freqs-hz") => {
                let fs: Result<Vec<f64>, UsageError> =
                    v.split(',').filter(|s| !s.trim().is_empty()).map(|s| parse_hz("freqs-hz", s)).collect();
                list = Some(fs?);
            }
            _ => return Err(UsageError(format!("unknown flag --{key} for 'qcar {sub}' (see qcar --help)"))),
        }
    }
    if plot_kind.is_some() {
        let svg_path = svg_path.ok_or_else(|| UsageError("svg: qcar plot needs --svg FILE".into()))?;
        let plot = match sub.as_str() {
            "frf" => {
                let grid = FrequencyGrid::log_hz(from.unwrap_or(0.1), to.unwrap_or(100.0), points.unwrap_or(400))?;
                Plot::Frf { car, grid, view }
            }
            "bump" => {
                let input = BumpInput {
                    car,
                    road: RoadProfile::new(shape, input.road.height_m, input.road.length_m)?,
                    ..input
                };
                input.validate()?;
                Plot::Bump { input, chart }
            }
            _ => Plot::Modes { car },
        };
        return Ok(Command::Plot { plot, svg_path, size: (width, height_px) });
    }
    match sub.as_str() {
        "modal" => Ok(Command::Modal { car, format }),
        "random" => Ok(Command::Random {
            car,
            class,
            speed_m_per_s: input.speed_m_per_s,
            format,
            time_domain: time_domain.then_some((seed, td_duration)),
            design_map: design,
        }),
        "bump" => {
            let road = RoadProfile::new(shape, input.road.height_m, input.road.length_m)?;
            let input = BumpInput { car, road, ..input };
            input.validate()?;
            Ok(Command::Bump { input, format })
        }
        "frf" => {
            let grid = match list {
                Some(fs) => {
                    if from.is_some() || to.is_some() || points.is_some() {
                        return Err(UsageError("freqs-hz: give either --freqs-hz or --from/--to/--points".into()));
                    }
                    FrequencyGrid::from_hz(fs)?
                }
                None => FrequencyGrid::log_hz(from.unwrap_or(0.1), to.unwrap_or(100.0), points.unwrap_or(400))?,
            };
            Ok(Command::Frf { car, grid, format })
        }
        other => Err(UsageError(format!(
            "unknown subcommand '{other}': expected modal, frf, bump, random or plot (see qcar --help)"
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(line: &str, expect: Result<&str, &str>) {
        let args: Vec<String> = line.split_whitespace().map(String::from).collect();
        match (parse(&args), expect) {
            (Ok(cmd), Ok(fragment)) => assert!(format!("{cmd:?}").contains(fragment), "{line}: {cmd:?}"),
            (Err(UsageError(msg)), Err(fragment)) => assert!(msg.contains(fragment), "{line}: '{msg}'"),
            (got, want) => panic!("{line}: got {got:?}, want {want:?}"),
        }
    }

    #[test]
    fn command_lines() {
        check("modal", Ok("Modal"));
        check("modal --json --ms 300", Ok("sprung_mass_kg: 300.0"));
        check("modal --ms=300", Ok("sprung_mass_kg: 300.0"));
        check("frf --csv --points 5", Ok("Csv"));
        check("frf --freqs-hz 0.5,1.377,10", Ok("[0.5, 1.377, 10.0]"));
        check("modal --ms -5", Err("Sprung mass (ms) = -5 kg is out of range: allowed 20 to 2000 kg"));
        check("modal --ms abc", Err("'abc' is not a number"));
        check("modal --kt NaN", Err("Tire rate (kt) must be a finite number"));
        check("modal --ms", Err("--ms needs a value"));
        check("modal --csv", Err("unknown flag --csv for 'qcar modal'"));
        check("frf --from 10 --to 1", Err("must be above"));
        check("frf --points 1", Err("points"));
        check("frf --points x", Err("not a whole number"));
        check("frf --freqs-hz 1,-2", Err("freqs-hz"));
        check("frf --freqs-hz 1 --points 3", Err("either"));
        check("wobble", Err("unknown subcommand 'wobble'"));
        check("modal extra", Err("unexpected argument 'extra'"));
        check("", Ok("Help"));
        check("frf --help", Ok("Help"));
        check("bump", Ok("HalfSine"));
        check("bump --shape pothole --height 0.05 --length 0.8 --speed 8.3", Ok("Pothole"));
        check("bump --preset report-asymmetric", Ok("rebound_damping_n_s_per_m: 750.0"));
        check("bump --preset report-asymmetric --cr 900", Ok("rebound_damping_n_s_per_m: 900.0"));
        check("bump --preset nope", Err("preset: 'nope' is not a preset"));
        check("bump --speed 0", Err("Speed (speed) = 0 m/s is out of range: allowed 0.5 to 70 m/s"));
        check("bump --length -1", Err("Bump length (length)"));
        check("bump --duration 1e9", Err("Duration (duration)"));
        check("bump --height nan", Err("Bump height (height) must be a finite number"));
        check("bump --shape square", Err("'square' is not a road shape"));
        check("modal --speed 3", Err("unknown flag --speed for 'qcar modal'"));
        check("random --class d --speed 25", Ok("class: D"));
        check("random --class Z", Err("'Z' is not an ISO 8608 road class: allowed A to H"));
        check("random --time-domain --seed 42 --duration 20", Ok("Some((42, 20.0))"));
        check("random --design-map", Ok("design_map: true"));
        check("random --time-domain --seed x", Err("seed: 'x' is not a whole number"));
        check(
            "random --time-domain --duration 5",
            Err("Duration (duration) = 5 s is out of range: allowed 10 to 600 s"),
        );
        check("random --speed 0", Err("Speed (speed)"));
        check("plot frf --svg a.svg --output tire_force --unit rad_s", Ok("TireForce"));
        check("plot frf --svg a.svg --report-view", Ok("RadPerS"));
        check("plot bump --svg b.svg --chart tire-force --speed 15", Ok("TireForce"));
        check("plot modes --svg m.svg --ms 300", Ok("Modes"));
        check("plot frf", Err("needs --svg FILE"));
        check("plot wobble --svg x", Err("'wobble' is not a chart"));
        check("plot frf --svg a --output nope", Err("'nope' is not an output"));
        check("plot bump --svg a --chart nope", Err("'nope' is not a bump chart"));
        check("plot frf --svg a --png", Err("png: not built in"));
        check("plot modes --svg a --speed 3", Err("unknown flag --speed for 'qcar modes'"));
    }
}
