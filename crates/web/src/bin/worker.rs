//! Binary entry point of the Web Worker (Trunk builds it with `data-type="worker"`): the page's
//! long runs, file reading, SVG drawing and downloads. The protocol is in `qcar_web::worker`.

fn main() {
    qcar_web::worker::serve::main(qcar_web::models::data);
}
