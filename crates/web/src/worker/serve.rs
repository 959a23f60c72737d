//! The worker's side of the protocol (the `qcar-worker` binary's `main`): decodes each
//! request, runs it ([`super::jobs`]) and posts the replies. Nothing on the page imports this.

use js_sys::{Array, Uint8Array};
use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;

use super::jobs;
use super::protocol::{Reply, ReplyBody, Request, decode, encode};

/// Fractions of a long job between two progress replies.
const PROGRESS_STEP: f64 = 0.02;

fn post(scope: &web_sys::DedicatedWorkerGlobalScope, reply: &Reply) {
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

fn serve(scope: &web_sys::DedicatedWorkerGlobalScope, data: &wasm_bindgen::JsValue, data_sets: jobs::DataSets) {
    let Some(msg) = data.dyn_ref::<Array>() else { return };
    let bytes = Uint8Array::new(&msg.get(0)).to_vec();
    let request = match decode::<Request>(&bytes) {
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
    let result = jobs::run(request.job, data_sets, || file_text(file), &mut |fraction| {
        if fraction - last >= PROGRESS_STEP {
            last = fraction;
            post(scope, &Reply { id, body: ReplyBody::Progress(fraction) });
        }
    });
    post(scope, &Reply { id, body: ReplyBody::Done(result) });
}

/// Starts serving: installs the message handler, then says it is ready. `data_sets` makes the
/// models' data sets (`crate::models::data`: the binary names it, so the worker imports no model).
pub fn main(data_sets: jobs::DataSets) {
    let scope: web_sys::DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
    let handler_scope = scope.clone();
    let onmessage = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |e: web_sys::MessageEvent| {
        serve(&handler_scope, &e.data(), data_sets);
    });
    scope.set_onmessage(Some(onmessage.as_ref().unchecked_ref()));
    // The handler lives as long as the worker.
    onmessage.forget();
    post(&scope, &Reply { id: 0, body: ReplyBody::Ready });
}
