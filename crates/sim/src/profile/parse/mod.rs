//! Reading profiles, line by line (a file is never held whole: only its samples are kept), and
//! writing them as CSV.
//!
//! **CSV**: comment lines start with `#`; the first other line is a header naming the columns,
//! separated by commas (or semicolons or tabs). The distance column is the one named
//! `distance`, `x`, `station`, `chainage` or `dist` (else the first); every other column is a
//! channel. A column's unit is written in its name (`elevation_mm`, `left (mm)`, `x [ft]`) or in a
//! unit row right after the header (`m,mm,mm`); a column that says neither takes the unit given
//! by the caller (the CLI's `--units`), else metres. The distance must increase by a constant
//! interval (within 10 % from one sample to the next; the interval used is the mean over the
//! file).
//!
//! **ERD** (UMTRI's text format, as written by profilers and read by ProVAL): `ERDFILEV2.00` on
//! the first line; the second holds comma-separated numbers, the first the number of channels,
//! the second the samples per channel and the sixth the sample interval (in `XUNITS`, default
//! m); keyword lines (`TITLE`, `SHORTNAM` names, `UNITSNAM` units per channel, `XUNITS`) up to a
//! line `END`; then the values, channel by channel within each sample, separated by spaces or
//! commas over any number of lines.

use std::io::BufRead;

use super::{LengthUnit, Profile, ProfileError};

mod csv;
mod erd;

pub use csv::read_csv;
use csv::read_csv_from;
pub use erd::read_erd;
use erd::read_erd_body;

/// What the caller says about units the file leaves unstated.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ReadOptions {
    /// Unit of elevation columns that state none (default m).
    pub elevation_unit: Option<LengthUnit>,
    /// Unit of the distance column when it states none (default m).
    pub distance_unit: Option<LengthUnit>,
}

/// Longest line read, bytes: a profile line holds a few numbers.
const MAX_LINE_BYTES: usize = 64 * 1024;

/// Lines of a reader with their 1-based numbers, in one reused buffer.
pub(crate) struct Lines<R> {
    reader: R,
    buf: String,
    number: usize,
}

impl<R: BufRead> Lines<R> {
    pub(crate) fn new(reader: R) -> Self {
        Self { reader, buf: String::new(), number: 0 }
    }

    /// The next line's number and text without its end of line, or `None` at the end of the file.
    pub(crate) fn next_line(&mut self) -> Result<Option<(usize, &str)>, ProfileError> {
        self.buf.clear();
        self.number += 1;
        let n = <&mut R as std::io::Read>::take(&mut self.reader, MAX_LINE_BYTES as u64 + 1)
            .read_line(&mut self.buf)
            .map_err(|e| ProfileError::line(self.number, format!("cannot be read as UTF-8 text ({e})")))?;
        if n == 0 {
            return Ok(None);
        }
        if n > MAX_LINE_BYTES {
            return Err(ProfileError::line(self.number, format!("is longer than {MAX_LINE_BYTES} bytes")));
        }
        let line = self.buf.trim_end_matches(['\n', '\r']);
        // A byte-order mark on the first line.
        Ok(Some((self.number, line.strip_prefix('\u{feff}').unwrap_or(line))))
    }
}

/// Reads a profile in either format: ERD when the first line starts with `ERDFILEV`, else CSV.
pub fn read_profile(reader: impl BufRead, options: &ReadOptions) -> Result<Profile, ProfileError> {
    let mut lines = Lines::new(reader);
    let Some((_, first)) = lines.next_line()? else {
        return Err(ProfileError::line(1, "the file is empty: expected a CSV header or ERDFILEV2.00"));
    };
    if first.trim_start().to_ascii_uppercase().starts_with("ERDFILEV") {
        read_erd_body(&mut lines)
    } else {
        let first = first.to_owned();
        read_csv_from(&mut lines, first, options)
    }
}

/// Whether a line is blank or a `#` comment.
pub(crate) fn is_comment_or_blank(line: &str) -> bool {
    let t = line.trim();
    t.is_empty() || t.starts_with('#')
}

/// The first 40 characters of `s`, for messages.
pub(crate) fn truncate(s: &str) -> String {
    s.chars().take(40).collect()
}

pub(crate) fn number(cell: &str, line: usize, column: &str) -> Result<f64, ProfileError> {
    let t = cell.trim();
    if t.is_empty() {
        return Err(ProfileError::line(line, format!("column '{column}' is empty: every sample needs a value")));
    }
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(ProfileError::line(line, format!("column '{column}': '{}' is not a finite number", truncate(t)))),
        Err(_) => Err(ProfileError::line(line, format!("column '{column}': '{}' is not a number", truncate(t)))),
    }
}

