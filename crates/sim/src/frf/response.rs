//! What a frequency response holds: each output's curve (its complex H and magnitude, the
//! phase unwrapped when asked), the peaks, and the response of every output.

use serde::{Deserialize, Serialize};

/// One output's response over the grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Curve {
    /// The output's key.
    pub key: String,
    /// Its unit.
    pub unit: String,
    /// The complex transfer function at each frequency.
    pub h: Vec<(f64, f64)>,
    /// Its magnitude |H|.
    pub mag: Vec<f64>,
}

impl Curve {
    /// The phase, degrees, unwrapped along the grid from the principal value at its first point.
    pub fn phase_deg(&self) -> Vec<f64> {
        let mut unwrap = Unwrap::default();
        self.h.iter().map(|&(re, im)| unwrap.next(arg_deg(re, im))).collect()
    }
}

/// A local maximum of a magnitude curve, refined between grid points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Peak {
    /// Which output (its key).
    pub output: String,
    /// Where, Hz.
    pub freq_hz: f64,
    /// Where, rad/s.
    pub omega_rad_s: f64,
    /// The magnitude there.
    pub mag: f64,
}

/// The frequency response of every output of a model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Frf {
    /// Grid, Hz.
    pub freq_hz: Vec<f64>,
    /// One curve per output, in the model's order.
    pub curves: Vec<Curve>,
    /// Interior local maxima of every curve, refined; ascending in frequency per output.
    pub peaks: Vec<Peak>,
}

impl Frf {
    /// The curve of the output `key`.
    pub fn curve(&self, key: &str) -> Option<&Curve> {
        self.curves.iter().find(|c| c.key == key)
    }

    /// The peaks of the output `key`, ascending in frequency.
    pub fn peaks_of<'a>(&'a self, key: &'a str) -> impl Iterator<Item = &'a Peak> + 'a {
        self.peaks.iter().filter(move |p| p.output == key)
    }
}

/// Phase unwrapping along a grid: each value moved by a multiple of 360° to within 180° of the
/// one before.
#[derive(Debug, Clone, Copy, Default)]
struct Unwrap {
    /// The multiple of 360° added so far.
    offset: f64,
    /// The last unwrapped value (none before the first).
    last: Option<f64>,
}

impl Unwrap {
    /// The next principal value `phase`, unwrapped.
    fn next(&mut self, phase: f64) -> f64 {
        if let Some(last) = self.last {
            let jump = phase + self.offset - last;
            if jump > 180.0 {
                self.offset -= 360.0 * ((jump + 180.0) / 360.0).floor();
            } else if jump < -180.0 {
                self.offset += 360.0 * ((-jump + 180.0) / 360.0).floor();
            }
        }
        let value = phase + self.offset;
        self.last = Some(value);
        value
    }
}

/// arg z in degrees. Natively by the `libm` crate's atan2 (musl's, to within an ulp), several
/// times faster than the C library's; on wasm32 `f64::atan2` is that same routine already (the
/// compiler's built-in maths), so the page and the CLI print the same phases and the page
/// carries one copy.
fn arg_deg(re: f64, im: f64) -> f64 {
    #[cfg(not(target_arch = "wasm32"))]
    let a = libm::atan2(im, re);
    #[cfg(target_arch = "wasm32")]
    let a = im.atan2(re);
    a.to_degrees()
}
