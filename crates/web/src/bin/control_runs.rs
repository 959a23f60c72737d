//! The control page's runs worker (its own bundle, started by its pages: `crate::page::runs`):
//! the bump runs with the law and without, off the page's thread.

fn main() {
    qcar_web::worker::serve::runs(qcar_web::models::control::RUNS_SERVE);
}
