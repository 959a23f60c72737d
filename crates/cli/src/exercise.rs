//! `qcar exercise [--model KEY]`: an exercise's link (its query) on any model that supplies one
//! (`qcar_sim::exercise::Subject`), with the answers for the instructor; with `--variants N`, one
//! link per student (each car drawn from the `--vary` ranges with the seed) and their answers as
//! CSV for marking. The link's format and the answers are the simulation's, the same code the
//! page checks with. A model's exercise is its case's flags ([`ExerciseCli`], in its folder)
//! and a line in `crate::models::EXERCISES`; `--model` chooses one (the quarter car without it).

use clap::{Arg, ArgAction, ArgMatches, Command, value_parser};
use qcar_sim::SolverSettings;
use qcar_sim::exercise::lms::{Bank, check_base_url};
use qcar_sim::exercise::variants::{Vary, variants};
use qcar_sim::exercise::{DEFAULT_TRIES, Exercise, Quantity, Question, Subject, Tolerance};
use serde_json::json;

use crate::Failure;
use crate::flags::switch;
use crate::lms::{LmsOutputs, write_moodle, write_qti, write_scorm};
use crate::matches::{UsageError, flag, text, value};

/// A model's exercise on the command line: its case's flags and how to read them.
pub trait ExerciseCli: 'static {
    /// The model.
    type S: Subject;
    /// `--model`'s value.
    const KEY: &'static str;
    /// The flags of its case (the car, the road).
    fn args() -> Vec<Arg>;
    /// The case of the flags given.
    fn case(m: &ArgMatches) -> Result<<Self::S as Subject>::Case, UsageError>;
}

