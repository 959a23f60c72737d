//! The seat car's page (its own bundle, loaded when the link says `model=seat`).

fn main() {
    qcar_web::models::seat::start();
}
