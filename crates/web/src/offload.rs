//! Work the page hands to its Web Worker (the `qcar-worker` binary) besides the random-road
//! runs: drawing the SVG downloads and reading profile files. Both keep code out of the page's
//! wasm (plotters' SVG backend with a second copy of every drawing routine, the CSV and ERD
//! readers: some 20 KB of gzip) and big work off the main thread (a 60 MB profile is read and
//! parsed in the worker, streaming line by line; the page receives the samples only).
//!
//! ```text
//! page → worker   "svg\n<id>\n<width>\n<height>\n<caption>\n<figure JSON>"
//!                 ["profile", id, unit key, File]
//! worker → page   "svg\n<id>\n<svg text>"   or   "svg-error\n<id>\n<message>"
//!                 ["profile", id, [names…], start_m, interval_m, Float64Array of every
//!                  channel's samples one after the other]   or   "profile-error\n<id>\n<message>"
//! ```

use std::cell::RefCell;
use std::rc::Rc;

use js_sys::{Array, Float64Array};
use qcar_plot::{Figure, Series};
use qcar_sim::profile::{Channel, LengthUnit, Profile};
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};

use crate::worker::WORKER_URL;

/// Size of the SVG files, px.
pub const SVG_SIZE: (u32, u32) = (900, 520);

/// What a finished request does with its answer.
enum Pending {
    /// Offer the SVG text as this file.
    Svg(String),
    /// Hand the profile (or why it could not be read) on.
    Profile(Rc<dyn Fn(Result<Profile, String>)>),
}

/// The SVG request text for `figure` with id `id`. Points that are not finite are dropped (the
/// charts skip them anyway; JSON has no NaN).
pub fn svg_request(id: u32, figure: &Figure, (w, h): (u32, u32), caption: &str) -> Result<String, String> {
    let figure = match figure {
        Figure::Xy(chart) => {
            let mut c = chart.clone();
            for s in &mut c.series {
                s.points.retain(|(x, y)| x.is_finite() && y.is_finite());
            }
            c.series.retain(|s: &Series| !s.points.is_empty());
            Figure::Xy(c)
        }
        other => other.clone(),
    };
    let json = serde_json::to_string(&figure).map_err(|e| format!("the figure cannot be sent: {e}"))?;
    let caption = caption.replace('\n', " ");
    Ok(format!("svg\n{id}\n{w}\n{h}\n{caption}\n{json}"))
}

/// The worker's answer to an SVG request text, `None` if the text is none.
pub fn svg_answer(text: &str) -> Option<String> {
    let rest = text.strip_prefix("svg\n")?;
    let mut parts = rest.splitn(5, '\n');
    let id = parts.next()?;
    let size = (parts.next()?.parse::<u32>().ok()?, parts.next()?.parse::<u32>().ok()?);
    let caption = parts.next()?;
    let reply = serde_json::from_str::<Figure>(parts.next()?)
        .map_err(|e| format!("the figure did not arrive whole: {e}"))
        .and_then(|figure| crate::export::figure_svg(&figure, size, caption));
    Some(match reply {
        Ok(svg) => format!("svg\n{id}\n{svg}"),
        Err(e) => format!("svg-error\n{id}\n{e}"),
    })
}

/// The worker's answer to a profile request (`["profile", id, unit, File]`), `None` if the
/// message is none. Runs in the worker: the file is read synchronously there.
pub fn profile_answer(data: &JsValue) -> Option<JsValue> {
    let msg = data.dyn_ref::<Array>()?;
    if msg.get(0).as_string()? != "profile" {
        return None;
    }
    let id = msg.get(1).as_f64()?;
    let unit = msg.get(2).as_string().and_then(|u| LengthUnit::from_key(&u));
    let file: web_sys::File = msg.get(3).dyn_into().ok()?;
    let name = file.name();
    let text = web_sys::FileReaderSync::new()
        .and_then(|r| r.read_as_text(&file))
        .map_err(|_| format!("{name}: cannot be read as text"));
    let options = qcar_sim::profile::parse::ReadOptions { elevation_unit: unit, distance_unit: None };
    let parsed = text.and_then(|t| {
        qcar_sim::profile::parse::read_profile(t.as_bytes(), &options).map_err(|e| format!("{name}: {e}"))
    });
    Some(match parsed {
        Ok(p) => {
            let names = Array::new();
            let mut values = Vec::with_capacity(p.n_samples() * p.channels.len());
            for c in &p.channels {
                names.push(&JsValue::from_str(&c.name));
                values.extend_from_slice(&c.elevation_m);
            }
            let out = Array::new();
            for v in [
                JsValue::from_str("profile"),
                JsValue::from_f64(id),
                names.into(),
                JsValue::from_f64(p.start_m),
                JsValue::from_f64(p.interval_m),
                Float64Array::from(values.as_slice()).into(),
            ] {
                out.push(&v);
            }
            out.into()
        }
        Err(e) => JsValue::from_str(&format!("profile-error\n{id}\n{e}")),
    })
}

