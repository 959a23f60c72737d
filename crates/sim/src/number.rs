//! A number typed as text (a box, a link, a select's value), read: [`parse_number`] accepts
//! exactly the texts `str::parse::<f64>` accepts and gives the same value, correctly rounded.
//!
//! In the browser the value comes from JavaScript's own parser (`parseFloat`, correctly
//! rounded to the nearest double like Rust's) once the text has been checked against Rust's
//! grammar here: Rust's `f64::from_str` carries a 10 KB table of powers of five that does not
//! compress, which the page's WebAssembly does not then hold. Natively it is Rust's.

/// The value of `text` as `text.parse::<f64>()` reads it (`None` where that fails): an
/// optional sign, then digits with an optional point (at least one digit) and an optional
/// exponent, or `inf`, `infinity`, `nan` in any case. No surrounding spaces.
pub fn parse_number(text: &str) -> Option<f64> {
    let b = text.as_bytes();
    let (negative, body) = match b.first() {
        Some(b'-') => (true, &b[1..]),
        Some(b'+') => (false, &b[1..]),
        _ => (false, b),
    };
    let special = if body.eq_ignore_ascii_case(b"inf") || body.eq_ignore_ascii_case(b"infinity") {
        Some(f64::INFINITY)
    } else if body.eq_ignore_ascii_case(b"nan") {
        Some(f64::NAN)
    } else {
        None
    };
    if let Some(v) = special {
        return Some(if negative { -v } else { v });
    }
    is_decimal(body).then(|| value_of(text))
}

/// Texts on the edges of the grammar and of rounding, where two readers would differ first:
/// the tests here and the browser's (`crates/web/tests/browser.rs`) read each.
pub const TRICKY_TEXTS: &[&str] = &[
    "240",
    "-1.95",
    "+.5",
    "1.",
    ".5e-3",
    "1e400",
    "-1E+5",
    "0.30000000000000004",
    "00012",
    "inf",
    "-Infinity",
    "NaN",
    "nan",
    "Infinity",
    "",
    " 1",
    "1 ",
    ".",
    "e5",
    "1e",
    "1e+",
    "--1",
    "+-1",
    "1_000",
    "0x10",
    "1.2.3",
    "١٢",
    "∞",
    "1e5e5",
    "+",
    "-",
    "infinit",
    "infinityx",
    "5e-324",
    "2.4703282292062328e-324",
    "1.7976931348623157e308",
    "1.7976931348623158e308",
    "12345678901234567890123456789",
    "9007199254740993",
    "0.1000000000000000055511151231257827021181583404541015625",
];

/// Digits with an optional point (at least one digit), then an optional exponent: `e` or `E`,
/// an optional sign and at least one digit.
fn is_decimal(b: &[u8]) -> bool {
    let digits = |s: &[u8]| s.iter().take_while(|c| c.is_ascii_digit()).count();
    let int = digits(b);
    let mut i = int;
    let mut frac = 0;
    if b.get(i) == Some(&b'.') {
        frac = digits(&b[i + 1..]);
        i += 1 + frac;
    }
    if int + frac == 0 {
        return false;
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(b.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        let exp = digits(&b[i..]);
        if exp == 0 {
            return false;
        }
        i += exp;
    }
    i == b.len()
}

/// The value of a text `is_decimal` accepted (after its sign).
#[cfg(not(target_arch = "wasm32"))]
fn value_of(text: &str) -> f64 {
    text.parse().unwrap_or(f64::NAN)
}

/// The value of a text `is_decimal` accepted (after its sign): JavaScript's `parseFloat`,
/// which reads the whole of such a text.
#[cfg(target_arch = "wasm32")]
fn value_of(text: &str) -> f64 {
    js_sys::parse_float(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same_as_rust(text: &str) {
        let rust = text.parse::<f64>().ok();
        let ours = parse_number(text);
        match (rust, ours) {
            (Some(a), Some(b)) => {
                assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()), "{text:?}: {a} vs {b}")
            }
            (None, None) => {}
            _ => panic!("{text:?}: Rust {rust:?}, ours {ours:?}"),
        }
    }

    #[test]
    fn accepts_what_rust_accepts() {
        for t in TRICKY_TEXTS {
            same_as_rust(t);
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    proptest::proptest! {
        #[test]
        fn random_texts_read_as_rust_reads_them(text in "[-+0-9.eEinfatyINFATY_ ]{0,12}") {
            same_as_rust(&text);
        }

        #[test]
        fn every_shortest_text_reads_back(x in proptest::num::f64::ANY) {
            same_as_rust(&format!("{x}"));
            same_as_rust(&format!("{x:e}"));
        }
    }
}
