//! The workers' side of the protocol: the page's worker (the `qcar-worker` binary's `main`:
//! every [`super::protocol::Job`], run by [`super::jobs`]) and each model's runs worker
//! ([`runs`]); each decodes a request, runs it and posts the replies. Nothing on the page
//! imports this.

use js_sys::{Array, Uint8Array};
use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;

use super::jobs;
use super::protocol::{Reply, ReplyBody, Request, RunJob, decode, encode};

/// Fractions of a long job between two progress replies.
const PROGRESS_STEP: f64 = 0.02;

fn post(scope: &web_sys::DedicatedWorkerGlobalScope, reply: &Reply<Vec<u8>>) {
    match encode(reply) {
        Ok(bytes) => {
            scope.post_message(&Uint8Array::from(bytes.as_slice())).ok();
        }
        Err(e) => web_sys::console::error_1(&e.into()),
    }
}

/// The text of the `File` that came with a request, read synchronously (a worker may).
fn file_text(file: Option<web_sys::File>) -> Result<(String, String), String> {
    let file = file.ok_or("no file came with the request")?;
    let name = file.name();
    let text = web_sys::FileReaderSync::new()
        .and_then(|r| r.read_as_text(&file))
        .map_err(|_| format!("{name}: cannot be read as text"))?;
    Ok((name, text))
}

/// What serves a request: the job, the file that came beside it, a progress callback; the
/// answer's postcard bytes (both workers answer in bytes: the page's client is one for both,
/// and each submitter decodes its own type).
type Handler<J> = dyn Fn(J, Option<web_sys::File>, &mut dyn FnMut(f64)) -> Result<Vec<u8>, String>;

/// Decodes one request, runs it by `handle` (with the file that came beside it, and a
/// progress callback posting every [`PROGRESS_STEP`]) and posts the reply.
fn serve<J: serde::de::DeserializeOwned>(
    scope: &web_sys::DedicatedWorkerGlobalScope,
    data: &wasm_bindgen::JsValue,
    handle: &Handler<J>,
) {
    let Some(msg) = data.dyn_ref::<Array>() else { return };
    let bytes = Uint8Array::new(&msg.get(0)).to_vec();
    let request = match decode::<Request<J>>(&bytes) {
        Ok(r) => r,
        Err(e) => {
            // A page of another build (a stale cache): say so rather than guess.
            post(scope, &Reply { id: 0, body: ReplyBody::Done(Err(e)) });
            return;
        }
    };
    let file = msg.get(1).dyn_into::<web_sys::File>().ok();
    let id = request.id;
    let mut last = -1.0;
    let result = handle(request.job, file, &mut |fraction| {
        if fraction - last >= PROGRESS_STEP {
            last = fraction;
            post(scope, &Reply { id, body: ReplyBody::Progress(fraction) });
        }
    });
    post(scope, &Reply { id, body: ReplyBody::Done(result) });
}

/// Serves requests of type `J` by `handle`: installs the message handler, then says it is
/// ready.
fn serve_with<J: serde::de::DeserializeOwned>(
    handle: impl Fn(J, Option<web_sys::File>, &mut dyn FnMut(f64)) -> Result<Vec<u8>, String> + 'static,
) {
    let scope: web_sys::DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
    let handler_scope = scope.clone();
    let onmessage = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |e: web_sys::MessageEvent| {
        serve(&handler_scope, &e.data(), &handle);
    });
    scope.set_onmessage(Some(onmessage.as_ref().unchecked_ref()));
    // The handler lives as long as the worker.
    onmessage.forget();
    post(&scope, &Reply { id: 0, body: ReplyBody::Ready });
}

/// The page's worker: serves every [`super::protocol::Job`]. `data_sets` makes the models'
/// data sets (`crate::models::data`: the binary names it, so the worker imports no model).
pub fn main(data_sets: jobs::DataSets) {
    serve_with(move |job, file, progress| {
        jobs::run(job, data_sets, || file_text(file), progress).and_then(|a| super::protocol::encode(&a))
    });
}

/// A model's runs worker (its own bundle, `qcar-<model>-runs`): serves the model's runs by
/// `runs` (what, the input's bytes, progress → the result's bytes).
pub fn runs(runs: super::protocol::Serve) {
    serve_with(move |job: RunJob, _file, progress| runs(&job.what, &job.input, progress));
}
