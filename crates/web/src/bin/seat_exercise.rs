//! The seat car's exercises (their own bundle, loaded when a seat link asks for one).

fn main() {
    qcar_web::models::seat::start_exercise();
}