/// A profile from the worker's answer array.
fn profile_of(msg: &Array) -> Result<Profile, String> {
    let names: Vec<String> =
        msg.get(2).dyn_into::<Array>().map_err(|_| "no channel names")?.iter().filter_map(|v| v.as_string()).collect();
    let (start, dx) = (msg.get(3).as_f64().unwrap_or(0.0), msg.get(4).as_f64().unwrap_or(0.0));
    let values = msg.get(5).dyn_into::<Float64Array>().map_err(|_| "no samples")?.to_vec();
    let n = values.len() / names.len().max(1);
    let channels = names
        .into_iter()
        .enumerate()
        .map(|(k, name)| Channel { name, elevation_m: values[k * n..(k + 1) * n].to_vec() })
        .collect();
    Profile::new(start, dx, channels).map_err(|e| e.to_string())
}

/// The worker and the requests under way.
struct Helper {
    worker: web_sys::Worker,
    ready: Rc<RefCell<bool>>,
    /// Messages waiting for the worker's wasm to start.
    queue: Rc<RefCell<Vec<JsValue>>>,
    pending: Rc<RefCell<Vec<(u32, Pending)>>>,
    next_id: u32,
    _onmessage: Closure<dyn FnMut(web_sys::MessageEvent)>,
}

thread_local! {
    static HELPER: RefCell<Option<Helper>> = const { RefCell::new(None) };
}

fn finish(pending: &RefCell<Vec<(u32, Pending)>>, id: u32) -> Option<Pending> {
    let mut p = pending.borrow_mut();
    let at = p.iter().position(|(i, _)| *i == id)?;
    Some(p.remove(at).1)
}

fn on_answer(data: JsValue, pending: &RefCell<Vec<(u32, Pending)>>) {
    if let Some(msg) = data.dyn_ref::<Array>() {
        let id = msg.get(1).as_f64().unwrap_or(-1.0) as u32;
        if let Some(Pending::Profile(done)) = finish(pending, id) {
            done(profile_of(msg));
        }
        return;
    }
    let Some(text) = data.as_string() else { return };
    let Some((kind, rest)) = text.split_once('\n') else { return };
    let Some((id, body)) = rest.split_once('\n') else { return };
    let Ok(id) = id.parse::<u32>() else { return };
    match (kind, finish(pending, id)) {
        ("svg", Some(Pending::Svg(name))) => {
            crate::export::report(crate::export::download_text(&name, "image/svg+xml", body));
        }
        ("svg-error", Some(Pending::Svg(_))) => crate::export::report(Err(body.to_string())),
        ("profile-error", Some(Pending::Profile(done))) => done(Err(body.to_string())),
        _ => {}
    }
}

fn start() -> Result<Helper, String> {
    let worker = web_sys::Worker::new(WORKER_URL)
        .map_err(|_| "this is done by the page's worker (qcar-worker), which cannot start here".to_string())?;
    let ready = Rc::new(RefCell::new(false));
    let queue: Rc<RefCell<Vec<JsValue>>> = Rc::new(RefCell::new(Vec::new()));
    let pending: Rc<RefCell<Vec<(u32, Pending)>>> = Rc::new(RefCell::new(Vec::new()));
    let (r, q, p, w) = (ready.clone(), queue.clone(), pending.clone(), worker.clone());
    let onmessage = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |e: web_sys::MessageEvent| {
        let data = e.data();
        if data.is_instance_of::<Float64Array>() {
            // The worker's "ready" (or a random-road reply, not ours): send what waited.
            *r.borrow_mut() = true;
            for m in q.borrow_mut().drain(..) {
                w.post_message(&m).ok();
            }
            return;
        }
        on_answer(data, &p);
    });
    worker.set_onmessage(Some(onmessage.as_ref().unchecked_ref()));
    Ok(Helper { worker, ready, queue, pending, next_id: 0, _onmessage: onmessage })
}

