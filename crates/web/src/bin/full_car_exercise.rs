//! The full car's exercises (their own bundle, loaded when a full-car link asks for one).

fn main() {
    qcar_web::models::full_car::start_exercise();
}
