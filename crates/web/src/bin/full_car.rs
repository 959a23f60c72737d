//! The full car's page (its own bundle, loaded when the link says `model=full-car`).

fn main() {
    qcar_web::models::full_car::start();
}
