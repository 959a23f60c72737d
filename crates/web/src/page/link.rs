//! Every page's link: the page's state as a URL query and back.
//!
//! The shared keys are read and written here, once, for every page: `model` (the page's, first;
//! none for the quarter car, so that its older links keep working), the model's own keys
//! ([`Page::write_link`]: every value it shows, under the CLI's flag names), `b.` + a model key
//! (the pinned baseline, every value of it), `fold` (the folded panels' keys, page order),
//! `embed` (one panel shown alone) and `controls` (the controls beside it). Numbers are written
//! with Rust's shortest round-trip formatting, so state → link → state is the identity.
//!
//! **What a link writes**, on every page: every value the page shows, defaults included. A
//! link handed out in course notes must open the same car after a release changes a default;
//! only a value that is off (a two-stage damper not fitted) is left out, and it reads as off.
//!
//! Decoding never fails: an unknown key is ignored; a bad value keeps that key's default and
//! adds one notice, always in the same words: `URL parameter KEY=VALUE: why; allowed …`
//! ([`number`], [`choice`], [`flag`], [`refused`]); a repeated key keeps its first value; a
//! link longer than [`MAX_QUERY_LEN`] is cut. Pure Rust, no DOM: tested natively.

use qcar_sim::ParamSpec;
use qcar_sim::params::shortened;

use super::{Page, PageState, PanelKind};

/// Longest query read; a longer one is cut (and noticed).
pub const MAX_QUERY_LEN: usize = 4096;

/// A link's key–value pairs, in order.
pub type Pairs = Vec<(String, String)>;

/// A number in a link: Rust's shortest round-trip formatting.
pub fn exact(x: f64) -> String {
    format!("{x}")
}

/// Appends `key=value`.
pub fn put(out: &mut Pairs, key: &str, value: impl Into<String>) {
    out.push((key.to_string(), value.into()));
}

/// One panel shown alone (`embed=`) and, if listed (`controls=`, the controls' keys), only
/// those controls beside it.
pub struct Embed<P: Page> {
    /// The panel.
    pub panel: P::Panel,
    /// The controls shown (`None`: every one).
    pub controls: Option<Vec<String>>,
}

impl<P: Page> Clone for Embed<P> {
    fn clone(&self) -> Self {
        Self { panel: self.panel, controls: self.controls.clone() }
    }
}

impl<P: Page> PartialEq for Embed<P> {
    fn eq(&self, o: &Self) -> bool {
        self.panel == o.panel && self.controls == o.controls
    }
}

impl<P: Page> std::fmt::Debug for Embed<P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Embed").field("panel", &self.panel).field("controls", &self.controls).finish()
    }
}

/// The link's pairs of a page (`embed`: one panel shown alone).
pub fn pairs<P: Page>(page: &PageState<P>, embed: Option<&Embed<P>>) -> Pairs {
    let mut out = Pairs::new();
    if let Some(m) = P::MODEL {
        put(&mut out, "model", m);
    }
    P::write_link(&page.model, &mut out);
    if let Some(b) = &page.baseline {
        let mut base = Pairs::new();
        P::write_pinned(b, &mut base);
        out.extend(base.into_iter().map(|(k, v)| (format!("b.{k}"), v)));
    }
    if let Some(f) = page.folds.link_value(&P::Panel::keys()) {
        put(&mut out, "fold", f);
    }
    if let Some(e) = embed {
        put(&mut out, "embed", e.panel.key());
        if let Some(c) = &e.controls {
            put(&mut out, "controls", c.join(","));
        }
    }
    out
}

/// Pairs as a query (without `?`), form-urlencoded.
pub fn query(pairs: &Pairs) -> String {
    form_urlencoded::Serializer::new(String::new()).extend_pairs(pairs).finish()
}

/// The query of a page (without `?`).
pub fn encode<P: Page>(page: &PageState<P>, embed: Option<&Embed<P>>) -> String {
    query(&pairs(page, embed))
}

/// A query's key–value pairs, any page's: at most [`MAX_QUERY_LEN`] characters read, a
/// repeated key's first value kept; a notice for each of those.
pub fn query_pairs(query: &str) -> (Pairs, Vec<String>) {
    let mut notices = Vec::new();
    let mut query = query.strip_prefix('?').unwrap_or(query);
    if query.len() > MAX_QUERY_LEN {
        notices.push(format!("The link is {} characters long; only the first {MAX_QUERY_LEN} were read.", query.len()));
        let mut cut = MAX_QUERY_LEN;
        while !query.is_char_boundary(cut) {
            cut -= 1;
        }
        query = &query[..cut];
    }
    let mut pairs = Pairs::new();
    for (key, value) in form_urlencoded::parse(query.as_bytes()) {
        if pairs.iter().any(|(k, _)| *k == key) {
            notices.push(format!("URL parameter {} is given more than once; using the first", shortened(&key)));
            continue;
        }
        pairs.push((key.into_owned(), value.into_owned()));
    }
    (pairs, notices)
}

/// A data set of `P`'s page for its worker to make (`crate::models::data`): `what`, of the state
/// `state` as its link writes it.
pub fn data_request<P: Page>(state: &P::State, what: &str) -> crate::worker::protocol::Export {
    let mut pairs = Pairs::new();
    P::write_link(state, &mut pairs);
    crate::worker::protocol::Export::Data {
        model: P::MODEL.unwrap_or("quarter-car").to_string(),
        what: what.to_string(),
        query: query(&pairs),
    }
}

