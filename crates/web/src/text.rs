//! Numbers as the pages print them: every model's panels read these (one rounding rule).

/// `x` as written (the shortest form that reads back).
pub fn num(x: f64) -> String {
    qcar_plot::ticks::format_number(x)
}

/// `x · scale` to `digits` decimals.
pub fn fixed(x: f64, scale: f64, digits: i32) -> String {
    let f = 10f64.powi(digits);
    qcar_plot::ticks::format_number((x * scale * f).round() / f)
}

/// Three significant digits.
pub fn sig3(x: f64) -> String {
    qcar_plot::ticks::format_sig(x, 3)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_as_printed() {
        assert_eq!(fixed(0.012345, 1000.0, 1), "12.3");
        assert_eq!(sig3(0.012345), "0.0123");
        assert_eq!(num(2.5), "2.5");
    }
}
