//! Small numerical helpers shared by the analyses.

/// Golden-section search for the maximum of a unimodal `f` on [a, b] with `iters` reductions
/// (each shrinks the bracket by 0.618; Press et al., *Numerical Recipes*, §10.2). Returns the
/// best point evaluated and its value.
pub fn golden_max(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64, iters: usize) -> (f64, f64) {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut d) = (b - r * (b - a), a + r * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..iters {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = f(d);
        }
    }
    if fc > fd { (c, fc) } else { (d, fd) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_top_of_a_parabola() {
        let (x, y) = golden_max(|x| 3.0 - (x - 0.3) * (x - 0.3), -1.0, 2.0, 60);
        // Near a maximum f is flat to second order: x is found to about √ε, the value to ε.
        assert!((x - 0.3).abs() < 1e-7 && (y - 3.0).abs() < 1e-15, "{x} {y}");
    }
}