/// The profile as CSV: `distance_m` then one `<name>_m` column per channel, metres with 6
/// decimals (1 µm), which [`read_csv`] reads back.
pub fn to_csv(profile: &Profile) -> String {
    let mut out = String::with_capacity(24 * profile.n_samples() * (1 + profile.channels.len()));
    out.push_str("distance_m");
    for c in &profile.channels {
        out.push(',');
        out.push_str(&c.name.replace([',', ';', '\t'], " "));
        out.push_str("_m");
    }
    out.push('\n');
    for i in 0..profile.n_samples() {
        out.push_str(&format!("{:.6}", profile.x_m(i)));
        for c in &profile.channels {
            out.push_str(&format!(",{:.6}", c.elevation_m[i]));
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn csv(text: &str) -> Result<Profile, ProfileError> {
        read_profile(text.as_bytes(), &ReadOptions::default())
    }

    fn rows(n: usize, dx: f64, f: impl Fn(usize) -> String) -> String {
        (0..n).map(|i| format!("{:.4},{}\n", i as f64 * dx, f(i))).collect()
    }

    #[test]
    fn csv_with_units_in_names_a_unit_row_or_by_option() {
        let body = rows(60, 0.25, |i| format!("{}", i as f64));
        let p = csv(&format!("# a comment\ndistance (m),left_mm\n{body}")).expect("reads");
        assert_eq!(p.channels.len(), 1);
        assert_eq!(p.channels[0].name, "left");
        assert!((p.interval_m - 0.25).abs() < 1e-12);
        assert!((p.channels[0].elevation_m[10] - 0.010).abs() < 1e-15);
        let p = csv(&format!("x,left,right\nm,mm,in\n{}", rows(60, 0.25, |i| format!("{i},{i}")))).expect("reads");
        assert!((p.channels[1].elevation_m[3] - 3.0 * 0.0254).abs() < 1e-15);
        let opts = ReadOptions { elevation_unit: Some(LengthUnit::Ft), distance_unit: Some(LengthUnit::Ft) };
        let p =
            read_profile(format!("station;z\n{}", rows(60, 1.0, |_| "1".into()).replace(',', ";")).as_bytes(), &opts)
                .expect("reads");
        assert!((p.interval_m - 0.3048).abs() < 1e-12 && (p.channels[0].elevation_m[0] - 0.3048).abs() < 1e-15);
    }

    #[test]
    fn bad_files_name_the_line_or_the_field() {
        let good = rows(60, 0.25, |_| "0".into());
        let cases: Vec<(String, &str)> = vec![
            (String::new(), "line 1: the file is empty"),
            ("1,2\n3,4\n".into(), "line 1: starts with numbers"),
            (format!("x,z (furlong)\n{good}"), "line 1: column 'z': unknown unit 'furlong'"),
            (format!("x,z\nm,yd\n{good}"), "line 2: column 'z': unknown unit 'yd'"),
            (
                format!("x,z\n{}0.5,NaN\n", rows(2, 0.25, |_| "0".into())),
                "line 4: column 'z': 'NaN' is not a finite number",
            ),
            (format!("x,z\n{}0.25,1\n", rows(2, 0.25, |_| "0".into())), "line 4: distance 0.25 m does not increase"),
            (format!("x,z\n{}1.0,1\n", rows(2, 0.25, |_| "0".into())), "line 4: gap of 0.750000 m"),
            (format!("x,z\n{}0.6,1\n", rows(2, 0.25, |_| "0".into())), "line 4: uneven spacing"),
            (format!("x,z\n{}0.5\n", rows(2, 0.25, |_| "0".into())), "line 4: has 1 values"),
            (format!("x,z\n{}0.5,\n", rows(2, 0.25, |_| "0".into())), "line 4: column 'z' is empty"),
            (format!("x,z\n{}", rows(20, 0.25, |_| "0".into())), "profile length: 4.750 m"),
            (format!("x,z\n{}", rows(60, 2.0, |_| "0".into())), "sample interval: 2 m is outside"),
        ];
        for (text, want) in cases {
            let err = csv(&text).expect_err(want).to_string();
            assert!(err.starts_with(want), "got «{err}», want «{want}…»");
        }
    }

    const ERD: &str = "ERDFILEV2.00
      2,     60,     -1,      1,      5,       0.2500,     -1,
TITLE   Test section
SHORTNAMLeft    Right
UNITSNAMmm      mm
XUNITS  m
END
";

    #[test]
    fn erd_channels_units_and_errors() {
        let data: String = (0..60).map(|i| format!(" {}.0 {}.5\n", i, i)).collect();
        let p = csv(&format!("{ERD}{data}")).expect("reads");
        assert_eq!(p.channels.iter().map(|c| c.name.as_str()).collect::<Vec<_>>(), ["Left", "Right"]);
        assert!((p.interval_m - 0.25).abs() < 1e-15);
        assert!((p.channels[1].elevation_m[2] - 2.5e-3).abs() < 1e-15);
        assert!(csv(&format!("{ERD}{}", &data[..data.len() - 6])).expect_err("short").to_string().contains("part-way"));
        let fewer: String = (0..59).map(|i| format!("{i} {i}\n")).collect();
        assert!(csv(&format!("{ERD}{fewer}")).expect_err("count").to_string().starts_with("line 2: announces 60"));
        assert!(
            csv(&format!("{ERD}1 x\n")).expect_err("nan").to_string().contains("column 'Right': 'x' is not a number")
        );
        assert!(
            csv(&ERD.replace("XUNITS  m", "XUNITS  yd")).expect_err("unit").to_string().starts_with("line 6: XUNITS")
        );
        assert!(csv("ERDFILEV2.00\n1,2\n").expect_err("line 2").to_string().starts_with("line 2: has 2"));
    }

    #[test]
    fn csv_round_trips() {
        let p = csv(&format!("x,a,b\n{}", rows(200, 0.1, |i| format!("{},{}", (i as f64).sin(), -(i as f64)))))
            .expect("reads");
        let back = read_csv(to_csv(&p).as_bytes(), &ReadOptions::default()).expect("reads back");
        assert_eq!(back.channels.len(), 2);
        assert!((back.interval_m - p.interval_m).abs() < 1e-9);
        for (a, b) in p.channels.iter().zip(&back.channels) {
            assert_eq!(a.name, b.name);
            assert!(a.elevation_m.iter().zip(&b.elevation_m).all(|(x, y)| (x - y).abs() <= 5e-7));
        }
    }
}
