//! Binary entry point of the Web Worker (Trunk builds it with `data-type="worker"`): takes
//! long runs off the page's main thread. The protocol is in `qcar_web::worker`.

fn main() {
    qcar_web::worker::worker_main();
}
