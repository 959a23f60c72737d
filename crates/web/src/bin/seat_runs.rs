//! The seat car's runs worker (its own bundle, started by its pages: `crate::page::runs`): the
//! nonlinear runs that follow the sliders, off the page's thread.

fn main() {
    qcar_web::worker::serve::runs(qcar_web::models::seat::RUNS_SERVE);
}