/// A model with exercises: its key, its command, and how to run it.
pub struct ExerciseModel {
    /// `--model`'s value.
    pub key: &'static str,
    /// The command with the model's flags (given every model's key, `--model`'s values).
    pub command: fn(&[&'static str]) -> Command,
    /// What it prints (or the files it writes).
    pub run: fn(&ArgMatches) -> Result<String, Failure>,
}

/// The registration of `E` (a line of `crate::models::EXERCISES`).
pub const fn registered<E: ExerciseCli>() -> ExerciseModel {
    ExerciseModel { key: E::KEY, command: exercise_cmd::<E>, run: run_matches::<E> }
}

/// What `qcar exercise` was asked.
#[derive(Debug, Clone, PartialEq)]
pub struct ExerciseCommand<S: Subject> {
    /// The exercise.
    pub exercise: Exercise<S>,
    /// The car and roads as handed out (the variants' base).
    pub case: S::Case,
    /// The page's address to put before the query (`None`: the query alone).
    pub url: Option<String>,
    /// Variants: how many, the seed, the ranges.
    pub variants: Option<(usize, u64, Vec<Vary>)>,
    /// JSON instead of text (one link) or CSV (variants).
    pub json: bool,
    /// The LMS files to write.
    pub lms: LmsOutputs,
}

fn list(name: &'static str, value_name: &'static str, help: &'static str) -> Arg {
    Arg::new(name).long(name).value_name(value_name).help(help).action(ArgAction::Append).help_heading("Exercise")
}

/// The command, with the case's flags of `E`; `models`: every model's key, the default first.
pub fn exercise_cmd<E: ExerciseCli>(models: &[&'static str]) -> Command {
    let keys: Vec<&str> = <E::S as Subject>::Quantity::all().into_iter().map(|q| q.key()).collect();
    let models = models.to_vec();
    Command::new("exercise")
        .about("An exercise as a link: questions the page checks, hidden parameters, one variant per student")
        .arg(
            Arg::new("model")
                .long("model")
                .value_name("MODEL")
                .help(format!(
                    "The model (its own flags: qcar exercise --model MODEL --help) [default: {}]",
                    models[0]
                ))
                .value_parser(clap::builder::PossibleValuesParser::new(models))
                .help_heading("Exercise"),
        )
        .args(E::args())
        .arg(list("ask", "QUANTITY", "A question (repeat, or a comma list): what the student computes").required_unless_present("predict"))
        .arg(list("tolerance", "TOL", "Each question's tolerance, 2% or an amount in its unit (one for all, or one per --ask) [default: 2%]"))
        .arg(list("hint", "TEXT", "Each question's hint, in --ask order (optional)"))
        .arg(list("hide", "KEYS", "Parameters hidden from the student, e.g. ms,ks (cs: both damper coefficients)"))
        .arg(list("show", "PANELS", "The panels shown [default: all, but the equations while a value is hidden]"))
        .arg(
            Arg::new("tries")
                .long("tries")
                .value_name("N")
                .help(format!("Wrong answers before the answer is shown, 0 to 20; 0: only on \"Reveal\" [default: {DEFAULT_TRIES}]"))
                .value_parser(value_parser!(u32).range(0..=20))
                .help_heading("Exercise"),
        )
        .arg(switch("no-reveal", "Never show the answers (homework marked from the CSV)").help_heading("Exercise"))
        .arg(Arg::new("predict").long("predict").value_name("QUANTITY").help("Predict, then reveal: the quantity whose change the student predicts").requires("change").help_heading("Exercise"))
        .arg(Arg::new("change").long("change").value_name("CHANGE").help("The change applied once the prediction is committed: cr*2, cs*0.5, ms:300").requires("predict").help_heading("Exercise"))
        .arg(Arg::new("title").long("title").value_name("TEXT").help("The exercise's heading").help_heading("Exercise"))
        .arg(Arg::new("url").long("url").visible_alias("base-url").value_name("URL").help("The page's address, put before the query (e.g. https://example.org/qcar/); the question banks need it absolute").help_heading("Exercise"))
        .arg(
            Arg::new("variants")
                .long("variants")
                .value_name("N")
                .help("One link per student, 1 to 500, printed as CSV with each one's answers")
                .value_parser(value_parser!(u64).range(1..=500))
                .help_heading("Variants"),
        )
        .arg(
            Arg::new("seed")
                .long("seed")
                .value_name("S")
                .help("Seed of the variants' draws (the same seed, the same set) [default: 1]")
                .value_parser(value_parser!(u64))
                .requires("variants")
                .help_heading("Variants"),
        )
        .arg(list("vary", "KEY=LO..HI", "A parameter drawn per student, e.g. ms=200..320,ks=15000..25000").requires("variants").help_heading("Variants"))
        .arg(switch("json", "Print JSON: {query, answers} (with --variants: one per student)"))
        .arg(Arg::new("moodle-xml").long("moodle-xml").value_name("FILE").help("Write the variants as a Moodle XML question bank (one category, one question per variant; needs --url)").help_heading("LMS"))
        .arg(Arg::new("qti").long("qti").value_name("FILE.zip").help("Write the variants as a QTI 1.2 zip Canvas imports as question banks (needs --url)").help_heading("LMS"))
        .arg(Arg::new("scorm").long("scorm").value_name("FILE.zip").help("Write a SCORM 1.2 package: the exercise as one SCO on the built site (needs --site; reports the score to the LMS)").requires("site").conflicts_with("variants").help_heading("LMS"))
        .arg(Arg::new("site").long("site").value_name("DIST").help("The built site for --scorm (trunk build --release's dist/)").requires("scorm").help_heading("LMS"))
        .after_help(format!(
            "Quantities: {}.\nParameters (--hide, --vary, --change): {}.\nPanels: {}.\nHidden values travel in the link base64url-encoded: out of sight, not secret.",
            keys.join(", "),
            E::S::param_keys(),
            E::S::panels().join(", ")
        ))
}

fn items<'a>(m: &'a ArgMatches, name: &str) -> Vec<&'a str> {
    m.get_many::<String>(name)
        .map(|v| v.flat_map(|s| s.split(',')).map(str::trim).filter(|s| !s.is_empty()).collect())
        .unwrap_or_default()
}

/// Reads and runs `E`'s exercise from clap's matches.
fn run_matches<E: ExerciseCli>(m: &ArgMatches) -> Result<String, Failure> {
    run(&from_matches::<E>(m)?)
}

/// The typed command from clap's matches; the exercise is checked by the page's own reader.
pub fn from_matches<E: ExerciseCli>(m: &ArgMatches) -> Result<ExerciseCommand<E::S>, UsageError> {
    let case = E::case(m)?;
    let asks = items(m, "ask");
    let tolerances = items(m, "tolerance");
    let hints: Vec<&str> = m.get_many::<String>("hint").map(|v| v.map(String::as_str).collect()).unwrap_or_default();
    if tolerances.len() > 1 && tolerances.len() != asks.len() {
        return Err(UsageError(format!(
            "--tolerance: one for all questions, or one per --ask ({} asked, {} given)",
            asks.len(),
            tolerances.len()
        )));
    }
    if hints.len() > asks.len() {
        return Err(UsageError(format!("--hint: at most one per --ask ({} asked, {} given)", asks.len(), hints.len())));
    }
    if asks.len() > qcar_sim::exercise::MAX_QUESTIONS {
        return Err(UsageError(format!("--ask: at most {} questions", qcar_sim::exercise::MAX_QUESTIONS)));
    }
    // The link's own pairs, read by the reader the page uses: one set of rules and messages.
    let mut pairs: Vec<(String, String)> = Vec::new();
    for (i, key) in asks.iter().enumerate() {
        let n = i + 1;
        pairs.push((format!("q{n}"), (*key).into()));
        if let Some(t) = tolerances.get(i).or(tolerances.first()) {
            pairs.push((format!("tol{n}"), (*t).into()));
        }
        if let Some(h) = hints.get(i) {
            pairs.push((format!("hint{n}"), (*h).into()));
        }
    }
    for name in ["hide", "show"] {
        if m.get_many::<String>(name).is_some() {
            pairs.push((name.into(), items(m, name).join(",")));
        }
    }
    if let Some(t) = value::<u32>(m, "tries") {
        pairs.push(("tries".into(), t.to_string()));
    }
    if flag(m, "no-reveal") {
        pairs.push(("reveal".into(), "0".into()));
    }
    if let Some(t) = text(m, "title") {
        pairs.push(("title".into(), t.into()));
    }
    if let (Some(q), Some(c)) = (text(m, "predict"), text(m, "change")) {
        pairs.push(("predict".into(), q.into()));
        pairs.push(("change".into(), c.into()));
    }
    let exercise = Exercise::<E::S>::from_pairs(&pairs)
        .map_err(|e| UsageError(flag_named(&e)))?
        .ok_or_else(|| UsageError("--ask: at least one question".into()))?;
    let variants = value::<u64>(m, "variants").map(|n| {
        let vary = items(m, "vary").into_iter().map(Vary::parse::<E::S>).collect::<Result<Vec<_>, _>>();
        vary.map(|v| (n as usize, value::<u64>(m, "seed").unwrap_or(1), v))
    });
    let variants = variants.transpose().map_err(UsageError)?;
    let path = |name: &str| text(m, name).map(std::path::PathBuf::from);
    let lms = LmsOutputs { moodle_xml: path("moodle-xml"), qti: path("qti"), scorm: path("scorm").zip(path("site")) };
    let url = text(m, "url").map(str::to_string);
    if lms.moodle_xml.is_some() || lms.qti.is_some() {
        let flag = if lms.moodle_xml.is_some() { "--moodle-xml" } else { "--qti" };
        let url = url.as_deref().ok_or_else(|| {
            UsageError(format!(
                "{flag}: needs --url (--base-url), the page's absolute address: an LMS question links to it"
            ))
        })?;
        check_base_url(url).map_err(|e| UsageError(format!("--url {e}")))?;
    }
    Ok(ExerciseCommand { exercise, case, url, variants, json: flag(m, "json"), lms })
}

/// The reader's message with the link's key it starts with (`q2`, `tol1`, `hide`, …) named
/// as the flag that gave it (`--ask`, `--tolerance`, `--hide`, …).
fn flag_named(msg: &str) -> String {
    let end = msg.find([' ', ':']).unwrap_or(msg.len());
    let flag = match msg[..end].trim_end_matches(|c: char| c.is_ascii_digit()) {
        "q" => "--ask",
        "tol" => "--tolerance",
        "hint" => "--hint",
        "reveal" => "--no-reveal",
        key @ ("hide" | "show" | "tries" | "title" | "predict" | "change") => return format!("--{key}{}", &msg[end..]),
        _ => return msg.to_string(),
    };
    format!("{flag}{}", &msg[end..])
}

/// A link's query (with `?`), or the whole link when the page's address is given.
fn link(url: Option<&str>, pairs: &[(String, String)]) -> String {
    let query = form_urlencoded::Serializer::new(String::new()).extend_pairs(pairs).finish();
    format!("{}?{query}", url.unwrap_or(""))
}

/// What `qcar exercise` prints and the LMS files it writes; an answer the model cannot give is
/// an error naming it.
pub fn run<S: Subject>(cmd: &ExerciseCommand<S>) -> Result<String, Failure> {
    let mut out = printed(cmd)?;
    let lms = &cmd.lms;
    if !lms.any() {
        return Ok(out);
    }
    let mut wrote = String::new();
    if lms.moodle_xml.is_some() || lms.qti.is_some() {
        let bank = bank(cmd)?;
        if let Some(p) = &lms.moodle_xml {
            wrote += &write_moodle(p, &bank)?;
        }
        if let Some(p) = &lms.qti {
            wrote += &write_qti(p, &bank)?;
        }
    }
    if let Some((p, site)) = &lms.scorm {
        let query = link(None, &cmd.exercise.to_pairs(&cmd.case));
        wrote += &write_scorm(p, site, &title(&cmd.exercise), &query)?;
    }
    // --json's output stays the JSON alone.
    if !cmd.json {
        out += &wrote;
    }
    Ok(out)
}

/// The exercise's title, or what a bank is called without one.
fn title<S: Subject>(ex: &Exercise<S>) -> String {
    ex.title.clone().unwrap_or_else(|| "Quarter-Car Lab exercise".into())
}

/// The answers on `case`, in question order.
fn answers_of<S: Subject>(ex: &Exercise<S>, case: &S::Case) -> Result<Vec<f64>, UsageError> {
    ex.answers(case, &SolverSettings::default())
        .into_iter()
        .zip(&ex.questions)
        .map(|(a, q)| a.map_err(|e| UsageError(format!("--ask {}: {e}", q.quantity.key()))))
        .collect()
}

/// The bank of the command's variants (the car as given alone without --variants).
fn bank<S: Subject>(cmd: &ExerciseCommand<S>) -> Result<Bank, UsageError> {
    let ex = &cmd.exercise;
    let cases = match &cmd.variants {
        Some((n, seed, vary)) => variants::<S>(&cmd.case, vary, *n, *seed).map_err(UsageError)?,
        None => vec![cmd.case.clone()],
    };
    let mut out = Vec::with_capacity(cases.len());
    for (i, case) in cases.iter().enumerate() {
        out.push(ex.variant(i + 1, link(cmd.url.as_deref(), &ex.to_pairs(case)), &answers_of(ex, case)?));
    }
    Ok(Bank { title: title(ex), variants: out })
}

/// What `qcar exercise` prints: the link and its answers, or the variants as CSV (JSON).
fn printed<S: Subject>(cmd: &ExerciseCommand<S>) -> Result<String, UsageError> {
    let settings = SolverSettings::default();
    let ex = &cmd.exercise;
    let answers = |case: &S::Case| answers_of(ex, case);
    let warnings: Vec<String> = ex
        .answers_on_screen(&cmd.case)
        .into_iter()
        .map(|o| {
            let key = o.quantity.key();
            match o.panel {
                "params" => format!("{} (hide it with --hide {key})", o.text(key)),
                _ => format!("{} (leave it out with --show)", o.text(key)),
            }
        })
        .collect();
    let Some((n, seed, vary)) = &cmd.variants else {
        let values = answers(&cmd.case)?;
        let query = link(cmd.url.as_deref(), &ex.to_pairs(&cmd.case));
        let prediction = ex
            .predict
            .map(|p| p.outcome(&cmd.case, &settings).map(|o| (p, o)).map_err(|e| UsageError(format!("--predict: {e}"))))
            .transpose()?;
        if cmd.json {
            let answers: serde_json::Map<String, serde_json::Value> =
                ex.questions.iter().zip(&values).map(|(q, v)| (q.quantity.key().to_string(), json!(v))).collect();
            let mut out = json!({ "query": query, "answers": answers, "warnings": warnings });
            if let Some((p, o)) = prediction {
                out["prediction"] = json!({ "quantity": p.quantity.key(), "change": p.change.text(), "before": o.before, "after": o.after, "relative_change": o.relative() });
            }
            return Ok(format!("{out:#}\n"));
        }
        let mut out = format!("{query}\n\n");
        for (i, (q, v)) in ex.questions.iter().zip(&values).enumerate() {
            let unit = if q.quantity.unit().is_empty() { String::new() } else { format!(" {}", q.quantity.unit()) };
            out += &format!("q{} {}: {v}{unit} (tolerance {})\n", i + 1, q.quantity.key(), tolerance_text(q));
        }
        if let Some((p, o)) = prediction {
            out += &format!(
                "predict {} when {}: {} → {} {} ({:+.1} %)\n",
                p.quantity.key(),
                p.change.text(),
                o.before,
                o.after,
                p.quantity.unit(),
                o.relative() * 100.0
            );
        }
        for w in &warnings {
            out += &format!("note: {w}\n");
        }
        return Ok(out);
    };
    let cases = variants::<S>(&cmd.case, vary, *n, *seed).map_err(UsageError)?;
    let mut rows = Vec::with_capacity(cases.len());
    for case in &cases {
        rows.push((link(cmd.url.as_deref(), &ex.to_pairs(case)), answers(case)?));
    }
    if cmd.json {
        let list: Vec<serde_json::Value> = rows
            .iter()
            .map(|(q, values)| {
                let answers: serde_json::Map<String, serde_json::Value> =
                    ex.questions.iter().zip(values).map(|(q, v)| (q.quantity.key().to_string(), json!(v))).collect();
                json!({ "query": q, "answers": answers })
            })
            .collect();
        return Ok(format!("{:#}\n", json!(list)));
    }
    let mut out = String::from("student,link");
    for q in &ex.questions {
        let unit = q.quantity.unit();
        out +=
            &if unit.is_empty() { format!(",{}", q.quantity.key()) } else { format!(",{} ({unit})", q.quantity.key()) };
    }
    out.push('\n');
    for (i, (query, values)) in rows.iter().enumerate() {
        out += &format!("{},{query}", i + 1);
        for v in values {
            out += &format!(",{v}");
        }
        out.push('\n');
    }
    Ok(out)
}

fn tolerance_text<S: Subject>(q: &Question<S>) -> String {
    match q.tolerance {
        Tolerance::Relative(_) => q.tolerance.text(),
        Tolerance::Absolute(a) => format!("±{a} {}", q.quantity.unit()),
    }
}
