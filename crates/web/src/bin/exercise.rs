//! The exercise page (its own bundle, loaded when the link says `model=exercise`).

fn main() {
    qcar_web::exercise::start();
}