/// The page a query asks for, the panel it embeds, and a notice per bad value. Never fails.
pub fn decode<P: Page>(query: &str) -> (PageState<P>, Option<Embed<P>>, Vec<String>) {
    let (all, mut notices) = query_pairs(query);
    let (mut own, mut base) = (Pairs::new(), Pairs::new());
    let (mut panel, mut controls, mut folds) = (None, None, Default::default());
    for (k, v) in all {
        if let Some(b) = k.strip_prefix("b.") {
            base.push((b.to_string(), v));
            continue;
        }
        match k.as_str() {
            "model" => {}
            "fold" => {
                let (f, notice) = crate::fold::Folds::parse(&v, &P::Panel::keys());
                folds = f;
                notices.extend(notice);
            }
            "embed" => match P::Panel::from_key(&v) {
                Some(p) => panel = Some(p),
                None => notices.push(format!(
                    "URL parameter embed={}: allowed {}; showing the full page",
                    shortened(&v),
                    P::Panel::keys().join(", ")
                )),
            },
            "controls" => controls = Some(crate::publish::parse_controls(&v)),
            _ => own.push((k, v)),
        }
    }
    let model = P::read_link(&own, &mut notices);
    let mut base_notices = Vec::new();
    let baseline = P::read_pinned(&base, &mut base_notices);
    // A baseline's notice names its key as the link has it.
    notices.extend(base_notices.into_iter().map(|n| n.replacen("URL parameter ", "URL parameter b.", 1)));
    let embed = panel.map(|panel| Embed { panel, controls });
    (PageState { model, baseline, notice: None, folds }, embed, notices)
}

/// Why a number from a link was refused, in a few words.
fn why(e: &qcar_sim::ParamError) -> String {
    match e {
        qcar_sim::ParamError::NotANumber { .. } => "not a number".into(),
        qcar_sim::ParamError::NotFinite { .. } => "not a finite number".into(),
        qcar_sim::ParamError::OutOfRange { .. } => "out of range".into(),
        qcar_sim::ParamError::Invalid { reason, .. } => reason.clone(),
    }
}

/// A number of a link under `spec`'s row, or the notice: "URL parameter ms=abc: not a number;
/// using the default 240 kg, allowed 20 to 2000 kg".
pub fn number(spec: &ParamSpec, value: &str) -> Result<f64, String> {
    number_as(spec.key, spec, value)
}

/// [`number`] for a key other than its row's (the control page's `cs`, its one damper
/// coefficient read by Cc's row).
pub fn number_as(key: &str, spec: &ParamSpec, value: &str) -> Result<f64, String> {
    spec.parse(value).map_err(|e| {
        format!(
            "URL parameter {key}={}: {}; using the default {} {}, allowed {} to {} {}",
            shortened(value),
            why(&e),
            spec.default,
            spec.unit,
            spec.min,
            spec.max,
            spec.unit
        )
    })
}

/// The notice of a value its row allows but the model refuses (`msg` says why: the seat off
/// the body, an upside-down range).
pub fn refused(key: &str, value: &str, msg: &str) -> String {
    format!("URL parameter {key}={}: {msg}", shortened(value))
}

/// A choice among named options (`keys`), or the notice naming every option.
pub fn choice<T>(key: &str, value: &str, keys: &[&str], from_key: impl Fn(&str) -> Option<T>) -> Result<T, String> {
    from_key(value).ok_or_else(|| format!("URL parameter {key}={}: allowed {}", shortened(value), keys.join(", ")))
}

/// A switch: `1`/`true` or `0`/`false`.
pub fn flag(key: &str, value: &str) -> Result<bool, String> {
    match value {
        "1" | "true" => Ok(true),
        "0" | "false" => Ok(false),
        _ => Err(format!("URL parameter {key}={}: expected 0 or 1; using the default", shortened(value))),
    }
}

/// An ISO 8608 road class (`class=`).
pub fn road_class(value: &str) -> Result<qcar_sim::iso8608::RoadClass, String> {
    qcar_sim::iso8608::RoadClass::from_key(value)
        .ok_or_else(|| format!("URL parameter class={}: allowed A to H (ISO 8608); using C", shortened(value)))
}

/// Reads a model's pairs with `read`, the key's notice for each refusal (the model's own
/// message where its row passed the value but the model did not).
pub fn read_each(pairs: &[(String, String)], notices: &mut Vec<String>, mut read: impl FnMut(&str, &str) -> Read) {
    for (k, v) in pairs {
        match read(k, v) {
            Read::Done | Read::Unknown => {}
            Read::Bad(msg) => notices.push(msg),
            Read::Refused(msg) => notices.push(refused(k, v, &msg)),
        }
    }
}

/// What reading one pair did.
#[derive(Debug)]
pub enum Read {
    /// Taken.
    Done,
    /// Not a key of the model's: ignored.
    Unknown,
    /// Refused, with its notice already in the link's words ([`number`], [`choice`], …).
    Bad(String),
    /// The row passed it, the model refused it (its own message).
    Refused(String),
}

impl From<Result<(), String>> for Read {
    fn from(r: Result<(), String>) -> Self {
        match r {
            Ok(()) => Read::Done,
            Err(m) => Read::Refused(m),
        }
    }
}