/// Sends `message` (built for its id) to the worker, to be answered as `pending` says.
fn send(message: impl FnOnce(u32) -> Result<JsValue, String>, pending: Pending) -> Result<(), String> {
    HELPER.with(|cell| {
        let mut slot = cell.borrow_mut();
        if slot.is_none() {
            *slot = Some(start()?);
        }
        let Some(h) = slot.as_mut() else { return Err("no worker".to_string()) };
        h.next_id = h.next_id.wrapping_add(1);
        let id = h.next_id;
        let m = message(id)?;
        h.pending.borrow_mut().push((id, pending));
        if *h.ready.borrow() {
            h.worker.post_message(&m).map_err(|_| "the worker did not take the request".to_string())?;
        } else {
            h.queue.borrow_mut().push(m);
        }
        Ok(())
    })
}

/// Offers `figure` as an SVG file named `file_name`, drawn by the worker.
pub fn download_svg(figure: &Figure, caption: &str, file_name: &str) -> Result<(), String> {
    send(|id| svg_request(id, figure, SVG_SIZE, caption).map(JsValue::from), Pending::Svg(file_name.to_string()))
}

/// Reads and parses `file` in the worker (elevations in `unit` where the file states none);
/// `done` hears the profile or why it could not be read.
pub fn read_profile(file: web_sys::File, unit: LengthUnit, done: impl Fn(Result<Profile, String>) + 'static) {
    let done: Rc<dyn Fn(Result<Profile, String>)> = Rc::new(done);
    let message = |id: u32| -> Result<JsValue, String> {
        let m = Array::new();
        for v in [JsValue::from_str("profile"), JsValue::from(id), JsValue::from_str(unit.key()), file.into()] {
            m.push(&v);
        }
        Ok(m.into())
    };
    if let Err(e) = send(message, Pending::Profile(done.clone())) {
        done(Err(format!("Profile files are read by the page's worker: {e}")));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use qcar_plot::{Axis, Chart};

    #[test]
    fn a_figure_travels_and_comes_back_as_svg() {
        let chart = Chart {
            title: "T".into(),
            x: Axis { label: "Distance (m)".into(), log: false, range: None },
            y: Axis { label: "IRI (m/km)".into(), log: false, range: None },
            series: vec![Series {
                label: "a".into(),
                points: vec![(0.0, 1.0), (f64::NAN, 2.0), (2.0, 3.0)],
                color: 0,
                dashed: false,
            }],
            markers: Vec::new(),
            bands: Vec::new(),
            dots: Vec::new(),
        };
        let caption = "Ms 240 kg · Mu 36 kg · Ks 16 000 N/m · Kt 160 000 N/m · Ct 0 N·s/m · Quarter-Car Lab";
        let text = svg_request(4, &Figure::Xy(chart), (400, 300), caption).expect("serialises");
        let reply = svg_answer(&text).expect("an SVG request");
        assert!(reply.starts_with("svg\n4\n<svg"), "{}", &reply[..40.min(reply.len())]);
        assert!(reply.contains("Distance (m)"));
        // The caption, wrapped to 400 px, under the 300 px figure: the file is taller.
        assert!(reply.contains("Ms 240 kg") && reply.contains("Quarter-Car Lab"), "caption missing");
        let lines = qcar_plot::caption::wrap(caption, 400.0).len();
        assert!(lines >= 2);
        let full_h = 300 + qcar_plot::caption::height_px(lines).round() as u32;
        assert!(reply.contains(&format!("height=\"{full_h}\"")), "{}", &reply[..200.min(reply.len())]);
        assert_eq!(svg_answer("{\"id\":1}"), None);
        assert!(svg_answer("svg\n5\n400\n300\ncap\n{broken").expect("answered").starts_with("svg-error\n5\n"));
    }
}
