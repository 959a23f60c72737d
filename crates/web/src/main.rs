//! Binary entry point for Trunk: starts the app (in the browser only).

fn main() {
    qcar_web::start();
}
