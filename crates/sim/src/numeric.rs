//! Small numerical helpers shared by the analyses: a golden-section search (FRF peaks, bump
//! metrics) and the Illinois root finder (event location, settling time).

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

/// Illinois (modified regula falsi) root of `g` on [a, b], given g(a) = `ga` and g(b) = `gb`
/// of opposite signs (or one of them zero). Regula falsi with the retained end's value halved
/// whenever the same end is kept twice, which makes it superlinear (order ≈ 1.44) where plain
/// regula falsi stalls (M. Dowell, P. Jarratt, BIT 11 (1971) 168–174). Stops when the bracket
/// is narrower than 1e-14 or after 100 iterations, and returns the end of the bracket on the
/// far side of the root (the larger end), so that a step cut there ends just past the switch.
pub fn illinois(mut g: impl FnMut(f64) -> f64, mut a: f64, mut b: f64, mut ga: f64, mut gb: f64) -> f64 {
    if ga == 0.0 {
        return a;
    }
    if gb == 0.0 {
        return b;
    }
    let mut side = 0i8;
    for _ in 0..100 {
        if (b - a).abs() <= 1e-14 {
            break;
        }
        let c = (a * gb - b * ga) / (gb - ga);
        let c = if c.is_finite() && c > a.min(b) && c < a.max(b) { c } else { 0.5 * (a + b) };
        let gc = g(c);
        if gc == 0.0 || !gc.is_finite() {
            return c;
        }
        if (gc > 0.0) == (gb > 0.0) {
            b = c;
            gb = gc;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            ga = gc;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        }
    }
    b.max(a)
}

/// The complementary error function erfc(x), to a fractional error below 1.2e-7 everywhere
/// (Chebyshev fit of Press et al., *Numerical Recipes*, 2nd ed., §6.2, `erfcc`).
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98 + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 { r } else { 2.0 - r }
}

/// The standard normal distribution function Φ(x) = ½ erfc(−x/√2).
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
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

    fn root(g: impl Fn(f64) -> f64 + Copy, a: f64, b: f64) -> (f64, usize) {
        let calls = std::cell::Cell::new(0);
        let x = illinois(
            |x| {
                calls.set(calls.get() + 1);
                g(x)
            },
            a,
            b,
            g(a),
            g(b),
        );
        (x, calls.get())
    }

    #[test]
    fn illinois_finds_known_roots() {
        // (function, bracket, root): a line, a cubic (√2 via x² − 2, convex), a transcendental
        // root (cos x = x, the Dottie number 0.7390851332151607), and a decreasing exponential.
        type Case = (fn(f64) -> f64, f64, f64, f64);
        let cases: [Case; 4] = [
            (|x| 3.0 * x - 1.0, 0.0, 1.0, 1.0 / 3.0),
            (|x| x * x - 2.0, 0.0, 2.0, std::f64::consts::SQRT_2),
            (|x| x.cos() - x, 0.0, 1.0, 0.739_085_133_215_160_7),
            (|x| (-x).exp() - 0.5, 0.0, 3.0, std::f64::consts::LN_2),
        ];
        for (g, a, b, want) in cases {
            let (x, calls) = root(g, a, b);
            // The bracket closes to 1e-14; a root of a smooth g is found to a few ulps more.
            assert!((x - want).abs() < 1e-13, "root {x}, want {want}");
            // Superlinear: far fewer calls than bisection's ~50 for 1e-14.
            assert!(calls < 30, "{calls} calls for root {want}");
        }
    }

    #[test]
    fn illinois_returns_a_root_at_an_end_point() {
        assert_eq!(illinois(|x| x - 1.0, 0.0, 1.0, -1.0, 0.0), 1.0);
        assert_eq!(illinois(|x| x, 0.0, 1.0, 0.0, 1.0), 0.0);
    }

    #[test]
    fn illinois_crosses_a_flat_stretch() {
        // Flat at −0.1 up to x = 0.5, then rising: root at 0.6. Plain regula falsi keeps the
        // right end for ever here; Illinois halves it and converges.
        let g = |x: f64| (x - 0.5).max(0.0) - 0.1;
        let (x, calls) = root(g, 0.0, 1.0);
        assert!((x - 0.6).abs() < 1e-13, "{x}");
        assert!(calls < 60, "{calls}");
        // A root inside a step-like function (jump from −1 to 1 at 0.25): a point of the
        // jump within the bracket tolerance.
        let step = |x: f64| if x < 0.25 { -1.0 } else { 1.0 };
        let (x, _) = root(step, 0.0, 1.0);
        assert!((x - 0.25).abs() < 1e-13, "{x}");
    }

    #[test]
    fn the_normal_distribution_matches_its_table() {
        // Φ at −1, −2, −3 and 1.5 to ten digits (Abramowitz & Stegun, Table 26.1); the fit's
        // fractional error is below 1.2e-7.
        for (x, want) in
            [(-1.0, 0.158_655_253_9), (-2.0, 0.022_750_131_9), (-3.0, 0.001_349_898_0), (1.5, 0.933_192_798_7)]
        {
            assert!((normal_cdf(x) / want - 1.0).abs() < 2e-7, "Φ({x}) = {}", normal_cdf(x));
        }
        assert!((normal_cdf(0.0) - 0.5).abs() < 1e-7);
    }
}
